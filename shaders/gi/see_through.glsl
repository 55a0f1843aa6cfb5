// See-through materials in the hemisphere view kernel (NU_TRANSMITTANCE = 1; see the header of
// gi/hemisphere_view.comp): which triangles are see-through, the optical depth and crossings a
// pixel holds after PASS_OPTICAL_DEPTH, and what one crossing adds to it. Without the variant a
// pixel lets everything through. Included by the kernel after its buffers and pixel tables.
#if NU_TRANSMITTANCE
#include "gi/optical_depth.glsl"
bool see_through_material(uint material) { return material_kind(material) >= NU_MATERIAL_TRANSPARENT; }
// Whether a triangle of `material` is see-through, where the caller knows (MATERIAL_*) or from it.
bool known_see_through(int known, uint material) {
  return known == MATERIAL_SEE_THROUGH || (known == MATERIAL_UNKNOWN && see_through_material(material));
}

// Distance to the opaque surface pixel k shows along d (+inf for the background), from the winner
// table: at the pixel's centre exactly what the depth pass computed.
float opaque_depth(uint k, vec3 d) {
  return pixel_triangle[k] == NU_NO_TRIANGLE ? uintBitsToFloat(0x7f800000u) : winner_depth(k, d);
}

// Optical depth in front of what a pixel shows, the see-through crossings there and the
// transmittance, from its word of pixel_optics (read once where a pixel needs more than one).
float optics_tau(uint optics) {
  return max(0.0, float(int(optics) >> int(NU_OPTICAL_COUNT_BITS)) / NU_OPTICAL_DEPTH_STEPS);
}
uint optics_crossings(uint optics) { return optics & ((1u << NU_OPTICAL_COUNT_BITS) - 1u); }
float optics_transmittance(uint optics) { return exp(-optics_tau(optics)); }
uint pixel_crossings(uint k) { return optics_crossings(pixel_optics[k]); }
float pixel_transmittance(uint k) { return optics_transmittance(pixel_optics[k]); }

#else
float pixel_transmittance(uint k) { return 1.0; }
#endif
