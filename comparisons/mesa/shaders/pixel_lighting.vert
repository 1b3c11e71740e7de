// Phong shading, vertex stage: the eye-space position and normal go to the fragment stage,
// interpolated as the object asks (SP_INTERPOLATION: smooth or noperspective).
void main() {
  sp_position = gl_MultiTexCoord1.xyz;  // the exact eye-space position
  sp_normal = gl_Normal;
  gl_Position = ftransform();  // gl_Vertex, on the snapped grid; invariant with fixed function
}
