#version 430
// HDR radiance to the screen: times the exposure, the ACES filmic curve (Narkowicz's fit of the
// reference rendering transform), then the sRGB transfer function.
uniform sampler2D u_hdr;
uniform float u_exposure;

in vec2 v_uv;
layout(location = 0) out vec4 o_colour;

vec3 aces_filmic(vec3 x) { return clamp(x * (2.51 * x + 0.03) / (x * (2.43 * x + 0.59) + 0.14), 0.0, 1.0); }

vec3 srgb_encode(vec3 c) {
  return mix(12.92 * c, 1.055 * pow(c, vec3(1.0 / 2.4)) - 0.055, greaterThan(c, vec3(0.0031308)));
}

void main() {
  vec3 hdr = texelFetch(u_hdr, ivec2(gl_FragCoord.xy), 0).rgb;
  o_colour = vec4(srgb_encode(aces_filmic(hdr * u_exposure)), 1.0);
}
