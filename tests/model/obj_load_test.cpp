// OBJ meshes through the scene loader: normals, quads, negative indices, vertex splitting,
// zero-area triangles and every malformed file.
#include "test_support.hpp"

#include <Eigen/Geometry>

namespace shadeproof::model::testing {
namespace {

json obj_scene(const std::string& file, const char* normals = nullptr) {
  json scene = with(minimal_scene(), "/objects/0/shape",
                    {{"type", "obj"}, {"path", "../obj/" + file}});
  if (normals) scene["objects"][0]["normals"] = normals;
  return scene;
}

// The OBJ refusal: the OBJ path, "line N" and the problem.
void expect_obj_refused(const std::string& file, const std::string& where,
                        const std::string& problem) {
  try {
    parse(obj_scene(file));
    ADD_FAILURE() << "accepted " << file;
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), kData + "/good/../obj/" + file);
    EXPECT_EQ(e.where(), where) << e.what();
    EXPECT_NE(e.problem().find(problem), std::string::npos) << e.problem();
  }
}

TEST(ObjLoad, TriangleWithFileNormals) {
  const Scene s = parse(obj_scene("triangle_normals.obj", "file"));
  const Mesh& m = s.objects[0].mesh;
  ASSERT_EQ(m.positions.size(), 3u);
  ASSERT_EQ(m.triangles.size(), 1u);
  ASSERT_EQ(m.file_normals.size(), 3u);
  EXPECT_TRUE(m.analytic_normals.empty());
  const auto& t = m.triangles[0];
  EXPECT_EQ(m.positions[t[0]], Vec3(0, 0, 0));
  EXPECT_EQ(m.positions[t[1]], Vec3(1, 0, 0));
  EXPECT_EQ(m.positions[t[2]], Vec3(0, 1, 0));
  EXPECT_EQ(m.file_normals[t[0]], Vec3(0, 0, 1));
  EXPECT_EQ(m.file_normals[t[1]], Vec3(0, 0.6, 0.8));
  EXPECT_EQ(m.file_normals[t[2]], Vec3(0, 0, 1));
}

TEST(ObjLoad, QuadWithoutNormalsIsTwoTrianglesCoveringIt) {
  const Scene s = parse(obj_scene("quad.obj"));
  const Mesh& m = s.objects[0].mesh;
  EXPECT_EQ(m.positions.size(), 4u);
  ASSERT_EQ(m.triangles.size(), 2u);
  EXPECT_TRUE(m.file_normals.empty());
  double area = 0;
  for (const auto& t : m.triangles) {
    const Vec3 n = (m.positions[t[1]] - m.positions[t[0]]).cross(m.positions[t[2]] - m.positions[t[0]]);
    EXPECT_GT(n.z(), 0.0);  // the quad's counter-clockwise order is kept
    area += n.norm() / 2;
  }
  EXPECT_EQ(area, 1.0);
}

TEST(ObjLoad, NegativeIndicesAreRelative) {
  const Scene s = parse(obj_scene("negative_indices.obj"));
  const Mesh& m = s.objects[0].mesh;
  ASSERT_EQ(m.triangles.size(), 2u);
  EXPECT_EQ(m.positions[m.triangles[0][0]], Vec3(0, 0, 0));
  EXPECT_EQ(m.positions[m.triangles[1][0]], Vec3(2, 0, 0));
  EXPECT_EQ(m.positions[m.triangles[1][2]], Vec3(2, 1, 0));
}

TEST(ObjLoad, DifferentNormalsSplitASharedPosition) {
  const Scene s = parse(obj_scene("shared_positions.obj", "file"));
  const Mesh& m = s.objects[0].mesh;
  // Positions 1..4; position 2 carries normal 1 in face 1 and normal 2 in face 2, position 3
  // normal 1 in both: 5 vertices.
  EXPECT_EQ(m.positions.size(), 5u);
  ASSERT_EQ(m.triangles.size(), 2u);
  EXPECT_NE(m.triangles[0][1], m.triangles[1][0]);
  EXPECT_EQ(m.positions[m.triangles[0][1]], m.positions[m.triangles[1][0]]);
  EXPECT_EQ(m.triangles[0][2], m.triangles[1][2]);
  EXPECT_EQ(m.file_normals[m.triangles[1][0]], Vec3(0, 0, -1));
}

TEST(ObjLoad, FileNormalsAreKeptWhenNotRequested) {
  // The mesh holds what the file has (scene.hpp); "normals" only chooses what is used.
  const Scene s = parse(obj_scene("shared_positions.obj"));
  EXPECT_EQ(s.objects[0].normals, NormalSource::vertex);
  EXPECT_EQ(s.objects[0].mesh.positions.size(), 5u);
  EXPECT_EQ(s.objects[0].mesh.file_normals.size(), 5u);
}

TEST(ObjLoad, PartialNormalsAreDropped) {
  const Scene s = parse(obj_scene("partial_normals.obj"));
  EXPECT_EQ(s.objects[0].mesh.positions.size(), 4u);
  EXPECT_TRUE(s.objects[0].mesh.file_normals.empty());
}

TEST(ObjLoad, ZeroAreaTrianglesAreSkippedAndCounted) {
  LoadStats stats;
  const Scene s = parse(obj_scene("degenerate.obj"), {}, &stats);
  EXPECT_EQ(s.objects[0].mesh.triangles.size(), 1u);
  EXPECT_EQ(stats.zero_area_triangles, 2u);
  EXPECT_EQ(primitive_count(s), 1u);
}

TEST(ObjLoad, Refusals) {
  expect_obj_refused("index_out_of_range.obj", "line 6", "vertex index 4 is out of range (3 in the file)");
  expect_obj_refused("negative_out_of_range.obj", "line 3",
                     "vertex index -3 is out of range (2 defined before this line)");
  expect_obj_refused("normal_out_of_range.obj", "line 5", "normal index 2 is out of range (1 in the file)");
  expect_obj_refused("bad_vertex.obj", "line 2", "expected 'v x y z' with three finite numbers");
  expect_obj_refused("no_faces.obj", "", "no triangles (no 'f' lines)");
  expect_obj_refused("all_degenerate.obj", "", "no triangles: all 1 have zero area");
}

}  // namespace
}  // namespace shadeproof::model::testing
