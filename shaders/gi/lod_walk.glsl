// The hemisphere view kernel's walk over the cut (see the header of gi/hemisphere_view.comp):
// from the roots through the view hierarchy's nodes, culling those a view cannot see, then down
// the LOD levels, drawing every triangle of the cut with the pass given. Included by the kernel
// after draw().

// Whether anything below `node` can show in this view: not if its bounding sphere lies below the
// horizon (no pixel direction points there), nor if it has a normal cone and every triangle below
// faces away from the view origin: with the sphere's centre c (view space), radius r, the cone's
// axis at angle theta from c and its half-angle alpha, every normal n and point x below satisfy
// n . x >= |c| cos(theta + alpha) - r, so all face away when that is positive.
bool node_visible(GpuClusterNode node) {
  vec3 c = to_view_space(view_rotation, node.centre, view_point, view_offset);
  float dist = length(c);
  float slack = 1e-4 * (dist + node.radius);  // far above the view transform's rounding
  if (c.z + node.radius + slack <= 0.0) return false;
  if (node.cone_cos > 0.0 && dist > node.radius) {
    float cos_theta = dot(c, view_rotation * node.cone_axis) / dist;
    float sin_theta = sqrt(max(0.0, 1.0 - cos_theta * cos_theta));
    float sin_alpha = sqrt(max(0.0, 1.0 - node.cone_cos * node.cone_cos));
    if (dist * (cos_theta * node.cone_cos - sin_theta * sin_alpha) > node.radius + slack) return false;
  }
  return true;
}

// The exclusive prefix sum of `value` over the workgroup's invocations (x) and their total (y);
// every invocation must call it. Two levels over shared uvec4 words, eight invocations a group:
// each reads its group's eight values in two loads and the groups' totals in two more (on llvmpipe
// every shared-memory access is a loop over the SIMD lanes, whatever its width, so a few wide
// reads and two barriers cost far less than a Hillis-Steele scan's twelve rounds of them).
// Integer sums: the same whatever the grouping. Two calls in a row need no barrier between them.
uvec2 workgroup_scan(uint value) {
  uint thread = gl_LocalInvocationID.x;
  scan_values[thread / 4u][thread % 4u] = value;
  barrier();
  uint group = thread / 8u, lane = thread % 8u;
  uvec4 lo = scan_values[2u * group], hi = scan_values[2u * group + 1u];
  uint within = (lane > 0u ? lo.x : 0u) + (lane > 1u ? lo.y : 0u) + (lane > 2u ? lo.z : 0u) +
                (lane > 3u ? lo.w : 0u) + (lane > 4u ? hi.x : 0u) + (lane > 5u ? hi.y : 0u) + (lane > 6u ? hi.z : 0u);
  if (lane == 7u) scan_groups[group / 4u][group % 4u] = within + value;
  barrier();
  uvec4 g0 = scan_groups[0], g1 = scan_groups[1];  // NU_VIEW_THREADS = 64: eight groups
  uint before = (group > 0u ? g0.x : 0u) + (group > 1u ? g0.y : 0u) + (group > 2u ? g0.z : 0u) +
                (group > 3u ? g0.w : 0u) + (group > 4u ? g1.x : 0u) + (group > 5u ? g1.y : 0u) +
                (group > 6u ? g1.z : 0u);
  return uvec2(before + within, g0.x + g0.y + g0.z + g0.w + g1.x + g1.y + g1.z + g1.w);
}

// Entry e of list `list` (2: the roots). An if, not ?:, so that only the table asked for is read.
uvec2 lod_entry(uint list, uint e) {
  if (list == 2u) return root_at(e);
  return lod_list[list][e];
}

// The entry e of the list walked now that holds its k-th item: lod_prefix[e] <= k < lod_prefix[e + 1]
// (x), and lod_prefix[e] (y; lod_prefix[0] is 0).
uvec2 lod_entry_of(uint k, uint entries) {
  uint lo = 0u, hi = entries - 1u, lo_prefix = 0u;
  while (lo < hi) {
    uint mid = (lo + hi + 1u) / 2u;
    uint at = lod_prefix[mid];
    if (at <= k) {
      lo = mid;
      lo_prefix = at;
    } else {
      hi = mid - 1u;
    }
  }
  return uvec2(lo, lo_prefix);
}

// One item of the list walked now (the k-th of `total`): a node's or a triangle's `index`, and
// what it would hand on, `child`: a node that can show always does (reach = +inf), a triangle
// with children where its nearest point (`distance`) is closer than `reach` times the round's
// tightening (see walk()). On the depth pass's first visit (`first_visit`), culled nodes are
// counted and the regions of change detection of the nodes entered noted (regions_walked).
struct WalkItem {
  uint index;
  bool node;
  float distance, reach;  // reach < 0: hands on nothing
  uvec2 child;
};

bool hands_on(WalkItem item, float tighten) { return item.reach >= 0.0 && item.distance < item.reach * tighten; }

WalkItem walk_item(uint k, uint total, uint source, uint entries, bool first_visit) {
  WalkItem item = WalkItem(0u, false, 0.0, -1.0, uvec2(0u));
  if (k >= total) return item;
  uvec2 at = lod_entry_of(k, entries);
  uvec2 entry = lod_entry(source, at.x);
  item.index = entry.x + (k - at.y);
  uint level = nu_walk_level(entry.y);
  item.node = level == NU_NODE_LEVEL;
  if (item.node) {
    GpuClusterNode n = node_at(item.index);
    if (node_visible(n)) {
      item.reach = uintBitsToFloat(0x7f800000u);  // +inf: always
      item.child = uvec2(n.first, n.count_level);
      if (first_visit && n.region < NU_CHANGE_REGIONS)
        regions_walked[n.region / 32u] |= 1u << (n.region % 32u);
    } else if (first_visit) {
      culled_count += n.triangles;
    }
  } else {
    GpuChildRange range = child_range(item.index);
    if (range.count > 0u) {
      GpuTriangle tri = triangle_at(item.index);
      item.distance = distance_to_triangle(view_corner(tri.a), view_corner(tri.b), view_corner(tri.c));
      item.reach = range.distance_threshold * u_lod_scale;
      item.child = nu_walk_entry(range.first, range.count, level + 1u);
    }
  }
  return item;
}

// Whether the walk of `pass` counts what the view visits, culls and leaves out: a view's first walk
// (render_view), the recording walk or, where every pass walks, the depth pass's.
bool counts_the_cut(int pass) { return pass == PASS_RECORD || pass == PASS_DEPTH; }

// Ranges of at most this many items may be merged with the range before them (so that a merged
// entry of a step's NU_VIEW_THREADS items stays within the entry's 16-bit count).
#define NU_LOD_MERGE_MAX_COUNT 1023u

// One step's slots in the next list (ballot_step): `slot`, where this item's entry goes counted
// from the list's fill (for a start the starts below it, for a joining item its start's);
// `entries`, the entries the step adds (the same in every invocation); `starts`, whether this
// item starts an entry; `joined`, the step's join ballot (merged_entry).
struct StepSlots {
  uint slot, entries;
  bool starts;
  uvec2 joined;
};

// The invocations that hand on a range (`emit`) learn where it goes, in item order and the same on
// every run: a range that starts where the range of the item before it in the step ends, of the
// same level, joins that item's entry instead of taking one of its own (the children of
// neighbouring triangles are neighbours: a round's entries shrink by up to the step's length, and
// the items they enumerate stay the same, in the same order). Each invocation that starts an
// entry sets its bit in the step's start ballot, each that joins one its bit in the join ballot.
// The ballots alternate with the step's parity: the ballot of step s + 1 is cleared while step s
// is between its barriers, when nobody reads it. Every invocation must call it.
StepSlots ballot_step(bool emit, uvec2 child, uint step) {
  uint thread = gl_LocalInvocationID.x;
  uint parity = step & 1u;
  uint count = nu_walk_count(child.y), level = nu_walk_level(child.y);
  bool mergeable = emit && count <= NU_LOD_MERGE_MAX_COUNT;
  // This item's range end for the next invocation to join (none: ~0), and its level, once the
  // last step's merged_entry calls are done with the table.
  barrier();
  step_ends[thread] = uvec2(mergeable ? child.x + count : 0xffffffffu, level);
  barrier();
  uvec2 before = step_ends[max(thread, 1u) - 1u];
  bool joins = mergeable && thread > 0u && before.x == child.x && before.y == level;
  bool starts = emit && !joins;
  // One atomic for either ballot, its word picked per invocation (starts and joins exclude each
  // other): on llvmpipe each atomic is a loop over the SIMD lanes whether or not a lane takes part,
  // and a word chosen per lane costs that loop no more than a constant one.
  if (starts || joins) atomicOr(step_ballot[parity][(joins ? 2u : 0u) + thread / 32u], 1u << (thread % 32u));
  if (thread == 0u) step_ballot[parity ^ 1u] = uvec4(0u);  // the next step's
  barrier();
  uvec4 words = step_ballot[parity];  // NU_VIEW_THREADS = 64: starts in xy, joins in zw
  uint entries = bitCount(words.x) + bitCount(words.y);  // starts in all
  // starts at or below this invocation (bits 0 .. thread % 32 of its word, and the word below)
  uint upto = thread < 32u ? bitCount(words.x & ((2u << thread) - 1u))
                           : bitCount(words.x) + bitCount(words.y & ((2u << (thread - 32u)) - 1u));
  return StepSlots(emit ? upto - 1u : 0u, entries, starts, words.zw);
}

// The entry a start writes: its range extended over the items that join it, those right after
// it in the step that set their bit in the join ballot (bit operations, not a loop: llvmpipe
// allows each invocation 65,535 loop iterations in all).
uvec2 merged_entry(uvec2 child, StepSlots slots) {
  uint thread = gl_LocalInvocationID.x;
  // The first item after this one that does not join: the end of the run.
  uint after = thread + 1u, stop = NU_VIEW_THREADS;
  uint w0 = slots.joined.x, w1 = slots.joined.y;  // NU_VIEW_THREADS = 64: two words
  uint gaps0 = after < 32u ? ~w0 & ~((1u << after) - 1u) : 0u;  // non-joining items >= after, word 0
  uint gaps1 = after >= NU_VIEW_THREADS ? 0u : ~w1 & (after <= 32u ? 0xffffffffu : ~((1u << (after - 32u)) - 1u));
  if (gaps0 != 0u) stop = uint(findLSB(gaps0));
  else if (gaps1 != 0u) stop = 32u + uint(findLSB(gaps1));
  uint last = stop - 1u;
  return last == thread ? child
                        : nu_walk_entry(child.x, step_ends[last].x - child.x, nu_walk_level(child.y));
}

// 2^-n, exactly, from its bits (n < 127).
float power_of_half(uint n) { return uintBitsToFloat((127u - n) << 23); }

// Walks the cut (see the header) and draws it with `pass`. Every invocation must call it. The
// host builds the tree with every cluster at one depth and at most NU_MAX_CLUSTERS of them, so
// the rounds over nodes come first and their lists never fill: a node is never refused a slot.
//
// A round whose refinements do not all fit in the next list must not refuse them in item order:
// a coarse triangle next to the view point, drawn in place of its children, can cover the whole
// view with its back (an inward sphere's chords lie in front of its surface) and the view goes
// black. Such a round is decided again with its refinement distances halved as often as it takes
// for what still refines to fit (found by bisection, at most NU_LOD_TIGHTENINGS halvings; beyond
// that in item order as before): the nearest triangles keep their refinement and the farther
// ones are drawn as they are and counted as overflows. The triangles that refine at no distance are drawn in the first pass, once.
#define WALK_FIRST 0u
#define WALK_COUNT 1u
#define WALK_FINAL 2u
#define WALK_DONE 3u

void walk(int pass, inout vec3 sum, inout float weight) {
  uint thread = gl_LocalInvocationID.x;
  uint source = 2u;  // 2: the roots
  uint entries = pass == PASS_OPTICAL_DEPTH || pass == PASS_GLOW ? u_see_through_root_count : u_root_count;
  uint step = 0u;  // the walk's steps of NU_VIEW_THREADS items, over all rounds (ballot parity)
  if (thread == 0u) {
    lod_refines[0] = 0u;
    step_ballot[0] = uvec4(0u);
  }
  barrier();
  for (uint round = 0u; round <= NU_MAX_LOD_LEVELS + NU_MAX_CLUSTER_TREE_DEPTH && entries > 0u; ++round) {
    uint target = round & 1u;
    // The prefix of the entries' item counts, in parallel: each thread sums a contiguous chunk of
    // entries and a scan over the chunk sums gives each chunk its start (integer sums, the same
    // whatever the grouping).
    uint per = (entries + NU_VIEW_THREADS - 1u) / NU_VIEW_THREADS;
    uint lo = min(thread * per, entries), hi = min(lo + per, entries);
    uint chunk_items = 0u;
    bool chunk_refines = false;
    for (uint e = lo; e < hi; ++e) {
      uvec2 entry = lod_entry(source, e);
      uint level = nu_walk_level(entry.y);
      bool node = level == NU_NODE_LEVEL;
      chunk_items += nu_walk_count(entry.y);
      if (counts_the_cut(pass) && !node) visited_count += nu_walk_count(entry.y);
      // A root of triangles, not of nodes: the view stands in no regions, so it may see them all.
      if (counts_the_cut(pass) && source == 2u && !node) regions_walked = uvec2(~0u);
      chunk_refines = chunk_refines || node || level_distance_threshold(level) > 0.0;
    }
    if (thread == 0u) lod_refines[(round + 1u) & 1u] = 0u;  // for the next round; nobody reads it in this one
    uvec2 scan = workgroup_scan(chunk_items);
    uint before = scan.x, total = scan.y;
    for (uint e = lo; e < hi; ++e) {
      lod_prefix[e] = before;
      before += nu_walk_count(lod_entry(source, e).y);
    }
    if (chunk_refines) atomicOr(lod_refines[round & 1u], 1u);
    barrier();
    if (lod_refines[round & 1u] == 0u) {
      // Finest levels only (or LOD off): draw every triangle, no list to fill.
      for (uint k = thread; k < total; k += NU_VIEW_THREADS) {
        uvec2 at = lod_entry_of(k, entries);
        draw(lod_entry(source, at.x).x + (k - at.y), pass, sum, weight);
      }
      break;
    }
    // The round's passes over its items (one loop, so that the kernel holds one copy of it):
    // WALK_FIRST draws what refines at no distance and queues the rest; only if the list was
    // too small, WALK_COUNT passes bisect the halvings at which the refinements fit, and
    // WALK_FINAL queues those and draws the others.
    uint phase = WALK_FIRST;
    // Bisection over the halvings: `fewest_fit` is the fewest known to fit (NU_LOD_TIGHTENINGS + 1:
    // none known), every count below `fewest_open` is known not to.
    uint fewest_open = 1u, fewest_fit = NU_LOD_TIGHTENINGS + 1u;
    float tighten = 1.0;
    // The entries of the list `target` so far, and whether a start found it full: the same in
    // every invocation (from the steps' ballots), so kept in registers, not shared memory.
    uint filled = 0u;
    while (phase != WALK_DONE) {
      bool refused = false;
      for (uint base = 0u; base < total; base += NU_VIEW_THREADS) {
        uint k = base + thread;
        WalkItem item = walk_item(k, total, source, entries, counts_the_cut(pass) && phase == WALK_FIRST);
        bool emit = hands_on(item, tighten);
        StepSlots slots = ballot_step(emit, item.child, step);
        uint slot = filled + slots.slot;
        bool queued = emit && slot < NU_LOD_LIST_CAPACITY;
        if (queued && slots.starts && phase != WALK_COUNT) lod_list[target][slot] = merged_entry(item.child, slots);
        // FIRST draws what refines at no distance; FINAL what would refine but was left out (one
        // call of draw(): each is a copy of the rasterizer in the compiled kernel).
        bool wanted = hands_on(item, 1.0), left_out = wanted && !queued;
        if (phase == WALK_FINAL && counts_the_cut(pass) && left_out) ++overflow_count;
        bool drawn = phase == WALK_FIRST ? k < total && !emit : phase == WALK_FINAL && left_out;
        if (drawn && !item.node) draw(item.index, pass, sum, weight);
        // Some start's slot is past the list (the first emitting item of a step always starts).
        refused = refused || filled + slots.entries > NU_LOD_LIST_CAPACITY;
        filled = min(filled + slots.entries, NU_LOD_LIST_CAPACITY);
        ++step;
      }
      // The next phase (the same in every invocation).
      if (phase == WALK_FIRST) {
        phase = refused ? WALK_COUNT : WALK_DONE;
      } else if (phase == WALK_COUNT) {
        bool fits = filled < NU_LOD_LIST_CAPACITY;  // a list filled exactly counts as full
        uint tried = (fewest_open + fewest_fit) / 2u;
        if (fits) fewest_fit = tried; else fewest_open = tried + 1u;
        if (fewest_open >= fewest_fit) phase = WALK_FINAL;
      } else {
        phase = WALK_DONE;
      }
      if (phase == WALK_COUNT) tighten = power_of_half((fewest_open + fewest_fit) / 2u);
      if (phase == WALK_FINAL)  // if none fits: item order, as far as the list goes
        tighten = fewest_fit <= NU_LOD_TIGHTENINGS ? power_of_half(fewest_fit) : 1.0;
      if (phase != WALK_DONE) filled = 0u;
    }
    entries = filled;
    source = target;
    barrier();  // the list, before the next round reads it
  }
}
