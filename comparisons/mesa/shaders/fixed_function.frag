// Fixed-function lighting, fragment stage: the colour OpenGL lit per vertex (gl_Color picks
// the front or back colour; flat or interpolated by glShadeModel), as it is.
void main() {
  sp_colour = gl_Color;
}
