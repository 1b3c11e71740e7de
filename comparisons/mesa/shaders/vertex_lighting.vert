// Flat and Gouraud shading in GLSL: lit per vertex (flat: every corner carries the face
// normal and the first vertex's colour is taken, GL_FIRST_VERTEX_CONVENTION).
SP_INTERPOLATION out vec3 sp_vertex_colour;
void main() {
  sp_vertex_colour = sp_shade(gl_MultiTexCoord1.xyz, normalize(gl_Normal));
  gl_Position = ftransform();
}
