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
  // Clip at the horizon: a triangle loses at most one corner, leaving at most four vertices.
  vec3 corner[3] = vec3[3](a, b, c);
  vec3 poly[4];
  int n = 0;
  for (int i = 0; i < 3; ++i) {
    vec3 p = corner[i], q = corner[(i + 1) % 3];
    if (p.z >= 0.0) poly[n++] = p;
    if ((p.z >= 0.0) != (q.z >= 0.0)) {
      vec3 x = mix(p, q, p.z / (p.z - q.z));
      x.z = 0.0;
      poly[n++] = x;
    }
  }
  if (n < 3) return 0.0;
  float sum = 0.0;
  for (int i = 0; i < n; ++i) {
    vec3 p = poly[i], q = poly[(i + 1) % n];
    float lp = length(p), lq = length(q);
    if (lp > 0.0 && lq > 0.0) sum += lambert_edge(p / lp, q / lq);
  }
  return 0.5 * abs(sum);
}
