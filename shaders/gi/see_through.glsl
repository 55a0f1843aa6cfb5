// See-through materials in the hemisphere view kernel (NU_TRANSMITTANCE = 1; see the header of
// gi/hemisphere_view.comp): which triangles are see-through, the optical depth and crossings a
// pixel holds after PASS_OPTICAL_DEPTH, and what one crossing adds to it. Without the variant a
// pixel lets everything through. Included by the kernel after its buffers and pixel tables.
#if NU_TRANSMITTANCE
bool see_through_material(uint material) { return material_kind(material) >= NU_MATERIAL_TRANSPARENT; }

// Distance to the opaque surface pixel k shows along d (+inf for the background), from the winner
// table: at the pixel's centre exactly what the depth pass computed.
float opaque_depth(uint k, vec3 d) {
  return pixel_triangle[k] == NU_NO_TRIANGLE ? uintBitsToFloat(0x7f800000u) : winner_depth(k, d);
}

// Optical depth in front of what pixel k shows, and the see-through crossings there.
float pixel_tau(uint k) { return max(0.0, float(int(pixel_optics[k]) >> int(NU_OPTICAL_COUNT_BITS)) / NU_OPTICAL_DEPTH_STEPS); }
uint pixel_crossings(uint k) { return pixel_optics[k] & ((1u << NU_OPTICAL_COUNT_BITS) - 1u); }
float pixel_transmittance(uint k) { return exp(-pixel_tau(k)); }

// What a see-through triangle of material m, hit at distance t_hit along d from the side given by
// `facing` (dot of its normal with d), adds to the optical depth of a pixel showing t_o.
int optical_depth_steps(GpuMaterial m, float t_hit, float facing, float t_o) {
  if (m.kind == NU_MATERIAL_TRANSPARENT) {
    if (!(t_hit < t_o)) return 0;
    float tau = min(-log(max(1.0 - m.param, 0.0)), NU_MAX_SHEET_OPTICAL_DEPTH);
    return int(round(tau * NU_OPTICAL_DEPTH_STEPS));
  }
  float signed_extinction = facing < 0.0 ? -m.param : m.param;  // entering : leaving
  return int(round(signed_extinction * min(t_hit, t_o) * NU_OPTICAL_DEPTH_STEPS));
}
#else
float pixel_transmittance(uint k) { return 1.0; }
#endif
