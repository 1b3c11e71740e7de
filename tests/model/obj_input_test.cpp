// OBJ files the loader must survive: every line ending, zero and unrepresentable normals, a
// face of 200 000 vertices (triangulated in linear time), and files over the triangle budget.
#include "test_support.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>

namespace shadeproof::model::testing {
namespace {

std::string write_obj(const std::string& name, const std::string& text) {
  const auto dir = std::filesystem::temp_directory_path() / "shadeproof_obj_input_test";
  std::filesystem::create_directories(dir);
  const std::string path = (dir / name).string();
  std::ofstream(path, std::ios::binary) << text;
  return path;
}

json scene_with_obj(const std::string& path, const char* normals = "vertex") {
  json scene = with(minimal_scene(), "/objects/0/shape", {{"type", "obj"}, {"path", path}});
  scene["objects"][0]["normals"] = normals;
  return scene;
}

void expect_obj_line_refused(const std::string& name, const std::string& text,
                             const std::string& line, const std::string& problem) {
  const std::string path = write_obj(name, text);
  try {
    parse(scene_with_obj(path));
    ADD_FAILURE() << "accepted " << name;
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), path);
    EXPECT_EQ(e.where(), line) << e.what();
    EXPECT_NE(e.problem().find(problem), std::string::npos) << e.problem();
  }
}

const char* kSquare = "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nvn 0 0 1\nf 1//1 2//1 3//1\nf 1//1 3//1 4//1\n";

std::string with_line_ending(const std::string& text, const std::string& ending) {
  std::string out;
  for (const char c : text) out += c == '\n' ? ending : std::string(1, c);
  return out;
}

// Indices beyond what a long holds saturate in strtol (LONG_MIN, LONG_MAX): they are out of
// range like any other, never negated (found by the OBJ fuzzer under UBSan).
TEST(ObjInput, IndicesBeyondALongAreOutOfRange) {
  const std::string huge(60, '9');
  expect_obj_line_refused("huge_negative.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf -3 -2 -" + huge + "\n",
                          "line 4", "out of range");
  expect_obj_line_refused("huge_positive.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 " + huge + "\n",
                          "line 4", "out of range");
}

// A NUL inside an index ("3\0//1") made tinyobjloader end the line there while the scan read
// on, and the normal it did not see was indexed at -1 (found by the OBJ fuzzer). Control
// characters (NUL, vertical tab, form feed, ESC, DEL) are refused at their line and column:
// tinyobjloader takes only space and tab as whitespace.
TEST(ObjInput, ControlCharactersAreRefusedAtTheirLineAndColumn) {
  const std::string head = "v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0 0 1\n";
  static constexpr char kNulFace[] = "f 1//1 2//1 3\0//1\n";  // the NUL at column 14
  expect_obj_line_refused("nul_in_index.obj", head + std::string(kNulFace, sizeof kNulFace - 1),
                          "line 5", "control character 0x00 at column 14");
  expect_obj_line_refused("vertical_tab.obj", head + "f\v1//1 2//1 3//1\n", "line 5",
                          "control character 0x0b at column 2");
  expect_obj_line_refused("form_feed.obj", "v 0 0 0\fv 1 0 0\nv 0 1 0\nf 1 2 3\n", "line 1",
                          "control character 0x0c");
  expect_obj_line_refused("delete.obj", head + "# \x7f\nf 1 2 3\n", "line 5",
                          "control character 0x7f");
  // Tabs are whitespace to both readers.
  const Scene tabs = parse(scene_with_obj(
      write_obj("tabs.obj", "v\t0 0 0\nv 1\t0 0\nv 0 1 0\nvn 0 0 1\nf\t1//1\t2//1 3//1\n")));
  EXPECT_EQ(tabs.objects[0].mesh.triangles.size(), 1u);
}

// CR-only files (classic Mac) crashed the loader: tinyobjloader ends lines at '\r', the
// line scan did not. Every ending gives the same mesh, and line numbers count the same.
TEST(ObjInput, EveryLineEndingGivesTheSameMesh) {
  const Scene lf = parse(scene_with_obj(write_obj("lf.obj", kSquare), "file"));
  for (const char* ending : {"\r", "\r\n"}) {
    SCOPED_TRACE(ending[1] ? "CRLF" : "CR");
    const std::string name = ending[1] ? "crlf.obj" : "cr.obj";
    const Scene other = parse(scene_with_obj(write_obj(name, with_line_ending(kSquare, ending)), "file"));
    EXPECT_EQ(other.objects[0].mesh.positions, lf.objects[0].mesh.positions);
    EXPECT_EQ(other.objects[0].mesh.triangles, lf.objects[0].mesh.triangles);
    EXPECT_EQ(other.objects[0].mesh.file_normals, lf.objects[0].mesh.file_normals);
  }
  expect_obj_line_refused("cr_bad.obj", "v 0 0 0\rv 1 0 0\rv 0 1 nan\rf 1 2 3\r", "line 3",
                          "three finite numbers");
}

// A zero normal has no direction (it rendered NaN pixels with exit 0); one of 1e-300 is
// zero in float32, one of 1e300 infinite when squared.
TEST(ObjInput, NormalsWithoutARepresentableDirectionAreRefused) {
  for (const char* normal : {"0 0 0", "0 0 -0", "0 1e-300 0", "1e300 0 0"}) {
    SCOPED_TRACE(normal);
    expect_obj_line_refused("normal.obj",
                            std::string("v 0 0 0\nv 1 0 0\nv 0 1 0\nvn ") + normal +
                                "\nf 1//1 2//1 3//1\n",
                            "line 4", "normal");
  }
}

// tinyobjloader's ear clipping took 72 s on this face; fanned, it is 199 998 triangles at once.
TEST(ObjInput, AFaceOfTwoHundredThousandVerticesIsFanned) {
  constexpr int n = 200000;
  std::string text;
  for (int i = 0; i < n; ++i) {
    const double a = 2 * 3.141592653589793 * i / n;
    // Appended piece by piece: GCC 12 warns (-Wrestrict, falsely) on "…" + std::string here.
    text += "v ";
    text += std::to_string(std::cos(a));
    text += ' ';
    text += std::to_string(std::sin(a));
    text += " 0\n";
  }
  text += "f";
  for (int i = 1; i <= n; ++i) {
    text += ' ';
    text += std::to_string(i);
  }
  text += "\n";
  LoadStats stats;
  const Scene s = parse(scene_with_obj(write_obj("big_face.obj", text)), {}, &stats);
  EXPECT_EQ(s.objects[0].mesh.triangles.size() + stats.zero_area_triangles,
            static_cast<std::size_t>(n - 2));
}

// Quads keep tinyobjloader's split along the shorter diagonal.
TEST(ObjInput, QuadSplitsAlongTheShorterDiagonal) {
  const Scene s = parse(scene_with_obj(write_obj("kite.obj",
                                                 "v 0 0 0\nv 3 -1 0\nv 4 0 0\nv 3 1 0\nf 1 2 3 4\n")));
  const Mesh& m = s.objects[0].mesh;
  ASSERT_EQ(m.triangles.size(), 2u);
  // Diagonal 1–3 (length 4) is longer than 2–4 (length 2): the split is 1 2 4, 2 3 4.
  for (const auto& t : m.triangles)
    EXPECT_TRUE(m.positions[t[0]] == Vec3(3, -1, 0) || m.positions[t[1]] == Vec3(3, -1, 0) ||
                m.positions[t[2]] == Vec3(3, -1, 0));
}

// Schema-valid counts whose product is over the budget are refused before anything is
// generated; the message states the budget.
TEST(ObjInput, GeneratedShapesOverTheTriangleBudgetAreRefused) {
  const std::string budget = "over the scene's budget of " + std::to_string(kMaxSceneTriangles);
  expect_refused(with(minimal_scene(), "/objects/0/shape",
                      {{"type", "plane"}, {"divisions", {65536, 65536}}}),
                 "/objects/0/shape", budget);
  expect_refused(with(minimal_scene(), "/objects/0/shape",
                      {{"type", "torus"}, {"major_segments", 65536}, {"minor_segments", 4096}}),
                 "/objects/0/shape", budget);
  expect_refused(with(minimal_scene(), "/objects/0/shape",
                      {{"type", "uv_sphere"}, {"stacks", 65536}, {"slices", 65536}}),
                 "/objects/0/shape", budget);
}

// The budget counts every mesh of the scene: a lower budget (LoadOptions::max_triangles)
// shows it without making 16 Mi triangles. A generated shape is refused at its pointer, an
// OBJ file at the face line that passes what is left.
TEST(ObjInput, TheBudgetCountsEveryMeshOfTheScene) {
  json scene = minimal_scene();
  scene["objects"].push_back({{"shape", {{"type", "cube"}}}, {"material", "white"}});
  LoadOptions options;
  options.max_triangles = 23;
  expect_refused(scene, "/objects/1/shape",
                 "would make 12 triangles, over the scene's budget of 23 (12 used before this shape)",
                 options);
  options.max_triangles = 24;
  EXPECT_EQ(parse(scene, options).objects.size(), 2u);

  const std::string obj = write_obj("two_faces.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\nf 1 2 3\nf 2 4 3\n");
  scene["objects"][1]["shape"] = {{"type", "obj"}, {"path", obj}};
  options.max_triangles = 13;
  try {
    parse(scene, options);
    ADD_FAILURE() << "accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), obj);
    EXPECT_EQ(e.where(), "line 6");
    EXPECT_NE(e.problem().find("more than 1 triangles"), std::string::npos) << e.problem();
  }
}

}  // namespace
}  // namespace shadeproof::model::testing
