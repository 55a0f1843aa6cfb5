#version 430
// The opaque image seen through the see-through layers: times exp(-tau), plus the layers' mean
// radiance times what they absorb, 1 - exp(-tau) (the kernel's rule). Target 1 holds the log2 of
// the luminance of pixels that see light, and their count, whose mipmapped means drive the
// automatic exposure (a black sky must not pull the exposure up).
uniform sampler2D u_opaque;
uniform sampler2D u_glow;
uniform sampler2D u_tau;

in vec2 v_uv;
layout(location = 0) out vec4 o_colour;
layout(location = 1) out vec2 o_log_luminance;  // (log2 luminance, 1) where lit, else 0

void main() {
  ivec2 p = ivec2(gl_FragCoord.xy);
  vec3 behind = texelFetch(u_opaque, p, 0).rgb;
  vec4 glow = texelFetch(u_glow, p, 0);
  float through = exp(-max(texelFetch(u_tau, p, 0).r, 0.0));
  vec3 colour = behind * through + (glow.a > 0.0 ? glow.rgb / glow.a : vec3(0.0)) * (1.0 - through);
  float luminance = dot(colour, vec3(0.2126, 0.7152, 0.0722));
  o_colour = vec4(colour, 1.0);
  o_log_luminance = luminance > 0.0 ? vec2(log2(min(luminance, 1e9)), 1.0) : vec2(0.0);
}
