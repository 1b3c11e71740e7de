// The frame as the fast path sees it: the scene reduced to float32 shading parameters, the
// per-vertex data in double, and the set-up triangles binned into tiles. Plain data, no SIMD
// types (those live in the -inl.h kernels).
#pragma once

#include "exponent.hpp"
#include "shadeproof/fast/fast_renderer.hpp"
#include "shadeproof/model/scene.hpp"

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace shadeproof::fast::detail {

inline constexpr int kTileSize = 64;  // pixels per tile side (a tile's buffers fit in L1/L2)

// The specular term of a draw, one shading kernel each. Cook–Torrance is split by its
// distribution and Fresnel form so that each kernel computes one formula only.
enum class SpecKind : std::uint8_t {
  none, phong, blinn, ct_beckmann_schlick, ct_beckmann_exact, ct_ggx_schlick, ct_ggx_exact
};
inline constexpr int kSpecKinds = 7;
const char* spec_kind_name(SpecKind kind);

// One light as a draw sees it: the colour products with its material precomputed in double
// and rounded once (Ka⊗Ia,i, Kd⊗Id,i, Ks⊗Is,i).
struct DrawLight {
  bool directional = false;
  float position[3] = {0, 0, 0};  // point: S; directional: L = −direction (unit)
  float position_lo[3] = {0, 0, 0};  // point: S − fl(S) (eye-relative S as a float pair)
  double position_exact[3] = {0, 0, 0};  // point: S − eye in double (the accurate kernel)
  float ambient[3] = {0, 0, 0};
  float diffuse[3] = {0, 0, 0};
  float specular[3] = {0, 0, 0};
  bool attenuated = false;  // f_att = min(1/(k0 + k1·d + k2·d²), att_max); 1/d² is (0, 0, 1)
  float k0 = 1, k1 = 0, k2 = 0;
  float att_max = 0;  // 1 when clamped, +inf otherwise
};

struct Sky {
  bool present = false;
  float zenith[3], horizon[3], ground[3], checker[3];
  int cells = 0;
};

// Everything uniform over one draw (one object): what the shading kernel reads.
struct DrawParams {
  SpecKind spec = SpecKind::none;
  bool local_viewer = true;
  bool two_sided = false;
  bool environment = false;  // reflect > 0 or refract > 0, with a sky
  float base[3] = {0, 0, 0};  // E + Ka⊗Ia (the terms independent of the lights)
  Exponent shininess;  // prepared once per draw (exponent.hpp)
  float roughness = 0.3f;
  float f0[3] = {0.04f, 0.04f, 0.04f};
  float eta[3] = {1.5f, 1.5f, 1.5f};  // exact Fresnel: η = (1 + √F0)/(1 − √F0) per channel
  float reflect = 0, refract = 0, ior = 1.5f;
  float eye[3] = {0, 0, 0};
  float view_dir[3] = {0, 0, 1};  // infinite viewer: V = −forward
  std::vector<DrawLight> lights;
  Sky sky;
};

// The kernel a draw runs: chosen per draw from the features it uses.
struct KernelKey {
  SpecKind spec = SpecKind::none;
  bool local_viewer = true;
  bool environment = false;
  bool accurate = true;
  bool generic = false;  // the all-features kernel (benchmark baseline)
};
std::string kernel_name(const KernelKey& key);

// A vertex of an object after the world transform: position and unit normal, double.
struct WorldVertex {
  model::Vec3 p;
  model::Vec3 n;
};

struct Draw {
  const model::Object* object = nullptr;
  model::Shading shading = model::Shading::phong;
  bool screen_interpolation = false;
  std::uint32_t first_id = 0;
  DrawParams params;
  KernelKey key;
  // Vertices as lit: one per mesh vertex, or one per triangle corner when normals are `face`
  // (then corner c of triangle t is vertex 3t + c).
  std::vector<WorldVertex> vertices;
  bool per_corner = false;
  std::vector<model::Vec3> positions;  // world position per mesh vertex
  std::vector<std::array<float, 3>> vertex_colors;  // gouraud: per vertex; flat: per triangle
  bool colours_finite = false;  // every channel of vertex_colors is finite (LightVertices)
};

// A screen-space sub-triangle after clipping, snapping, culling and orientation (A < 0).
// Planes are f(x, y) = c + ax·x + ay·y in pixel indices (the sample is the pixel centre).
struct Plane {
  double ax = 0, ay = 0, c = 0;
};
struct alignas(64) Triangle {  // two whole cache lines
  Plane q[3];                    // b_i/w_i (perspective weights before normalisation)
  std::int32_t X[3], Y[3];       // snapped, 1/256 pixel
  std::int32_t x0, y0, x1, y1;   // covered pixel bounding box, inclusive, inside the image
  std::uint32_t id;              // primitive id
  std::uint32_t draw;            // index into Frame::draws
  std::uint32_t attr;            // offset into Frame::attributes
  std::uint8_t top_left;         // bit e: edge e (0→1, 1→2, 2→0) is top-left
  // The screen barycentrics b_i and the depth plane Σ b_i/w_i are formed from these when
  // used (span.hpp), so that a set-up triangle is two cache lines.
};

static_assert(sizeof(Triangle) == 128);
// The tiles a triangle's pixel box touches: tx0, ty0, tx1, ty1 (inclusive).
using TileBox = std::array<std::uint32_t, 4>;

// Attributes per sub-triangle vertex, in Frame::attributes at Triangle::attr:
// phong: P0, P1 − P0, P2 − P0, N0 N1 N2, P0 − fl(P0) (21 floats; the edges formed in double
// and rounded once, so that a point is the anchor P0 plus a small offset, and P0 carried as
// a pair of floats); gouraud: C0 C1 C2 (9); flat: C (3).
inline constexpr int kPhongAttributes = 21;
inline constexpr int kGouraudAttributes = 9;
inline constexpr int kFlatAttributes = 3;
inline int attributes_per_triangle(const Draw& d) {
  return d.shading == model::Shading::phong     ? kPhongAttributes
         : d.shading == model::Shading::gouraud ? kGouraudAttributes
                                                : kFlatAttributes;
}

// A mesh vertex as the triangle set-up sees it: view space (x, y, w = depth) and, when in
// front of the near plane and inside the guard band, its snapped position (1/256 pixel).
struct ProjectedVertex {
  double x = 0, y = 0, w = 0;
  std::int32_t X = 0, Y = 0;
  bool behind = false;   // w < near: its triangles are clipped and re-projected
  bool outside = false;  // snapped outside the guard band (or NaN)
};

// A batch of the SIMD triangle set-up (setup-inl.h): lane k is the batch's k-th triangle.
inline constexpr int kSetupBatch = 16;  // triangles per batch (whole vectors on every target)
struct SetupBatch {
  // The lane's Triangle as 16 little-endian words (q, then the integer fields two to a word;
  // the attribute offset, left 0 in word 15, is the caller's) and its TileBox as 2.
  alignas(64) std::uint64_t word[16][kSetupBatch];
  alignas(64) std::uint64_t box[2][kSetupBatch];
  std::uint32_t clipped;  // lanes with a vertex behind the near plane: left to the scalar path
  std::uint32_t emitted;  // lanes that produce a triangle
  std::uint32_t swapped;  // lanes whose corners 1 and 2 were exchanged (orientation)
  std::uint32_t culled, zero_area, dropped;  // counted over the lanes not clipped
};

struct Counters {
  std::uint64_t triangles = 0, zero_area = 0, culled = 0, clipped = 0, dropped = 0;
  std::uint64_t set_up = 0;  // sub-triangles written (Frame::triangles less its gaps)
};

struct Frame {
  int width = 0, height = 0;
  float near_plane = 0, far_plane = 0;  // the per-pixel depth range test
  double clip_near = 0;                 // the clipping plane w = near, exactly as given
  float background[3] = {0, 0, 0};
  // Camera in double for the projection.
  model::Vec3 eye, right, up, forward;
  double tan_half_fov = 1, aspect = 1;
  bool accurate = true;
  std::vector<Draw> draws;
  // Set-up triangles in ascending primitive id, with gaps (slots a chunk of the set-up left
  // unused: their tile box is empty, their Triangle unwritten and never read).
  std::vector<Triangle> triangles;
  // Per triangle, the tiles its pixel box touches: tx0, ty0, tx1, ty1 (inclusive), written by
  // the set-up while the triangle is in cache, so that binning never reads the triangles;
  // a gap's box has no tile (ty0 > ty1).
  std::vector<TileBox> tile_box;
  std::vector<float> attributes;
  int tiles_x = 0, tiles_y = 0;
  // Bins in one array: tile t lists bin_items[bin_start[t] .. bin_start[t + 1]), triangle
  // indices ascending.
  std::vector<std::uint32_t> bin_start;
  std::vector<std::uint32_t> bin_items;
  std::vector<std::uint32_t> bin_cursor;  // binning's scratch, per chunk and tile
  std::vector<ProjectedVertex> projected;  // the set-up's scratch, per vertex of every draw
  std::vector<float> vertex_soa;           // per-vertex lighting's SoA scratch
  Counters counters;

  struct Bin {
    const std::uint32_t* first;
    const std::uint32_t* last;
    const std::uint32_t* begin() const { return first; }
    const std::uint32_t* end() const { return last; }
    std::size_t size() const { return static_cast<std::size_t>(last - first); }
  };
  Bin bin(int tile) const {
    const std::uint32_t* items = bin_items.data();
    return {items + bin_start[static_cast<std::size_t>(tile)],
            items + bin_start[static_cast<std::size_t>(tile) + 1]};
  }
};

// A target's per-vertex transforms, SIMD over vertices (vertex_math.hpp).
struct VertexKernels;

// Stages in plain C++ (double precision where the conventions need exactness).
// frame_setup.cpp: camera, draws, shading parameters, world vertices (by `vertices`, or the
// scalar formulas when null: the same bits). Throws NotExpressible.
Frame prepare_frame(const model::Scene& scene, Mode mode, const VertexKernels* vertices);
// The same into an existing frame, whose vectors keep their capacity (Workspace).
void prepare_frame(const model::Scene& scene, Mode mode, Frame& frame,
                   const VertexKernels* vertices);
// frame_setup.cpp: the lecture's face normal n = (p1 − p0)×(p2 − p0)/|…| of a triangle
// (eye-relative), in double; rounded once to float where it becomes a shading attribute.
// Finite points: each component of e1 × e2 (e = p − p0, each difference rounded at most
// once) is within 4·2⁻⁵³·|e1||e2| of the exact one, so n is within 8√3·2⁻⁵³·κ of the exact
// unit normal, κ = |e1||e2|/|e1 × e2|, and within ½ ulp + 2⁻²⁶·κ ulp of 1 once rounded to
// float. Special cases (Eigen's normalized leaves v as it is unless |v|² > 0): a degenerate
// triangle (e1 × e2 = 0) gives 0 where the lecture's 0/0 is NaN; a non-finite point gives a
// non-finite vector, the unnormalised cross product where |v|² is NaN (±inf components,
// not NaN) — outside the contract; set-up drops such triangles (zero area, or a vertex
// outside the guard band or NaN) before any pixel is shaded.
model::Vec3 face_normal(const model::Vec3& p0, const model::Vec3& p1, const model::Vec3& p2);
// normals.cpp: the lecture's vertex normals n = Σnᵢ/|Σnᵢ| (average, area, angle weights).
std::vector<model::Vec3> vertex_normals(const std::vector<model::Vec3>& world_positions,
                                        const model::Mesh& mesh, model::VertexWeighting w);
// setup-inl.h, one per target: SetupBatch for triangles [first, first + n) of draw `draw`
// (n ≤ kSetupBatch), their vertices at `projected`.
using SetUpBatchFn = void (*)(const Frame& frame, std::uint32_t draw,
                              const ProjectedVertex* projected, std::uint32_t first, int n,
                              SetupBatch& out);
// triangle_setup.cpp: project, clip, snap, cull, orient, planes and attributes; the vertices
// projected by `vertices` (or the scalar formulas when null), the triangles with no vertex
// behind the near plane by `batch` (a target's SIMD set-up), or all of them one by one when
// it is null (the same bits either way).
void setup_triangles(Frame& frame, SetUpBatchFn batch, const VertexKernels* vertices);
// binning.cpp
void bin_triangles(Frame& frame);

}  // namespace shadeproof::fast::detail
