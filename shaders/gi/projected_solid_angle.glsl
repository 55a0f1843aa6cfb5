// The exact cosine-weighted solid angle of a triangle seen from the view origin (view space):
// the integral of cos(theta) over the directions it covers above the horizon, which is its share
// of the view's disk times pi (the Nusselt analogue). Large triangles are clipped at z = 0 in 3D
// (exact: the horizon is a plane through the origin) and summed with Lambert's formula
// 1/2 sum_edges angle(u, v) * (u x v).z / |u x v|. For small ones Lambert's terms nearly cancel
// in float, so they use the solid angle of Van Oosterom and Strackee (stable at any size) times
// the cosine at the centroid direction, whose error is second order in the triangle's angle.

// Below this span (the sine of the largest angle between two vertex directions, about 1.1
// degrees) the small-triangle formula is more accurate than Lambert's in float; its relative
// error is below span^2, 4e-4.
const float kSmallTriangleSpan = 0.02;

// Lambert's term of the great-circle edge from unit u to unit v.
float lambert_edge(vec3 u, vec3 v) {
  vec3 w = cross(u, v);
  float s = length(w);
  return s > 0.0 ? atan(s, dot(u, v)) * (w.z / s) : 0.0;
}

// Lambert's term of the polygon edge from p to q (not unit; nothing for a vertex at the origin).
float lambert_polygon_edge(vec3 p, vec3 q) {
  float lp = length(p), lq = length(q);
  return lp > 0.0 && lq > 0.0 ? lambert_edge(p / lp, q / lq) : 0.0;
}

// Where the edge from p to q crosses the horizon z = 0 (used only where it does).
vec3 horizon_crossing(vec3 p, vec3 q) {
  vec3 x = mix(p, q, p.z / (p.z - q.z));
  x.z = 0.0;
  return x;
}

float projected_solid_angle(vec3 a, vec3 b, vec3 c) {
  vec3 ua = normalize(a), ub = normalize(b), uc = normalize(c);
  float span = max(max(length(cross(ua, ub)), length(cross(ub, uc))), length(cross(uc, ua)));
  if (min(min(ua.z, ub.z), uc.z) > 0.0 && span < kSmallTriangleSpan && dot(ua, ub) > 0.0 && dot(ub, uc) > 0.0) {
    // tan(omega / 2) = |a . (b x c)| / (|a||b||c| + (a.b)|c| + (b.c)|a| + (c.a)|b|), with the
    // triple product taken over edge vectors so that it keeps its precision.
    float triple = abs(dot(a, cross(b - a, c - a))) / (length(a) * length(b) * length(c));
    float omega = 2.0 * atan(triple, 1.0 + dot(ua, ub) + dot(ub, uc) + dot(uc, ua));
    return omega * normalize(ua + ub + uc).z;
  }
  // Clip at the horizon: a triangle loses at most one corner, leaving at most four vertices. Going
  // round a, b, c, each corner above the horizon is kept and each edge that crosses it adds its
  // crossing: six candidates in that order, the n-th kept one becomes vertex n. Chosen by selects,
  // not by appending to an array (on llvmpipe an array written at a per-invocation index is a loop
  // over the SIMD lanes).
  vec3 candidate[6] = vec3[6](a, horizon_crossing(a, b), b, horizon_crossing(b, c), c, horizon_crossing(c, a));
  bool above[3] = bool[3](a.z >= 0.0, b.z >= 0.0, c.z >= 0.0);
  vec3 poly0 = vec3(0.0), poly1 = vec3(0.0), poly2 = vec3(0.0), poly3 = vec3(0.0);
  int n = 0;
  for (int i = 0; i < 6; ++i) {
    bool kept = i % 2 == 0 ? above[i / 2] : above[i / 2] != above[(i / 2 + 1) % 3];
    if (kept) {
      poly0 = n == 0 ? candidate[i] : poly0;
      poly1 = n == 1 ? candidate[i] : poly1;
      poly2 = n == 2 ? candidate[i] : poly2;
      poly3 = n == 3 ? candidate[i] : poly3;
      ++n;
    }
  }
  if (n < 3) return 0.0;
  // Lambert's sum over the edges in order: 0-1, 1-2, 2-0 (three vertices) or 2-3, 3-0 (four).
  float sum = 0.0;
  sum += lambert_polygon_edge(poly0, poly1);
  sum += lambert_polygon_edge(poly1, poly2);
  sum += lambert_polygon_edge(poly2, n == 3 ? poly0 : poly3);
  if (n == 4) sum += lambert_polygon_edge(poly3, poly0);
  return 0.5 * abs(sum);
}
