#version 430
// Colour of the baseline hemisphere view (hemisphere_raster.vert): the interpolated vertex
// radiance, back faces black, as the compute kernel shades them. The view looks along +z with
// x right and y up, a mirror image of GL's convention, so a front face (counter-clockwise seen
// from its front) arrives clockwise: GL's "back" facing.
in vec3 v_radiance;
layout(location = 0) out vec4 f_radiance;

void main() { f_radiance = gl_FrontFacing ? vec4(0.0, 0.0, 0.0, 1.0) : vec4(v_radiance, 1.0); }
