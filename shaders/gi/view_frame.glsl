// The frame of one hemisphere view: view space has the view point at the origin and the point's
// normal as +Z, so that the Nusselt projection is simply d -> (d.x, d.y).

// An orthonormal basis around unit n, continuous except at n.z = -1 and free of division by
// zero (Duff et al., "Building an Orthonormal Basis, Revisited", JCGT 2017).
mat3 view_basis(vec3 n) {
  float s = n.z >= 0.0 ? 1.0 : -1.0;
  float a = -1.0 / (s + n.z);
  float b = n.x * n.y * a;
  vec3 t = vec3(1.0 + s * n.x * n.x * a, s * b, -s * n.x);
  vec3 u = vec3(b, s + n.y * n.y * a, -n.y);
  // Rows t, u, n: world -> view (GLSL matrices are column-major, hence the transpose).
  return transpose(mat3(t, u, n));
}

// The view origin sits `offset` metres above the point along its normal, applied in view space
// (after subtracting the point's world position) so that it survives at any distance from the
// world origin: at 10 km a world-space offset below ~1 mm would round away. The offset puts the
// point's own and coplanar triangles strictly below the horizon and lets a point on a crease
// (normal = bisector of two walls) see both walls instead of looking along their planes.
vec3 to_view_space(mat3 to_view, vec3 world, vec3 point, float offset) {
  return to_view * (world - point) - vec3(0.0, 0.0, offset);
}
