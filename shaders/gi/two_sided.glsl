// Two-sided points (NU_SIDE_FRONT / NU_SIDE_BACK in gpu_layout.h, engine/scene/two_sided_points.h):
// a card's point has its back right after its front, the same position with the opposite normal.
// Needs gpu_layout.h.

bool is_two_sided(GpuPoint point) { return (point.flags & (NU_SIDE_FRONT | NU_SIDE_BACK)) != 0u; }

// The other side of the two-sided point `p`.
uint other_side(uint p, GpuPoint point) { return (point.flags & NU_SIDE_FRONT) != 0u ? p + 1u : p - 1u; }

// The fraction of the other side's irradiance a side sends on: a card's transmission, else none.
float let_through(GpuMaterial m) { return m.kind == NU_MATERIAL_CARD ? m.param : 0.0; }
