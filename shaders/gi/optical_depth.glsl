// What one see-through crossing adds to the optical depth along a ray, in steps of
// 1 / NU_OPTICAL_DEPTH_STEPS (gpu_layout.h), summed as integers so that the order of the
// crossings changes no bit: the hemisphere views' pixels (gi/see_through.glsl) and the sun pass's
// rays (gi/sun_light.comp) alike.

// What a see-through triangle of material m, hit at distance t_hit along d from the side given by
// `facing` (dot of its normal with d), adds to the optical depth in front of an opaque surface at
// t_o: a sheet its -ln(1 - opacity) when it is in front; a volume bounded by a closed mesh with
// outward normals its extinction times t where the ray leaves it and minus that where it enters,
// with t clamped to t_o, so that the sum is the extinction times the length inside before t_o.
int optical_depth_steps(GpuMaterial m, float t_hit, float facing, float t_o) {
  if (m.kind == NU_MATERIAL_TRANSPARENT) {
    if (!(t_hit < t_o)) return 0;
    float tau = min(-log(max(1.0 - m.param, 0.0)), NU_MAX_SHEET_OPTICAL_DEPTH);
    return int(round(tau * NU_OPTICAL_DEPTH_STEPS));
  }
  float signed_extinction = facing < 0.0 ? -m.param : m.param;  // entering : leaving
  return int(round(signed_extinction * min(t_hit, t_o) * NU_OPTICAL_DEPTH_STEPS));
}
