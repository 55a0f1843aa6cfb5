#version 430
// A full-screen triangle for showing an image texture (the tracer's progressive view): three
// vertices from gl_VertexID, no vertex buffer. Texture row 0 is the image's top row.
out vec2 v_uv;

void main() {
  vec2 corner = vec2(float((gl_VertexID & 1) << 2), float((gl_VertexID & 2) << 1)) - 1.0;  // (-1,-1) (3,-1) (-1,3)
  v_uv = vec2(0.5 * (corner.x + 1.0), 0.5 * (1.0 - corner.y));
  gl_Position = vec4(corner, 0.0, 1.0);
}
