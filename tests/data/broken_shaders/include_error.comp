#version 430
// Deliberately broken through its include: bad_helper.glsl line 4 uses an undeclared name.
#include "bad_helper.glsl"

layout(local_size_x = 1) in;
void main() { bad_helper(); }
