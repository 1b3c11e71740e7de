#version 330 compatibility
// blinn_phong.frag with a classic bug: the halfway vector is not normalised (H = L + V), so
// N·H runs up to 2 and the highlight is brighter and wider than Blinn's. shadeproof's gate
// fails it and its report points at the highlight's pixels (docs/mesa.md, "Your own shader").
//
// I = E + Ka⊗Ia + Σ f_att·(Ka⊗Ia,i + Kd⊗Id,i·max(N·L, 0) + Ks⊗Is,i·max(N·H, 0)ⁿ)

void main() {
  vec3 N = normalize(sp_normal);  // interpolated normals are not unit: renormalise
  vec3 P = sp_position;
  vec3 V = sp_local_viewer ? normalize(-P) : vec3(0.0, 0.0, 1.0);
  if (sp_two_sided && dot(N, V) < 0.0) N = -N;
  vec3 colour = sp_emission + sp_ambient * sp_global_ambient;
  for (int i = 0; i < sp_light_count; ++i) {
    vec3 L = sp_light_position[i].xyz;
    float att = 1.0;
    if (sp_light_position[i].w != 0.0) {
      vec3 toLight = L - P;
      float d = length(toLight);
      L = toLight / d;
      vec4 k = sp_light_attenuation[i];
      att = 1.0 / (k.x + k.y * d + k.z * d * d);
      if (k.w != 0.0) att = min(att, 1.0);
    }
    float NoL = dot(N, L);
    vec3 term = sp_ambient * sp_light_ambient[i] + sp_diffuse * sp_light_diffuse[i] * max(NoL, 0.0);
    if (NoL > 0.0) {
      vec3 H = L + V;  // the bug: |L + V| is not 1
      float NoH = max(dot(N, H), 0.0);
      term += sp_specular * sp_light_specular[i] * (sp_shininess == 0.0 ? 1.0 : pow(NoH, sp_shininess));
    }
    colour += att * term;
  }
  sp_colour = vec4(colour, 1.0);
}
