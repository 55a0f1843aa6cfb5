// Distance from the origin to the nearest point of triangle (a, b, c), by the Voronoi-region
// walk of Ericson, "Real-Time Collision Detection", section 5.1.5. The LOD selection compares it
// with a level's refinement distance (docs/lod.md). A degenerate triangle gives the
// distance to one of its vertices or edges, never NaN.
float distance_to_triangle(vec3 a, vec3 b, vec3 c) {
  vec3 ab = b - a, ac = c - a;
  float d1 = dot(ab, -a), d2 = dot(ac, -a);
  if (d1 <= 0.0 && d2 <= 0.0) return length(a);  // vertex a
  float d3 = dot(ab, -b), d4 = dot(ac, -b);
  if (d3 >= 0.0 && d4 <= d3) return length(b);  // vertex b
  float vc = d1 * d4 - d3 * d2;
  if (vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0) return length(a + (d1 / max(d1 - d3, 1e-30)) * ab);  // edge ab
  float d5 = dot(ab, -c), d6 = dot(ac, -c);
  if (d6 >= 0.0 && d5 <= d6) return length(c);  // vertex c
  float vb = d5 * d2 - d1 * d6;
  if (vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0) return length(a + (d2 / max(d2 - d6, 1e-30)) * ac);  // edge ac
  float va = d3 * d6 - d5 * d4;
  if (va <= 0.0 && d4 - d3 >= 0.0 && d5 - d6 >= 0.0)
    return length(b + ((d4 - d3) / max((d4 - d3) + (d5 - d6), 1e-30)) * (c - b));  // edge bc
  float total = va + vb + vc;
  if (!(total > 0.0)) return min(length(a), min(length(b), length(c)));
  return length(a + ab * (vb / total) + ac * (vc / total));  // inside the face
}
