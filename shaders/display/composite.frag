#version 430
// The opaque image seen through the see-through layers: times exp(-tau), plus the layers' mean
// radiance times what they absorb, 1 - exp(-tau) (the kernel's rule); then the clouds over it,
// blurred by depth (cloud_blur.frag) and feathered with noise: where the blur moved a pixel's alpha
// (the silhouette), value noise at a fixed size in metres at the cloud's distance moves it by up to
// u_feather of that change, clamped to [0, 1]; inside a cloud nothing changes. Target 1 holds the
// log2 of the luminance of pixels that see light, and their count, whose mipmapped means drive the
// automatic exposure (engine/render/exposure.h: a black sky must not pull the exposure up).
#include "gpu_layout.h"

uniform sampler2D u_opaque;
uniform sampler2D u_glow;
uniform sampler2D u_tau;
uniform sampler2D u_cloud;        // blurred: premultiplied radiance, alpha
uniform sampler2D u_cloud_near;   // the nearest cloud's distance (the blur's)
uniform sampler2D u_cloud_tau;    // the clouds' optical depth before the blur
uniform float u_focal;            // pixels per unit of tan(angle)
uniform float u_feather;          // share of the blur's change the noise may add or take
uniform float u_noise_size;       // metres: the noise's cell at the cloud's distance
uniform ivec4 u_cloud_box;        // pixels [x0, x1) x [y0, y1) where the cloud targets hold this frame's

in vec2 v_uv;
layout(location = 0) out vec4 o_colour;
layout(location = 1) out vec2 o_log_luminance;  // (log2 luminance, 1) where lit, else 0

float hash(vec2 cell) { return fract(sin(dot(cell, vec2(127.1, 311.7))) * 43758.5453); }

// Value noise in [0, 1], smooth between integer cells.
float value_noise(vec2 x) {
  vec2 i = floor(x), f = x - i;
  vec2 u = f * f * (3.0 - 2.0 * f);
  return mix(mix(hash(i), hash(i + vec2(1, 0)), u.x), mix(hash(i + vec2(0, 1)), hash(i + vec2(1, 1)), u.x), u.y);
}

void main() {
  ivec2 p = ivec2(gl_FragCoord.xy);
  vec3 behind = texelFetch(u_opaque, p, 0).rgb;
  vec4 glow = texelFetch(u_glow, p, 0);
  float through = exp(-max(texelFetch(u_tau, p, 0).r, 0.0));
  vec3 colour = behind * through + (glow.a > 0.0 ? glow.rgb / glow.a : vec3(0.0)) * (1.0 - through);
  bool in_box = all(greaterThanEqual(p, u_cloud_box.xy)) && all(lessThan(p, u_cloud_box.zw));
  vec4 cloud = in_box ? texelFetch(u_cloud, p, 0) : vec4(0.0);
  if (cloud.a > 0.0) {
    float sharp = 1.0 - exp(-max(texelFetch(u_cloud_tau, p, 0).r, 0.0));
    float near = texelFetch(u_cloud_near, p, 0).r;
    float cell = near < 1e29 ? max(u_noise_size * u_focal / near, 1.0) : 1.0;  // pixels
    float alpha = clamp(cloud.a + u_feather * (2.0 * value_noise(gl_FragCoord.xy / cell) - 1.0) * abs(cloud.a - sharp),
                        0.0, 1.0);
    colour = colour * (1.0 - alpha) + cloud.rgb * (alpha / cloud.a);
  }
  float luminance = nu_luminance(colour);
  o_colour = vec4(colour, 1.0);
  o_log_luminance = luminance > 0.0 ? vec2(log2(min(luminance, NU_EXPOSURE_MAX_LUMINANCE)), 1.0) : vec2(0.0);
}
