#version 430
// Deliberately broken: line 8 assigns a float to an int, which GLSL does not convert
// implicitly. Tests check that the error names this file and line 8 (after an include, so the
// #line bookkeeping matters).
#include "helper.glsl"

layout(local_size_x = 1) in;
void main() { int x = helper_value(); }
