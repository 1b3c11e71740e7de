// The scene model: plain data in double precision, shared by every backend.
//
// A Scene is what the loader (scene_io.hpp) makes of a scene.json and its OBJ files after
// validation: every value in range, every mesh tessellated and indexed, nothing left to
// default. Backends read it and never change it. The conventions every backend applies to
// it (camera, pixel centres, fill rule, lighting equation) are written in
// docs/conventions.md; this header only names the data.
#pragma once

#include <Eigen/Core>

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace shadeproof::model {

using Vec3 = Eigen::Vector3d;
using Color = Eigen::Vector3d;  // linear RGB, unbounded above
using Mat4 = Eigen::Matrix4d;

// Right-handed world. The camera looks from `eye` toward `target`; `up` need not be
// orthogonal to the view direction (the loader refuses zero or parallel `up`).
struct Camera {
  Vec3 eye{0, 0, 5};
  Vec3 target{0, 0, 0};
  Vec3 up{0, 1, 0};
  double fov_y_deg = 45.0;  // vertical field of view, degrees, in (0, 180)
  int width = 256;          // pixels, 1..16384
  int height = 256;
  double near_plane = 0.1;  // view-space distances along the view direction, 0 < near < far
  double far_plane = 1000.0;
};

enum class LightType { point, directional };

// f_att(d): none = 1; inverse_square = 1/d²; polynomial = 1/(k0 + k1·d + k2·d²);
// clamp (polynomial only) = min(1/(k0 + k1·d + k2·d²), 1).
enum class AttenuationForm { none, inverse_square, polynomial };
struct Attenuation {
  AttenuationForm form = AttenuationForm::none;
  double k0 = 1.0, k1 = 0.0, k2 = 0.0;  // used by polynomial only; all ≥ 0, not all 0
  bool clamp = false;                   // the lecture's min(…, 1)
};

struct Light {
  LightType type = LightType::point;
  Vec3 position{0, 0, 0};    // point lights: world position S
  Vec3 direction{0, -1, 0};  // directional lights: the direction light travels (unit);
                             // L = −direction
  // Per-light colours: Ia,i enters inside the attenuated sum (OpenGL's per-light ambient),
  // Id,i and Is,i the diffuse and specular terms.
  Color ambient{0, 0, 0};
  Color diffuse{1, 1, 1};
  Color specular{1, 1, 1};
  Attenuation attenuation;  // directional lights always have form none
};

enum class SpecularModel { none, phong, blinn, cook_torrance };
enum class Distribution { beckmann, ggx };
enum class FresnelForm { exact, schlick };

struct CookTorrance {
  double roughness = 0.3;  // Beckmann m / GGX α, in (0, 1]
  Distribution distribution = Distribution::beckmann;
  FresnelForm fresnel = FresnelForm::schlick;
  // Normal-incidence reflectance per channel. When the scene gives `ior` instead, the loader
  // fills f0 = ((ior−1)/(ior+1))² in every channel. The exact Fresnel term uses the
  // per-channel η = (1+√F0)/(1−√F0) derived from it.
  Color f0{0.04, 0.04, 0.04};
};

// A solid texture, a function of the world position P of the point being lit (not
// in the lecture; docs/scene-format.md#texture). `checker`: the cell of P is
// (floor(x/s), floor(y/s), floor(z/s)); where the sum of the three is even the cell colour is
// colors[0], where odd colors[1] (floor, not truncation: x = −0.1·s is in cell −1). The
// cell colour c multiplies, per channel, the terms POV-Ray's pigment multiplies: Ka, Kd and E
// become c⊗Ka, c⊗Kd, c⊗E; Ks and the reflect/refract weights are not textured. It is
// evaluated wherever the lighting equation is: per pixel at the shaded point (Phong shading,
// raycast hits), at p0 (flat), at each vertex (Gouraud).
enum class TextureKind { none, checker };
struct Texture {
  TextureKind kind = TextureKind::none;
  std::array<Color, 2> colors{Color{1, 1, 1}, Color{1, 1, 1}};  // each component ≥ 0
  double size = 1.0;                                             // s, the cell's edge, > 0
};

struct Material {
  std::string name;
  Color ambient{0, 0, 0};   // Ka (per channel: La ⊗ Ma form)
  Color diffuse{0, 0, 0};   // Kd
  Color specular{0, 0, 0};  // Ks
  Color emission{0, 0, 0};  // E
  double shininess = 1.0;   // n (Phong, Blinn), ≥ 0
  SpecularModel specular_model = SpecularModel::blinn;
  CookTorrance cook_torrance;
  // Environment terms: I += reflect·env(R_v) + refract·env(T_v), R_v and T_v the reflected
  // and refracted view vectors (docs/conventions.md). Weights ≥ 0.
  double reflect = 0.0;
  double refract = 0.0;
  double ior = 1.5;  // η = η_t/η_i of the object's interior against the outside (air = 1), > 0
  Texture texture;   // none: Ka, Kd, E as given
};

// An analytic function of direction (docs/conventions.md gives the exact formula).
enum class EnvironmentKind { none, sky };
struct Environment {
  EnvironmentKind kind = EnvironmentKind::none;
  Color zenith{0.2, 0.4, 0.9};
  Color horizon{0.9, 0.9, 1.0};
  Color ground{0.3, 0.25, 0.2};
  Color checker{0.05, 0.05, 0.05};  // the second colour of the checker below the horizon
  int checker_cells = 8;            // cells per π radians of azimuth and of polar angle, ≥ 0
};

enum class Shading { flat, gouraud, phong };
enum class NormalSource { face, vertex, file, analytic };
enum class VertexWeighting { average, area, angle };  // for NormalSource::vertex
enum class Interpolation { perspective, screen };
enum class Cull { none, back, front };

// An indexed triangle mesh in object space.
struct Mesh {
  std::vector<Vec3> positions;
  std::vector<std::array<std::uint32_t, 3>> triangles;  // counter-clockwise seen from outside
  // Per-vertex normals in object space, parallel to `positions`; empty when the source has
  // none. `file` normals come from the OBJ; `analytic` ones from the generator (a UV sphere's
  // n = p/|p|, the torus' exact normal). A normal index in an OBJ that differs from the
  // position index splits the vertex, so one index addresses both arrays.
  std::vector<Vec3> file_normals;
  std::vector<Vec3> analytic_normals;
};

enum class ObjectKind { mesh, sphere };

struct Object {
  std::string name;
  ObjectKind kind = ObjectKind::mesh;
  std::string source;  // "obj:<path>", "uv_sphere", "plane", "cube", "torus", "sphere"
  Mesh mesh;           // kind == mesh
  // kind == sphere: an analytic sphere |p − center| = radius in world space, normal
  // n = ∇f = (p − center)/radius (the lecture's sphere normal). Its transform is identity.
  Vec3 center{0, 0, 0};
  double radius = 1.0;
  Mat4 transform = Mat4::Identity();  // object → world, affine (last row 0 0 0 1)
  int material = 0;                   // index into Scene::materials
  Shading shading = Shading::phong;
  NormalSource normals = NormalSource::vertex;
  VertexWeighting vertex_weighting = VertexWeighting::average;
  Interpolation interpolation = Interpolation::perspective;
  Cull cull = Cull::none;
};

enum class Viewer { local, infinite };
enum class Visibility { raster, raycast };

struct Scene {
  std::string path;  // the scene file, as given (for messages and metadata)
  std::string name;
  Camera camera;
  Color background{0, 0, 0};
  Color global_ambient{0, 0, 0};  // Ia of the lecture's Ka·Ia
  Viewer viewer = Viewer::local;
  bool two_sided = false;
  std::vector<Light> lights;
  std::vector<Material> materials;
  Environment environment;
  std::vector<Object> objects;
  int max_trace_depth = 5;  // raycast: rays traced per path, primary included (1..64)
  // Scene-level request: ray-traced reflection and refraction (needs raycast visibility).
  bool trace = false;
};

// Primitive ids: triangles are numbered in scene order (object by object, triangle by
// triangle), an analytic sphere takes one number in that sequence. The image's id channel
// holds id + 1; 0 is the background.
std::uint32_t primitive_count(const Scene& scene);
std::uint32_t first_primitive_id(const Scene& scene, std::size_t object_index);

// True when the scene needs ray tracing: an analytic sphere or `trace`.
bool needs_raycast(const Scene& scene);

// Every number of the scene rounded to float32 (positions, normals, transforms, colours,
// coefficients, camera), the rest unchanged: the inputs any float32 renderer sees.
Scene rounded_to_float32(const Scene& scene);

}  // namespace shadeproof::model
