// Emitters seen below the pixel lattice (NU_SHARP_EMITTERS; see the header of
// gi/hemisphere_view.comp). Direct light comes from small, bright triangles whose visibility the
// pixel centres decide badly: a ceiling light seen past a box edge at R = 16 is hidden or shown a
// pixel at a time, a sun smaller than a pixel is wholly seen or wholly hidden at its centroid. An
// opaque emitting triangle E of the recorded cut is therefore shaded from samples inside it
// instead of from the pixels it wins. Its n x n sub-triangles (equal planar area; n from E's
// projected size, one per side of a pixel of an R = 256 view, the same at every R, within a
// budget of tests per view) each take one point, placed in it by a hash of its index, and test
// its direction d exactly (coverage and depth) against the occluder list: every opaque triangle
// of the record whose pixels meet those of the view's sharp emitters, but those of the lamp's own
// material (a sun's triangles do not hide each other) and, for a flat lamp, those on or behind
// its plane (the ceiling around it); of that list, only the occluders that can reach the
// emitter's bounding cone (occluders_of), and none when one of them hides it whole. Each sample
// weighs its share of E's projected solid angle, d.z |n . d| / |p|^2 per unit of planar area at
// its point p; E adds its exact projected solid angle a_E times the visible share of the weights,
// and its radiance interpolated at the visible part's weighted mean barycentrics (exact for
// linear vertex radiance). Unoccluded, the share is 1 exactly: E adds a_E as every opaque
// triangle did. The weights are summed as integers (fixed point, atomicAdd), so the result does
// not depend on which invocation takes which sample: the samples of all sharp emitters of the
// view are dealt out over the workgroup as one sequence.
// Emitters beyond NU_SHARP_CAPACITY per view (in record order) are shaded per pixel as before;
// occluders beyond NU_SHARP_OCCLUDERS are left out (the view then sees an emitter through them).
// Only views with a recorded cut take this path (a view that walks again shades as before).
// Included by the kernel after build_triangle_list's helpers (workgroup_scan).

#if NU_SHARP_ON
shared uint sharp_slot[NU_SHARP_CAPACITY];     // record slot of each sharp emitter
shared uint sharp_first[NU_SHARP_CAPACITY + 1u];  // its first sample in the view's sequence
shared float sharp_area[NU_SHARP_CAPACITY];    // a_E, in pixels
shared uint sharp_side[NU_SHARP_CAPACITY];     // n: its n x n samples
shared uint sharp_tests[NU_SHARP_CAPACITY];    // the occluders its samples test (occluders_of)
// Fixed-point sums over its samples: every weight above the horizon, the visible ones, the
// visible ones times the transmittance in front, and that times the first two barycentrics.
shared uint sharp_all[NU_SHARP_CAPACITY];
shared uint sharp_seen[NU_SHARP_CAPACITY];
shared uint sharp_lit[NU_SHARP_CAPACITY];
shared uint sharp_lit_u[NU_SHARP_CAPACITY];
shared uint sharp_lit_v[NU_SHARP_CAPACITY];
shared uint sharp_count;
// The pixels the sharp emitters touch (columns lo, rows lo, columns hi, rows hi), and the occluder
// list: every opaque triangle of the record that touches them (in record order, at most
// NU_SHARP_OCCLUDERS), as an entry after the view's record and list in its scratch (binding 14:
// its material, and the pixels it touches) and its set-up in the winner table after the pixels'.
shared uint sharp_box[4];
// The smallest and largest material index of the sharp emitters. Emitters of one material (one
// lamp, one sun: closed or flat, so that its front faces never hide each other) do not hide each
// other: a sun's own triangles would fill the list.
shared uint sharp_material[2];
// The plane of the first sharp emitter (view space: unit normal, distance), and whether every sharp
// emitter lies in it (a flat lamp of one material): then only what stands on the view origin's side
// of that plane can hide it, and the rest of the ceiling around a lamp stays off the list.
shared vec4 lamp_plane;
shared uint lamp_bent;

// Whether view-space point p lies on the view origin's side of the lamp's plane (beyond rounding).
bool before_lamp(vec3 p) {
  float side = dot(lamp_plane.xyz, p) - lamp_plane.w;
  return side * -lamp_plane.w > 0.0 && abs(side) > 1e-4 * length(p);
}
shared uint occluder_count;
// The most occluders any one emitter's samples test (for the budget of tests).
shared uint widest_tests;
uint occluder_entry(uint c) { return cut_base + 2u * NU_VIEW_THREADS * u_cut_slots + c; }

// Sample weights are fixed point, NU_SHARP_WEIGHT_ONE for E's mean weight, at most
// NU_SHARP_WEIGHT_MAX each, and barycentrics in units of 1 / NU_SHARP_BARYCENTRIC_ONE: the sums of
// NU_SHARP_MAX_SIDE^2 = 1,024 samples, times a barycentric, stay within 32 bits.
#define NU_SHARP_WEIGHT_ONE 256.0
#define NU_SHARP_WEIGHT_MAX 8192.0
#define NU_SHARP_BARYCENTRIC_ONE 256.0

// Bit n of a pair of words: an invocation's record entry n (n < NU_CUT_SLOTS_PER_THREAD = 64).
void set_entry_bit(inout uvec2 bits, uint n) {
  if (n < 32u) bits.x |= 1u << n; else bits.y |= 1u << (n - 32u);
}
bool entry_bit(uvec2 bits, uint n) { return ((n < 32u ? bits.x >> n : bits.y >> (n - 32u)) & 1u) != 0u; }

bool is_emitter(uint index) { return any(greaterThan(material_at(triangle_at(index).material).emission, vec3(0.0))); }

// Whether triangle `index` faces the view origin or is a card (which shows light from the back): a
// back face of another kind shows nothing and is shaded as before (left out below a pixel).
bool shows_light(uint index) {
  GpuTriangle tri = triangle_at(index);
  vec3 a = view_corner(tri.a);
  return dot(cross(view_corner(tri.b) - a, view_corner(tri.c) - a), a) < 0.0 || two_sided(index);
}

// Takes the recorded opaque emitters that show light (up to NU_SHARP_CAPACITY) into the sharp list and sets their
// record weight to 0, so that the per-pixel and sub-pixel shading leave them out. Every
// invocation must call it, before the sub-pixel list is gathered.
void gather_sharp_emitters() {
  if (gl_LocalInvocationID.x == 0u) {
    sharp_box[0] = sharp_box[1] = uint(NU_VIEW_RES);
    sharp_box[2] = sharp_box[3] = 0u;
    sharp_material[0] = 0xffffffffu;
    sharp_material[1] = 0u;
  }
  uvec2 chosen = uvec2(0u);  // bit n: this invocation's record entry n is one
  uint mine = 0u;
  for (uint n = 0u; n < cut_count; ++n) {
    GpuCutEntry e = cut[cut_base + cut_slot(n)];
    if ((e.triangle & NU_CUT_SEE_THROUGH) != 0u || e.weight == 0.0 || !is_emitter(e.triangle) ||
        !shows_light(e.triangle))
      continue;
    set_entry_bit(chosen, n);
    ++mine;
  }
  uvec2 scan = workgroup_scan(mine);
  uint next = scan.x;
  if (gl_LocalInvocationID.x == 0u) sharp_count = min(scan.y, NU_SHARP_CAPACITY);
  for (uint n = 0u; n < cut_count && next < NU_SHARP_CAPACITY; ++n) {
    if (!entry_bit(chosen, n)) continue;
    uint slot = cut_slot(n);
    sharp_slot[next++] = slot;
    cut[cut_base + slot].weight = 0.0;
  }
}

// A fixed point of sub-triangle s of the n x n subdivision, as barycentric weights: the n x n
// parallelogram cells' lower halves where they lie in the triangle, the upper halves of the cells
// mirrored into it for the others (a bijection onto the n^2 sub-triangles). The point is placed
// in its sub-triangle by a hash of s and the triangle's index (the same on every run): with
// centroids, or the same offsets in every triangle, an occluder's edge parallel to a side of the
// triangles (a sun's rings setting behind a horizon) would misjudge a whole row of them at once.
vec3 sub_triangle_point(uint s, uint n, uint triangle) {
  uint h = s * 0x9e3779b9u + triangle * 0x85ebca6bu;  // a multiplicative hash, then a xorshift-multiply finaliser
  h ^= h >> 16;
  h *= 0x7feb352du;
  h ^= h >> 15;
  h *= 0x846ca68bu;
  h ^= h >> 16;
  vec2 xi = vec2(h & 0xffffu, h >> 16) / 65536.0;
  if (xi.x + xi.y > 1.0) xi = 1.0 - xi;  // uniform in the lower half of the unit cell
  uint u = s % n, v = s / n;
  vec2 w = u + v <= n - 1u ? (vec2(u, v) + xi) / float(n) : (vec2(n - u, n - v) - xi) / float(n);
  return vec3(1.0 - w.x - w.y, w.x, w.y);
}

bool box_holds(uint box, uint i, uint j) {
  return i >= (box & 0xffu) && j >= ((box >> 8) & 0xffu) && i <= ((box >> 16) & 0xffu) && j <= (box >> 24);
}

bool boxes_meet(uint box, uvec4 other) {
  return (box & 0xffu) <= other.z && ((box >> 8) & 0xffu) <= other.w && ((box >> 16) & 0xffu) >= other.x &&
         (box >> 24) >= other.y;
}

// Where occluder c's set-up starts in the winner table (after its pixels' winners).
uint occluder_setup(uint c) { return winner_slot(NU_DISK_PIXELS + c); }

// Whether triangle `index` may hide a sharp emitter: not one of the same material when they all
// have one; with a flat lamp, not one that lies on or behind its plane.
bool may_hide(uint index, uint one_material, bool flat_lamp) {
  GpuTriangle tri = triangle_at(index);
  if (tri.material == one_material) return false;
  return !flat_lamp || before_lamp(view_corner(tri.a)) || before_lamp(view_corner(tri.b)) || before_lamp(view_corner(tri.c));
}

// Gathers the occluder list (see above) and sets its triangles up. Every invocation must call it.
void gather_occluders() {
  uvec4 region = uvec4(sharp_box[0], sharp_box[1], sharp_box[2], sharp_box[3]);
  uint one_material = sharp_material[0] == sharp_material[1] ? sharp_material[0] : 0xffffffffu;
  bool flat_lamp = one_material != 0xffffffffu && lamp_bent == 0u;
  uvec2 chosen = uvec2(0u);  // bit n: this invocation's record entry n is one
  uint mine = 0u;
  for (uint n = 0u; n < cut_count; ++n) {
    GpuCutEntry e = cut[cut_base + cut_slot(n)];
    if ((e.triangle & NU_CUT_SEE_THROUGH) != 0u || !boxes_meet(e.pixels, region) ||
        !may_hide(e.triangle, one_material, flat_lamp))
      continue;
    set_entry_bit(chosen, n);
    ++mine;
  }
  uvec2 scan = workgroup_scan(mine);
  uint next = scan.x;
  if (gl_LocalInvocationID.x == 0u) occluder_count = min(scan.y, NU_SHARP_OCCLUDERS);
  for (uint n = 0u; n < cut_count && next < NU_SHARP_OCCLUDERS; ++n) {
    if (!entry_bit(chosen, n)) continue;
    GpuCutEntry e = cut[cut_base + cut_slot(n)];
    GpuTriangle tri = triangle_at(e.triangle);
    SphericalTriangle t;
    spherical_triangle_setup(view_corner(tri.a), view_corner(tri.b), view_corner(tri.c), t);  // as in the depth pass
    uint setup = occluder_setup(next);
    cut[occluder_entry(next++)] = GpuCutEntry(tri.material, 0.0, e.pixels);
    winner_put(setup, vec4(t.normal, t.plane));
    winner_put(setup + 1u, vec4(t.edge[0], 0.0));
    winner_put(setup + 2u, vec4(t.edge[1], 0.0));
    winner_put(setup + 3u, vec4(t.edge[2], 0.0));
  }
  groupMemoryBarrier();  // the list
  barrier();
}

// Which occluders can hide a part of emitter (a, b, c) of `material`, from the bounding cone of its
// spherical triangle (axis and angular radius r): not one whose cone lies wholly outside an edge
// plane of the occluder's (the plane's unit normal more than sin r from the axis on the outside).
// The occluders that can are a range of the list, packed `first | end << 16` (0: none, and the
// samples need no tests); NU_SHARP_HIDDEN when one occluder hides all of it (the cone wholly
// inside its edges, every corner beyond its plane), and the emitter needs no samples at all.
// Either way the samples would have found the same: this saves their tests, not their outcome (a
// margin keeps rounding from deciding).
#define NU_SHARP_HIDDEN 0xffffffffu
uint occluders_of(vec3 a, vec3 b, vec3 c, uint material) {
  vec3 ua = normalize(a), ub = normalize(b), uc = normalize(c);
  vec3 axis = normalize(ua + ub + uc);
  float cos_r = min(min(dot(axis, ua), dot(axis, ub)), dot(axis, uc));
  if (!(cos_r > 0.5)) return occluder_count > 0u ? occluder_count << 16 : 0u;  // wider than 60 degrees: all
  float margin = sqrt(1.0 - cos_r * cos_r) + 1e-5;
  uint first = occluder_count, end = 0u;
  for (uint k = 0u; k < occluder_count; ++k) {
    if (cut[occluder_entry(k)].triangle == material) continue;  // a triangle of the same lamp
    uint setup = occluder_setup(k);
    vec3 side = vec3(dot(normalize(winner_get(setup + 1u).xyz), axis),
                     dot(normalize(winner_get(setup + 2u).xyz), axis),
                     dot(normalize(winner_get(setup + 3u).xyz), axis));
    if (any(lessThan(side, vec3(-margin)))) continue;  // wholly outside one of its edges
    if (all(greaterThan(side, vec3(margin)))) {
      vec4 plane = winner_get(setup);
      float tolerance = 1e-5 * length(plane.xyz);
      vec3 beyond = sign(plane.w) * (vec3(dot(plane.xyz, a), dot(plane.xyz, b), dot(plane.xyz, c)) - plane.w);
      if (all(greaterThan(beyond, tolerance * vec3(length(a), length(b), length(c))))) return NU_SHARP_HIDDEN;
    }
    first = min(first, k);
    end = k + 1u;
  }
  return first < end ? first | (end << 16) : 0u;
}

// Whether an occluder of `tests` (occluders_of) stands in front of an emitter of `material` along
// d (in pixel i, j), where the emitter is at distance `own`.
bool sample_hidden(uint tests, uint material, vec3 d, float own, uint i, uint j) {
  for (uint c = tests & 0xffffu; c < (tests >> 16); ++c) {
    GpuCutEntry o = cut[occluder_entry(c)];
    if (!box_holds(o.pixels, i, j) || o.triangle == material) continue;  // a triangle of the same lamp
    uint setup = occluder_setup(c);
    if (!winner_covers(setup, d)) continue;
    vec4 plane = winner_get(setup);
    float in_front = plane.w / dot(plane.xyz, d);
    if (in_front > 0.0 && in_front < own) return true;
  }
  return false;
}

// The sharp emitter whose samples hold sample g of the view's sequence: the last e of the first
// `count` with sharp_first[e] <= g (emitters of no samples share the next one's first).
uint sharp_emitter_of(uint g, uint count) {
  uint lo = 0u, hi = count - 1u;
  while (lo < hi) {
    uint mid = (lo + hi + 1u) / 2u;
    if (sharp_first[mid] <= g) lo = mid; else hi = mid - 1u;
  }
  return lo;
}

void add_sharp_sums(uint e, uint all, uint seen, uint lit, uint lit_u, uint lit_v) {
  if (all == 0u) return;
  atomicAdd(sharp_all[e], all);
  atomicAdd(sharp_seen[e], seen);
  atomicAdd(sharp_lit[e], lit);
  atomicAdd(sharp_lit_u[e], lit_u);
  atomicAdd(sharp_lit_v[e], lit_v);
}

// The sharp emitters' share of the view (see above): adds their radiance to `sum` and the disk
// share they take to `weight`. Every invocation must call it, after build_triangle_list.
void shade_sharp_emitters(inout vec3 sum, inout float weight) {
  uint thread = gl_LocalInvocationID.x;
  uint count = sharp_count;
  // Each emitter's exact size, pixels, material and plane, NU_SHARP_PER_THREAD per invocation.
  uint lo = min(thread * NU_SHARP_PER_THREAD, count), hi = min(lo + NU_SHARP_PER_THREAD, count);
  for (uint e = lo; e < hi; ++e) {
    GpuTriangle tri = triangle_at(cut[cut_base + sharp_slot[e]].triangle);
    vec3 a = view_corner(tri.a), b = view_corner(tri.b), c = view_corner(tri.c);
    float area = area_in_pixels(a, b, c);
    sharp_area[e] = area > 0.0 ? area : 0.0;
    atomicMin(sharp_material[0], tri.material);
    atomicMax(sharp_material[1], tri.material);
    if (e == 0u) {
      vec3 normal = normalize(cross(b - a, c - a));
      lamp_plane = vec4(normal, dot(normal, a));
      lamp_bent = 0u;
    }
    uint box = cut[cut_base + sharp_slot[e]].pixels;
    atomicMin(sharp_box[0], box & 0xffu);
    atomicMin(sharp_box[1], (box >> 8) & 0xffu);
    atomicMax(sharp_box[2], (box >> 16) & 0xffu);
    atomicMax(sharp_box[3], box >> 24);
    sharp_all[e] = 0u;
    sharp_seen[e] = 0u;
    sharp_lit[e] = 0u;
    sharp_lit_u[e] = 0u;
    sharp_lit_v[e] = 0u;
  }
  if (thread == 0u) widest_tests = 0u;
  barrier();  // the plane
  for (uint e = lo; e < hi; ++e) {
    GpuTriangle tri = triangle_at(cut[cut_base + sharp_slot[e]].triangle);
    vec3 a = view_corner(tri.a), b = view_corner(tri.b), c = view_corner(tri.c);
    float tolerance = 1e-4 * max(max(length(a), length(b)), length(c));
    vec3 off = abs(vec3(dot(lamp_plane.xyz, a), dot(lamp_plane.xyz, b), dot(lamp_plane.xyz, c)) - lamp_plane.w);
    if (any(greaterThan(off, vec3(tolerance)))) atomicOr(lamp_bent, 1u);
  }
  barrier();
  gather_occluders();
  for (uint e = lo; e < hi; ++e) {
    GpuTriangle tri = triangle_at(cut[cut_base + sharp_slot[e]].triangle);
    uint tests = occluders_of(view_corner(tri.a), view_corner(tri.b), view_corner(tri.c), tri.material);
    sharp_tests[e] = tests;
    if (tests != NU_SHARP_HIDDEN) atomicMax(widest_tests, (tests >> 16) - (tests & 0xffffu));
  }
  barrier();

  // Sample counts: one per side of a pixel of an R = 256 view, the same at every R, within a
  // budget of occluder tests per invocation (at most NU_SHARP_MAX_SIDE^2 each). An emitter that
  // some occluder may hide takes at least NU_SHARP_MIN_TESTED_SIDE (where the budget allows): its
  // share is decided by the samples its shadow's edges cross. One that nothing can hide takes
  // fewer (its samples only weigh see-through attenuation and its radiance), one wholly hidden none.
  uint budget = min(NU_SHARP_SAMPLES_PER_VIEW, NU_SHARP_TESTS_PER_INVOCATION * NU_VIEW_THREADS / max(widest_tests, 1u));
  float largest = clamp(floor(sqrt(float(budget) / float(max(count, 1u)))), NU_SHARP_MIN_SIDE, NU_SHARP_MAX_SIDE);
  float least_tested = min(NU_SHARP_MIN_TESTED_SIDE, largest);
  uint samples = 0u;
  for (uint e = lo; e < hi; ++e) {
    float area = sharp_area[e];
    uint tests = sharp_tests[e];
    float least = tests == 0u ? NU_SHARP_MIN_SIDE : least_tested;
    uint n = area > 0.0 && tests != NU_SHARP_HIDDEN
                 ? uint(clamp(ceil(sqrt(area) * (256.0 / float(NU_VIEW_RES))), least, largest))
                 : 0u;
    sharp_side[e] = n;
    samples += n * n;
  }
  uvec2 scan = workgroup_scan(samples);
  uint first = scan.x, total = scan.y;
  for (uint e = lo; e < hi; ++e) {
    sharp_first[e] = first;
    first += sharp_side[e] * sharp_side[e];
  }
  barrier();

  // The samples, dealt out over the workgroup as one sequence in contiguous shares (so that an
  // invocation sets up few emitters); sums kept per emitter as long as its samples stay in it.
  uint share = (total + NU_VIEW_THREADS - 1u) / NU_VIEW_THREADS;
  uint g0 = min(thread * share, total), g1 = min(g0 + share, total);
  uint e = g0 < g1 ? sharp_emitter_of(g0, count) : 0u;
  uint current = NU_NO_TRIANGLE, material = 0u, n = 0u, emitter_index = 0u, tests = 0u;
  uint all = 0u, seen = 0u, lit = 0u, lit_u = 0u, lit_v = 0u;
  vec3 a = vec3(0.0), b = vec3(0.0), c = vec3(0.0), unit_normal = vec3(0.0);
  float mean_weight = 1.0;
  SphericalTriangle t;
  for (uint g = g0; g < g1; ++g) {
    while (e + 1u < count && sharp_first[e + 1u] <= g) ++e;  // the next emitter (skipping empty ones)
    if (e != current) {
      if (current != NU_NO_TRIANGLE) add_sharp_sums(current, all, seen, lit, lit_u, lit_v);
      all = seen = lit = lit_u = lit_v = 0u;
      current = e;
      emitter_index = cut[cut_base + sharp_slot[e]].triangle;
      GpuTriangle tri = triangle_at(emitter_index);
      material = tri.material;
      a = view_corner(tri.a);
      b = view_corner(tri.b);
      c = view_corner(tri.c);
      spherical_triangle_setup(a, b, c, t);  // it did in the depth pass, which recorded it
      vec3 normal = cross(b - a, c - a);
      float planar = 0.5 * length(normal);
      unit_normal = normal / (2.0 * planar);
      // The mean projected solid angle per unit of planar area (sr per m^2 in view space).
      mean_weight = sharp_area[e] * (3.14159265358979 / float(NU_DISK_PIXELS)) / planar;
      n = sharp_side[e];
      tests = sharp_tests[e];
    }
    vec3 beta = sub_triangle_point(g - sharp_first[e], n, emitter_index);
    vec3 p = beta.x * a + beta.y * b + beta.z * c;
    vec3 d = normalize(p);
    if (!(d.z > 0.0)) continue;
    float w = d.z * abs(dot(unit_normal, d)) / dot(p, p) / mean_weight;
    uint q = uint(min(w * NU_SHARP_WEIGHT_ONE, NU_SHARP_WEIGHT_MAX) + 0.5);
    all += q;
    vec2 at = clamp((d.xy + 1.0) * (0.5 * float(NU_VIEW_RES)), 0.0, float(NU_VIEW_RES - 1));  // in pixels
    uint i = uint(at.x), j = uint(at.y);
    if (sample_hidden(tests, material, d, spherical_triangle_depth(t, d), i, j)) continue;
    seen += q;
    uint through = uint(float(q) * pixel_transmittance(disk_pixel_at(int(i), int(j))) + 0.5);
    lit += through;
    lit_u += uint(float(through) * beta.y * NU_SHARP_BARYCENTRIC_ONE + 0.5);
    lit_v += uint(float(through) * beta.z * NU_SHARP_BARYCENTRIC_ONE + 0.5);
  }
  if (current != NU_NO_TRIANGLE) add_sharp_sums(current, all, seen, lit, lit_u, lit_v);
  barrier();  // the sums

  // Each emitter's share, added by the invocation that sized it (a fixed order).
  for (uint e = lo; e < hi; ++e) {
    float area = sharp_area[e];
    if (!(area > 0.0)) continue;
    uint emitter = cut[cut_base + sharp_slot[e]].triangle;
    GpuTriangle tri = triangle_at(emitter);
    vec3 ea = view_corner(tri.a), eb = view_corner(tri.b), ec = view_corner(tri.c);
    // A triangle is planar: the side it shows is the same in every direction that sees it.
    vec3 centre = ea + eb + ec;
    bool from_back = !(dot(cross(eb - ea, ec - ea), centre) < 0.0);
    bool shows = !from_back || two_sided(emitter);
    uint side = from_back ? 1u : 0u;  // a card's back face: its corners' backs
    // No sample above the horizon (a sliver there): as if unoccluded.
    float share = 1.0, through = 1.0;
    vec3 mean = vec3(1.0 / 3.0);
    if (sharp_tests[e] == NU_SHARP_HIDDEN) {
      share = through = 0.0;
    } else if (sharp_all[e] > 0u) {
      share = float(sharp_seen[e]) / float(sharp_all[e]);
      through = float(sharp_lit[e]) / float(sharp_all[e]);
      if (sharp_lit[e] > 0u) {
        vec2 uv = vec2(sharp_lit_u[e], sharp_lit_v[e]) / (float(sharp_lit[e]) * NU_SHARP_BARYCENTRIC_ONE);
        mean = vec3(max(0.0, 1.0 - uv.x - uv.y), uv);
      }
    }
    weight += area * share;
    if (shows && through > 0.0)
      sum += (area * through) * (mean.x * radiance_at(tri.a + side) + mean.y * radiance_at(tri.b + side) +
                                 mean.z * radiance_at(tri.c + side));
  }
}
#endif
