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

// Whether the view refines triangle `index` (whose children are `range`): where its nearest point
// is closer than its own refinement distance (GpuChildRange), scaled to the view's resolution.
bool refine(uint index, GpuChildRange range) {
  GpuTriangle tri = triangles[index];
  return distance_to_triangle(view_corner(tri.a), view_corner(tri.b), view_corner(tri.c)) <
         range.distance_threshold * u_lod_scale;
}

// The inclusive prefix sum of `value` over the workgroup's invocations (Hillis-Steele, in
// emit_scan); every invocation must call it. emit_scan[NU_VIEW_THREADS - 1] is then the total.
uint workgroup_inclusive_scan(uint value) {
  uint thread = gl_LocalInvocationID.x;
  emit_scan[thread] = value;
  barrier();
  for (uint offset = 1u; offset < NU_VIEW_THREADS; offset <<= 1u) {
    uint add = thread >= offset ? emit_scan[thread - offset] : 0u;
    barrier();
    emit_scan[thread] += add;
    barrier();
  }
  return emit_scan[thread];
}

uvec2 lod_entry(uint list, uint e) { return list == 2u ? roots[e] : lod_list[list][e]; }

// The entry e of the list walked now that holds its k-th item: lod_prefix[e] <= k < lod_prefix[e + 1].
uint lod_entry_of(uint k, uint entries) {
  uint lo = 0u, hi = entries - 1u;
  while (lo < hi) {
    uint mid = (lo + hi + 1u) / 2u;
    if (lod_prefix[mid] <= k) lo = mid; else hi = mid - 1u;
  }
  return lo;
}

// Walks the cut (see the header) and draws it with `pass`. Every invocation must call it. The
// host builds the tree with every cluster at one depth and at most NU_MAX_CLUSTERS of them, so
// the rounds over nodes come first and their lists never fill: a node is never refused a slot.
void walk(int pass, inout vec3 sum, inout float weight) {
  uint thread = gl_LocalInvocationID.x;
  uint source = 2u;  // 2: the roots
  uint entries = pass >= PASS_OPTICAL_DEPTH ? u_see_through_root_count : u_root_count;
  uint step = 0u;  // the walk's steps of NU_VIEW_THREADS items, over all rounds (ballot parity)
  if (thread == 0u) {
    lod_refines[0] = 0u;
    for (uint w = 0u; w < NU_VIEW_THREADS / 32u; ++w) emit_ballot[0][w] = 0u;
  }
  barrier();
  for (uint round = 0u; round <= NU_MAX_LOD_LEVELS + NU_MAX_CLUSTER_TREE_DEPTH && entries > 0u; ++round) {
    uint target = round & 1u;
    // The prefix of the entries' item counts, in parallel: each thread sums a contiguous chunk of
    // entries and a scan over the chunk sums gives each chunk its start (integer sums, the same
    // whatever the grouping).
    uint per = (entries + NU_VIEW_THREADS - 1u) / NU_VIEW_THREADS;
    uint lo = min(thread * per, entries), hi = min(lo + per, entries);
    uint chunk_items = 0u, chunk_visited = 0u;
    bool chunk_refines = false;
    for (uint e = lo; e < hi; ++e) {
      uvec2 entry = lod_entry(source, e);
      uint level = entry.y & 0xffffu;
      bool node = level == NU_NODE_LEVEL;
      chunk_items += entry.y >> 16;
      if (!node) chunk_visited += entry.y >> 16;
      chunk_refines = chunk_refines || node || levels[level].distance_threshold > 0.0;
    }
    if (thread == 0u) {
      lod_filled[target] = 0u;
      lod_refines[(round + 1u) & 1u] = 0u;  // for the next round; nobody reads it in this one
    }
    uint before = workgroup_inclusive_scan(chunk_items) - chunk_items;
    for (uint e = lo; e < hi; ++e) {
      lod_prefix[e] = before;
      before += lod_entry(source, e).y >> 16;
    }
    if (thread == NU_VIEW_THREADS - 1u) lod_prefix[entries] = before;
    if (chunk_refines) atomicOr(lod_refines[round & 1u], 1u);
    if (pass == PASS_DEPTH && chunk_visited > 0u) atomicAdd(visited, chunk_visited);
    barrier();
    uint total = lod_prefix[entries];
    if (lod_refines[round & 1u] == 0u) {
      // Finest levels only (or LOD off): draw every triangle, no list to fill.
      for (uint k = thread; k < total; k += NU_VIEW_THREADS) {
        uint e = lod_entry_of(k, entries);
        draw(lod_entry(source, e).x + (k - lod_prefix[e]), pass, sum, weight);
      }
      break;
    }
    for (uint base = 0u; base < total; base += NU_VIEW_THREADS) {
      uint k = base + thread;
      uint index = 0u, emit = 0u;
      bool node = false;
      uvec2 child = uvec2(0u);
      if (k < total) {
        uint e = lod_entry_of(k, entries);
        uvec2 entry = lod_entry(source, e);
        index = entry.x + (k - lod_prefix[e]);
        uint level = entry.y & 0xffffu;
        node = level == NU_NODE_LEVEL;
        if (node) {
          GpuClusterNode n = nodes[index];
          if (node_visible(n)) {
            emit = 1u;
            child = uvec2(n.first, n.count_level);
          } else if (pass == PASS_DEPTH) {
            atomicAdd(culled, n.triangles);
          }
        } else {
          GpuChildRange range = children[index];
          if (range.count > 0u && refine(index, range)) {
            emit = 1u;
            child = uvec2(range.first, (range.count << 16) | (level + 1u));
          }
        }
      }
      // Slots in item order: the invocations that emit set their bit in this step's ballot, and each
      // counts the bits below its own (one barrier where a prefix sum takes twelve).
      uint ballot = step & 1u;
      if (emit == 1u) atomicOr(emit_ballot[ballot][thread / 32u], 1u << (thread % 32u));
      barrier();
      uint before = 0u, emitted = 0u;
      for (uint w = 0u; w < NU_VIEW_THREADS / 32u; ++w) {
        uint word = emit_ballot[ballot][w];
        emitted += bitCount(word);
        if (w < thread / 32u) before += bitCount(word);
        else if (w == thread / 32u) before += bitCount(word & ((1u << (thread % 32u)) - 1u));
      }
      uint slot = lod_filled[target] + before;
      bool queued = emit == 1u && slot < NU_LOD_LIST_CAPACITY;
      if (queued) lod_list[target][slot] = child;
      if (k < total && !queued && !node) draw(index, pass, sum, weight);
      if (pass == PASS_DEPTH && emit == 1u && !queued) atomicAdd(overflows, 1u);
      barrier();
      if (thread == 0u) {
        lod_filled[target] = min(lod_filled[target] + emitted, NU_LOD_LIST_CAPACITY);
        for (uint w = 0u; w < NU_VIEW_THREADS / 32u; ++w) emit_ballot[ballot ^ 1u][w] = 0u;  // the next step's
      }
      barrier();
      ++step;
    }
    entries = lod_filled[target];
    source = target;
    barrier();
  }
}

