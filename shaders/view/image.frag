#version 430
// Shows the image texture as it is (already exposed and sRGB-encoded on the CPU).
in vec2 v_uv;
layout(location = 0) out vec4 f_colour;
uniform sampler2D u_image;

void main() { f_colour = vec4(texture(u_image, v_uv).rgb, 1.0); }
