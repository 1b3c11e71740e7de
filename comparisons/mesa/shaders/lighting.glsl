// The lecture's lighting equation (docs/conventions.md, "The lighting equation"), in float32,
// in eye space. Included by shadeproof's own shaders, not by a user's.
const float SP_PI = 3.14159265358979;

// max(x, 0)ⁿ with 0⁰ = 1 (GLSL leaves pow(0, y) undefined for y ≤ 0).
float sp_power(float x, float n) {
  if (n == 0.0) return 1.0;
  return x > 0.0 ? pow(x, n) : 0.0;
}

// Beckmann: D = exp(−tan²α/m²) / (π m² cos⁴α), cos α = N·H.
float sp_d_beckmann(float NoH, float m) {
  float c2 = NoH * NoH;
  float tan2 = (1.0 - c2) / c2;
  return exp(-tan2 / (m * m)) / (SP_PI * m * m * c2 * c2);
}

// GGX: D = α² / (π ((N·H)²(α² − 1) + 1)²).
float sp_d_ggx(float NoH, float a) {
  float a2 = a * a;
  float t = NoH * NoH * (a2 - 1.0) + 1.0;
  return a2 / (SP_PI * t * t);
}

// Cook–Torrance: G = min(1, 2(N·H)(N·V)/(V·H), 2(N·H)(N·L)/(V·H)).
float sp_g_cook_torrance(float NoH, float NoV, float NoL, float VoH) {
  return min(1.0, min(2.0 * NoH * NoV / VoH, 2.0 * NoH * NoL / VoH));
}

// Schlick: F = F0 + (1 − F0)(1 − c)⁵.
vec3 sp_f_schlick(vec3 f0, float c) {
  float m = 1.0 - c;
  return f0 + (1.0 - f0) * (m * m * m * m * m);
}

// Unpolarised dielectric with η = (1 + √F0)/(1 − √F0) per channel, g = √(η² − 1 + c²):
// F = ½ ((g−c)/(g+c))² (1 + ((c(g+c) − 1)/(c(g−c) + 1))²).
vec3 sp_f_exact(vec3 f0, float c) {
  vec3 s = sqrt(f0);
  vec3 eta = (1.0 + s) / (1.0 - s);
  vec3 g = sqrt(eta * eta - 1.0 + c * c);
  vec3 a = (g - c) / (g + c);
  vec3 b = (c * (g + c) - 1.0) / (c * (g - c) + 1.0);
  return 0.5 * a * a * (1.0 + b * b);
}

// D·G·F / (4 (N·L)(N·V)) · (N·L), 0 where N·V ≤ 0.
vec3 sp_cook_torrance(vec3 N, vec3 L, vec3 V, float NoL) {
  float NoV = dot(N, V);
  if (NoV <= 0.0) return vec3(0.0);
  vec3 H = normalize(L + V);
  float NoH = dot(N, H);
  float VoH = dot(V, H);
  float D = sp_distribution == 0 ? sp_d_beckmann(NoH, sp_roughness) : sp_d_ggx(NoH, sp_roughness);
  float G = sp_g_cook_torrance(NoH, NoV, NoL, VoH);
  vec3 F = sp_fresnel == 0 ? sp_f_exact(sp_f0, VoH) : sp_f_schlick(sp_f0, VoH);
  return D * G * F / (4.0 * NoL * NoV) * NoL;
}

// The specular factor of one light, where N·L > 0.
vec3 sp_specular_factor(vec3 N, vec3 L, vec3 V, float NoL) {
  if (sp_specular_model == 1) {
    vec3 R = 2.0 * NoL * N - L;  // R = 2(N·L)N − L
    return vec3(sp_power(dot(R, V), sp_shininess));
  }
  if (sp_specular_model == 2) {
    vec3 H = normalize(L + V);  // H = (L + V)/|L + V|
    return vec3(sp_power(dot(N, H), sp_shininess));
  }
  return sp_cook_torrance(N, L, V, NoL);
}

// env(d) of the sky (docs/conventions.md, "Environment terms"), d in eye space.
vec3 sp_env(vec3 d_eye) {
  if (sp_environment == 0) return vec3(0.0);
  vec3 d = normalize(sp_eye_to_world * d_eye);
  if (d.y >= 0.0) return sp_env_horizon + (sp_env_zenith - sp_env_horizon) * d.y;
  if (sp_env_cells == 0) return sp_env_ground;
  float n = float(sp_env_cells);
  float phi = atan(d.z, d.x);
  float theta = acos(d.y);
  float parity = mod(floor(n * phi / SP_PI) + floor(n * theta / SP_PI), 2.0);
  return parity == 0.0 ? sp_env_ground : sp_env_checker;
}

// The checker's colour at eye-space point P (1 without a texture).
vec3 sp_texture_at(vec3 P) {
  if (sp_texture == 0) return vec3(1.0);
  vec3 cell = floor((sp_eye_world + sp_eye_to_world * P) / sp_texture_size);
  return mod(cell.x + cell.y + cell.z, 2.0) == 0.0 ? sp_texture_color0 : sp_texture_color1;
}

// I = E + Ka⊗Ia + Σᵢ f_att(dᵢ)·{Ka⊗Ia,ᵢ + Kd⊗Id,ᵢ·max(N·L,0) + Ks⊗Is,ᵢ·spec}
//       + reflect·env(R_v) + refract·env(T_v), at eye-space point P with unit normal N.
vec3 sp_shade(vec3 P, vec3 N) {
  vec3 V = sp_local_viewer ? normalize(-P) : vec3(0.0, 0.0, 1.0);
  if (sp_two_sided && dot(N, V) < 0.0) N = -N;
  vec3 c = sp_texture_at(P);
  vec3 Ka = c * sp_ambient, Kd = c * sp_diffuse;
  vec3 I = c * sp_emission + Ka * sp_global_ambient;
  for (int i = 0; i < sp_light_count; ++i) {
    vec4 S = sp_light_position[i];
    vec3 L = S.xyz;
    float att = 1.0;
    if (S.w != 0.0) {
      vec3 toLight = S.xyz - P;
      float d = length(toLight);
      L = toLight / d;
      vec4 k = sp_light_attenuation[i];
      att = 1.0 / (k.x + (k.y + k.z * d) * d);
      if (k.w != 0.0) att = min(att, 1.0);
    }
    float NoL = dot(N, L);
    vec3 term = Ka * sp_light_ambient[i] + Kd * sp_light_diffuse[i] * max(NoL, 0.0);
    if (NoL > 0.0 && sp_specular_model != 0)
      term += sp_specular * sp_light_specular[i] * sp_specular_factor(N, L, V, NoL);
    I += att * term;
  }
  float NoV = dot(N, V);
  if (sp_reflect > 0.0) I += sp_reflect * sp_env(2.0 * NoV * N - V);  // R_v = 2(N·V)N − V
  if (sp_refract > 0.0) {
    // Snell: k = 1 − (1/η²)(1 − cos²θi); k < 0 is total internal reflection (T_v := R_v).
    float k = 1.0 - (1.0 / (sp_ior * sp_ior)) * (1.0 - NoV * NoV);
    vec3 T = k < 0.0 ? 2.0 * NoV * N - V : -V / sp_ior - (sqrt(k) - NoV / sp_ior) * N;
    I += sp_refract * sp_env(T);
  }
  return I;
}
