// Phong shading, fragment stage: the normal renormalised and the point lit per pixel.
void main() {
  sp_colour = vec4(sp_shade(sp_position, normalize(sp_normal)), 1.0);
}
