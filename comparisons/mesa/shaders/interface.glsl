// The shader interface (docs/mesa.md, "Your own shader"). shadeproof declares all of this
// before the first line of every shader it compiles, its own and a user's; a shader uses what
// it needs and declares none of it again. Everything is in eye space: the eye at the origin,
// looking down −Z, x right, y up; positions and directions as in the scene, rotated and
// translated in double precision, then rounded to float32.

// Lights: sp_light_count of them, at most SP_MAX_LIGHTS.
const int SP_MAX_LIGHTS = 32;
uniform int sp_light_count;
// Point light: (S, 1), S its position. Directional light: (L, 0), L the unit vector toward it.
uniform vec4 sp_light_position[SP_MAX_LIGHTS];
uniform vec3 sp_light_ambient[SP_MAX_LIGHTS];   // Ia,i (attenuated, as in OpenGL)
uniform vec3 sp_light_diffuse[SP_MAX_LIGHTS];   // Id,i
uniform vec3 sp_light_specular[SP_MAX_LIGHTS];  // Is,i
// (k0, k1, k2, clamp): f_att(d) = 1/(k0 + k1·d + k2·d²), and min(f_att, 1) when clamp is 1.
// No attenuation is (1, 0, 0, 0); 1/d² is (0, 0, 1, 0); directional lights have none.
uniform vec4 sp_light_attenuation[SP_MAX_LIGHTS];

uniform vec3 sp_global_ambient;  // Ia
uniform bool sp_local_viewer;    // V = normalize(−P); else V = (0, 0, 1)
uniform bool sp_two_sided;       // N ← −N where N·V < 0

// The material of the object being drawn.
uniform vec3 sp_ambient;    // Ka
uniform vec3 sp_diffuse;    // Kd
uniform vec3 sp_specular;   // Ks
uniform vec3 sp_emission;   // E
uniform float sp_shininess;  // n
uniform int sp_specular_model;  // 0 none, 1 Phong, 2 Blinn, 3 Cook–Torrance
uniform float sp_roughness;     // Cook–Torrance: Beckmann m or GGX α
uniform int sp_distribution;    // 0 Beckmann, 1 GGX
uniform int sp_fresnel;         // 0 exact, 1 Schlick
uniform vec3 sp_f0;             // normal-incidence reflectance per channel
uniform float sp_reflect;       // weight of env(R_v)
uniform float sp_refract;       // weight of env(T_v)
uniform float sp_ior;           // η
// Solid checker texture (sp_texture 1): the cell of the world position P_w is floor(P_w/size);
// an even sum of its three coordinates takes colour 0. It multiplies Ka, Kd and E.
uniform int sp_texture;
uniform vec3 sp_texture_color0;
uniform vec3 sp_texture_color1;
uniform float sp_texture_size;

// The object's shading as the scene asks it: 0 flat, 1 Gouraud, 2 Phong.
uniform int sp_shading;

// The analytic environment (sp_environment 1: sky), a function of world direction.
uniform int sp_environment;
uniform vec3 sp_env_zenith;
uniform vec3 sp_env_horizon;
uniform vec3 sp_env_ground;
uniform vec3 sp_env_checker;
uniform int sp_env_cells;
// World from eye: a direction d_eye is sp_eye_to_world·d_eye in the world, a point P_eye is
// sp_eye_world + sp_eye_to_world·P_eye.
uniform mat3 sp_eye_to_world;
uniform vec3 sp_eye_world;
