// Flat and Gouraud shading in GLSL, fragment stage: the interpolated vertex colour.
SP_INTERPOLATION in vec3 sp_vertex_colour;
void main() {
  sp_colour = vec4(sp_vertex_colour, 1.0);
}
