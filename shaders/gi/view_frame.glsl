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

// The view origin sits `offset` (view space) from the point: along the normal, so that the
// point's own and coplanar triangles lie strictly below the horizon and a point on a crease
// (normal = bisector of two walls) sees both walls; and a little into the point's own
// triangles (the host's per-point nudge), so that a point on the edge of a face does not sit in
// the plane of the adjacent face, which it would then see edge-on and look past. The offset is
// applied in view space, after subtracting the point's world position, so that it survives at
// any distance from the world origin: at 10 km a world-space offset below ~1 mm rounds away.
vec3 to_view_space(mat3 to_view, vec3 world, vec3 point, vec3 offset) {
  return to_view * (world - point) - offset;
}
