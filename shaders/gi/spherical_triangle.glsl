// Exact coverage of a triangle in a hemisphere view (docs/projection.md). A direction d sees
// triangle (a, b, c) (view space, origin = view point) iff d is on the inner side of the three
// planes through the origin and each edge; that is a point-in-spherical-triangle test, exact for
// any size, with no clipping: parts below the horizon simply contain no pixel direction.
// Depth is the exact ray distance and barycentrics come from the same edge terms.

struct SphericalTriangle {
  vec3 edge[3];    // inward normals of the edge planes (b x c, c x a, a x b, oriented)
  vec3 normal;     // (b - a) x (c - a): front side is counter-clockwise
  float plane;     // normal . a (the ray distance along d is plane / (normal . d))
};

// An exact zero (d on an edge plane) belongs to one of the two triangles sharing the edge: the
// one whose inward normal is lexicographically positive. Shared edges then have neither holes
// nor double coverage; `precise` keeps the cross products exactly antisymmetric.
bool edge_owns_tie(vec3 e) { return e.x > 0.0 || (e.x == 0.0 && (e.y > 0.0 || (e.y == 0.0 && e.z > 0.0))); }

bool inside_edge(vec3 e, vec3 d) {
  precise float s = dot(e, d);
  return s > 0.0 || (s == 0.0 && edge_owns_tie(e));
}

bool spherical_triangle_covers(SphericalTriangle t, vec3 d) {
  return inside_edge(t.edge[0], d) && inside_edge(t.edge[1], d) && inside_edge(t.edge[2], d);
}

float spherical_triangle_depth(SphericalTriangle t, vec3 d) { return t.plane / dot(t.normal, d); }

// Weights of a, b, c for the point the ray d hits: perspective-correct by construction. Always
// a convex combination: rounding can push a weight of a d on an edge (or of a far, tiny
// triangle) below zero, and the sum towards zero, so negatives are clamped and a vanishing sum
// falls back to the centroid.
vec3 spherical_triangle_barycentrics(SphericalTriangle t, vec3 d) {
  vec3 w = max(vec3(dot(t.edge[0], d), dot(t.edge[1], d), dot(t.edge[2], d)), vec3(0.0));
  float sum = w.x + w.y + w.z;
  return sum > 0.0 && !isinf(sum) ? w / sum : vec3(1.0 / 3.0);
}

// Widens `bounds` with the extreme points of the short great-circle arc from unit u to unit v in
// the directions +x, +y, -x, -y, where they lie on the arc.
void widen_by_arc(inout vec4 bounds, vec3 u, vec3 v) {
  vec3 w = cross(u, v);
  float ww = dot(w, w);
  if (ww == 0.0) return;
  for (int k = 0; k < 4; ++k) {
    vec3 axis = vec3(k == 0 ? 1.0 : (k == 2 ? -1.0 : 0.0), k == 1 ? 1.0 : (k == 3 ? -1.0 : 0.0), 0.0);
    vec3 p = axis - w * (dot(axis, w) / ww);  // axis projected into the arc's plane
    float pp = dot(p, p);
    if (pp < 1e-12) continue;  // the whole circle is perpendicular to the axis
    p *= inversesqrt(pp);
    if (dot(cross(u, p), w) >= 0.0 && dot(cross(p, v), w) >= 0.0)
      bounds = vec4(min(bounds.xy, p.xy), max(bounds.zw, p.xy));
  }
}

// Sets up triangle (a, b, c) for coverage, depth and barycentrics; false when it cannot cover any
// pixel: entirely below the horizon, degenerate, or seen exactly edge-on.
bool spherical_triangle_setup(vec3 a, vec3 b, vec3 c, out SphericalTriangle t) {
  t.edge[0] = vec3(0.0); t.edge[1] = vec3(0.0); t.edge[2] = vec3(0.0);
  t.normal = vec3(0.0); t.plane = 0.0;
  if (a.z <= 0.0 && b.z <= 0.0 && c.z <= 0.0) return false;
  precise vec3 bc = cross(b, c);
  precise vec3 ca = cross(c, a);
  precise vec3 ab = cross(a, b);
  precise float volume = dot(a, bc);  // orientation of the cone spanned by a, b, c
  if (volume == 0.0) return false;    // degenerate, or its plane contains the view point
  float s = volume > 0.0 ? 1.0 : -1.0;
  t.edge[0] = s * bc; t.edge[1] = s * ca; t.edge[2] = s * ab;
  t.normal = cross(b - a, c - a);
  t.plane = dot(t.normal, a);
  return abs(t.plane) > 0.0 && !any(isnan(t.normal)) && !any(isinf(t.normal));
}

// A conservative (xmin, ymin, xmax, ymax) of the projection of set-up triangle t = (a, b, c),
// in [-1, 1]. Only the rasterizer needs it; shading a pixel needs just the setup.
//
// A small triangle above the horizon (the most of a cut: those smaller than a pixel) takes a
// cheaper bound: each edge's arc lies within its sagitta 1 - cos(theta / 2) of its chord, and so
// does the arc's projection (dropping z shortens distances), so the corners' box widened by the
// largest sagitta holds the triangle; it cannot hold an axis direction, its every direction has
// z > 0. Below `small_sagitta` (half a pixel of a 64 x 64 view) the box is at most that much wider
// than the exact bound's, and the coverage tests inside it decide the same pixels either way.
vec4 spherical_triangle_bounds(vec3 a, vec3 b, vec3 c, SphericalTriangle t) {
  vec3 na = normalize(a), nb = normalize(b), nc = normalize(c);
  vec4 bounds = vec4(min(na.xy, min(nb.xy, nc.xy)), max(na.xy, max(nb.xy, nc.xy)));
  const float small_sagitta = 1.0 / 64.0;
  float cos_edge = min(min(dot(na, nb), dot(nb, nc)), dot(nc, na));
  // 1 - cos(theta / 2) < s  <=>  cos(theta) > 2 (1 - s)^2 - 1; the sagitta from the half-angle
  // identity, rounded up by the margin below.
  if (min(min(na.z, nb.z), nc.z) > 0.0 && cos_edge > 2.0 * (1.0 - small_sagitta) * (1.0 - small_sagitta) - 1.0) {
    float sagitta = 1.0 - sqrt(0.5 + 0.5 * cos_edge);
    return clamp(bounds + vec4(-sagitta - 1e-5, -sagitta - 1e-5, sagitta + 1e-5, sagitta + 1e-5), -1.0, 1.0);
  }
  widen_by_arc(bounds, na, nb);
  widen_by_arc(bounds, nb, nc);
  widen_by_arc(bounds, nc, na);
  // The axis directions themselves, where the triangle contains them.
  if (spherical_triangle_covers(t, vec3(1.0, 0.0, 0.0))) bounds.z = 1.0;
  if (spherical_triangle_covers(t, vec3(-1.0, 0.0, 0.0))) bounds.x = -1.0;
  if (spherical_triangle_covers(t, vec3(0.0, 1.0, 0.0))) bounds.w = 1.0;
  if (spherical_triangle_covers(t, vec3(0.0, -1.0, 0.0))) bounds.y = -1.0;
  // Rounding margin: the bound only has to contain every covered pixel centre.
  return clamp(bounds + vec4(-1e-5, -1e-5, 1e-5, 1e-5), -1.0, 1.0);
}
