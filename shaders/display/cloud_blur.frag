#version 430
// One direction of the clouds' blur by depth (run along x, then along y): a Gaussian whose radius
// in pixels is a fixed softness in metres at the distance of the nearest cloud in the window
// (u_softness * u_focal / distance, at most NU_CLOUD_BLUR_TAPS): a near cloud's edge softens over
// more pixels than a far one's, by the same amount of sky. The kernel is normalized, so what comes
// out lies between what goes in (bounded). A cloud farther than the opaque surface a pixel shows
// does not bleed onto it: its samples count as clear sky there (the edge feathers out, not over a
// mountain in front). Output: premultiplied cloud radiance and alpha = 1 - exp(-tau), and the
// nearest cloud's distance over the window (for the next direction and the feather).
#define NU_CLOUD_BLUR_TAPS 8

uniform sampler2D u_source;  // first direction: the cloud pass's glow (sum, count); second: premultiplied
uniform sampler2D u_tau;     // first direction: the cloud pass's optical depth
uniform sampler2D u_near;    // the nearest cloud's distance per pixel (second direction: over the first's window)
uniform sampler2D u_near_raw;  // the cloud pass's nearest distance per pixel
uniform sampler2D u_opaque;  // a: the opaque surface's distance
uniform ivec2 u_step;        // (1, 0) or (0, 1)
uniform int u_first;         // 1: the source is the cloud pass's
uniform float u_focal;       // pixels per unit of tan(angle): height / 2 / tan(fov / 2)
uniform float u_softness;    // metres; 0: no blur

layout(location = 0) out vec4 o_cloud;  // premultiplied radiance, alpha
layout(location = 1) out float o_near;

vec4 cloud_at(ivec2 q) {
  if (u_first == 0) return texelFetch(u_source, q, 0);
  vec4 glow = texelFetch(u_source, q, 0);
  float alpha = 1.0 - exp(-max(texelFetch(u_tau, q, 0).r, 0.0));
  return glow.a > 0.0 ? vec4(glow.rgb / glow.a * alpha, alpha) : vec4(0.0);
}

void main() {
  ivec2 p = ivec2(gl_FragCoord.xy);
  ivec2 last = textureSize(u_source, 0) - 1;
  float surface = texelFetch(u_opaque, p, 0).a;
  float nearest = 1e30;
  for (int k = -NU_CLOUD_BLUR_TAPS; k <= NU_CLOUD_BLUR_TAPS; ++k) {
    float d = texelFetch(u_near, clamp(p + k * u_step, ivec2(0), last), 0).r;
    if (d < surface) nearest = min(nearest, d);
  }
  o_near = nearest;
  float radius = nearest < 1e29 ? min(u_softness * u_focal / nearest, float(NU_CLOUD_BLUR_TAPS)) : 0.0;
  if (!(radius >= 0.5)) {
    o_cloud = cloud_at(p);
    return;
  }
  float sigma = 0.5 * radius;
  vec4 sum = vec4(0.0);
  float weights = 0.0;
  for (int k = -NU_CLOUD_BLUR_TAPS; k <= NU_CLOUD_BLUR_TAPS; ++k) {
    if (float(abs(k)) > radius) continue;
    ivec2 q = clamp(p + k * u_step, ivec2(0), last);
    float w = exp(-float(k * k) / (2.0 * sigma * sigma));
    bool behind = texelFetch(u_near_raw, q, 0).r >= surface;
    sum += behind ? vec4(0.0) : w * cloud_at(q);
    weights += w;
  }
  o_cloud = sum / weights;
}
