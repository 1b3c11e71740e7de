// Every refusal names the file, the JSON pointer (or line) and the problem.
#include "test_support.hpp"

#include <filesystem>

namespace shadeproof::model::testing {
namespace {

struct BadFixture {
  const char* file;     // in tests/model/data/bad/
  const char* where;    // the JSON pointer or "line L, column C"
  const char* problem;  // a substring of the problem
};

// Each fixture differs from good/minimal.json in one place (tests/model/data/bad/).
const BadFixture kBadFixtures[] = {
    {"unknown_key_top", "/colour", "unknown key 'colour' (expected one of: name, camera,"},
    {"unknown_key_camera", "/camera/fov", "unknown key 'fov' (expected one of: eye, target"},
    {"unknown_key_light", "/lights/0/colour", "unknown key 'colour'"},
    {"unknown_key_material", "/materials/white/diffuse_color", "unknown key 'diffuse_color'"},
    {"unknown_key_object", "/objects/0/colour", "unknown key 'colour'"},
    {"unknown_key_shape", "/objects/0/shape/radius", "unknown key 'radius' (expected one of: type, size)"},
    {"missing_camera", "", "missing required key 'camera'"},
    {"fov_0", "/camera/fov_y", "must be in (0, 180), got 0"},
    {"fov_180", "/camera/fov_y", "must be in (0, 180), got 180"},
    {"fov_190", "/camera/fov_y", "must be in (0, 180), got 190"},
    {"fov_string", "/camera/fov_y", "expected a number, got string"},
    {"width_0", "/camera/width", "must be an integer in 1..16384, got 0"},
    {"width_16385", "/camera/width", "must be an integer in 1..16384, got 16385"},
    {"width_fraction", "/camera/width", "expected an integer in 1..16384, got 64.5"},
    {"eye_two_numbers", "/camera/eye", "expected an array of 3 numbers, got an array of 2"},
    {"up_zero", "/camera/up", "must not be zero"},
    {"near_zero", "/camera/near", "must be > 0, got 0"},
    {"max_trace_depth_65", "/max_trace_depth", "must be an integer in 1..64, got 65"},
    {"viewer_unknown", "/viewer", "must be one of: local, infinite; got 'orthographic'"},
    {"background_negative", "/background/1", "must be >= 0, got -0.5"},
    {"ior_zero", "/materials/white/ior", "must be in [0.01, 100], got 0"},
    {"shininess_negative", "/materials/white/shininess", "must be in [0, 1e+06], got -1"},
    {"roughness_zero", "/materials/white/cook_torrance/roughness", "must be in [0.001, 1], got 0"},
    {"f0_one", "/materials/white/cook_torrance/f0/0", "must be in [0, 1), got 1"},
    {"f0_and_ior", "/materials/white/cook_torrance/ior", "cannot be combined with 'f0'"},
    {"ct_ior_negative", "/materials/white/cook_torrance/ior", "must be in [0.01, 100], got -1"},
    {"attenuation_all_zero", "/lights/0/attenuation", "k0, k1 and k2 must not all be 0"},
    {"attenuation_unknown", "/lights/0/attenuation", "must be one of: none, inverse_square; got 'linear'"},
    {"mixed_light_styles", "/lights/0/color", "cannot be combined with 'ambient', 'diffuse' or 'specular'"},
    {"directional_attenuation", "/lights/0/attenuation", "not allowed for a directional light"},
    {"directional_zero", "/lights/0/direction", "must not be zero"},
    {"light_without_type", "/lights/0", "missing required key 'type'"},
    {"empty_materials", "/materials", "must define at least one material"},
    {"empty_objects", "/objects", "must hold at least one object"},
    {"object_without_material", "/objects/0", "missing required key 'material'"},
    {"shading_unknown", "/objects/0/shading", "must be one of: flat, gouraud, phong; got 'smooth'"},
    {"stacks_one", "/objects/0/shape/stacks", "must be an integer in 2..65536, got 1"},
    {"scale_zero", "/objects/0/transform/scale", "a scale factor must not be 0"},
    {"rotate_axis_zero", "/objects/0/transform/rotate/axis", "must not be zero"},
    {"matrix_not_affine", "/objects/0/transform/matrix", "the last row must be 0 0 0 1"},
    {"matrix_and_scale", "/objects/0/transform/scale", "unknown key 'scale' (expected one of: matrix)"},
    {"sphere_transform", "/objects/0/transform", "not allowed for an analytic sphere"},
    {"sphere_flat", "/objects/0/shading", "must be \"phong\""},
    {"analytic_obj", "/objects/0/normals", "\"analytic\" needs a generated shape"},
    {"file_normals_cube", "/objects/0/normals", "\"file\" needs an \"obj\" shape"},
    {"checker_cells_negative", "/environment/checker_cells", "must be an integer in 0..1048576, got -1"},
    {"environment_none_extra", "/environment/zenith", "unknown key 'zenith' (expected one of: type)"},
    {"texture_unknown_type", "/materials/white/texture/type", "must be one of: checker; got 'stripes'"},
    {"texture_one_color", "/materials/white/texture/colors", "expected an array of 2 colours, got an array of 1"},
    {"texture_color_negative", "/materials/white/texture/colors/1/2", "a colour component must be >= 0, got -0.5"},
    {"texture_size_zero", "/materials/white/texture/size", "must be > 0, got 0"},
    {"texture_without_colors", "/materials/white/texture", "missing required key 'colors'"},
    {"unknown_key_texture", "/materials/white/texture/scale", "unknown key 'scale' (expected one of: type, colors, size)"},
    {"unknown_material", "/objects/0/material", "material 'gold' is not defined"},
    {"eye_equals_target", "/camera/target", "must differ from eye"},
    {"up_parallel", "/camera/up", "must not be parallel to the view direction"},
    {"far_below_near", "/camera/far", "must be > near (2), got 1"},
    {"minor_radius_too_big", "/objects/0/shape/minor_radius", "must be in (0, 1), got 1"},
    {"singular_matrix", "/objects/0/transform", "the transform is singular"},
    {"missing_obj", "/objects/0/shape/path", "cannot read OBJ file '"},
    {"file_normals_partial", "/objects/0/normals", "line 7 has a vertex without one"},
    {"malformed", "line 3, column 25", "syntax error while parsing object key"},
    {"number_overflow", "line 1, column 22", "number outside the range of a double"},
    {"duplicate_key", "/name", "duplicate key 'name'"},
    // Numbers the formulas or a float32 backend cannot take: refused with their range.
    {"ior_huge", "/materials/white/ior", "must be in [0.01, 100], got 1e+300"},
    {"ct_ior_tiny", "/materials/white/cook_torrance/ior", "must be in [0.01, 100], got 1e-300"},
    {"ct_ior_huge", "/materials/white/cook_torrance/ior", "must be in [0.01, 100], got 1e+300"},
    {"shininess_huge", "/materials/white/shininess", "must be in [0, 1e+06], got 1e+308"},
    {"roughness_tiny", "/materials/white/cook_torrance/roughness", "must be in [0.001, 1], got 1e-300"},
    {"attenuation_k0_tiny", "/lights/0/attenuation/k0", "must be 0 or in [1e-9, 1e9], got 1e-308"},
    {"attenuation_k2_huge", "/lights/0/attenuation/k2", "must be 0 or in [1e-9, 1e9], got 1e+300"},
    {"colour_huge", "/materials/white/diffuse/1", "a colour component must be <= 1e+06, got 1e+07"},
    {"intensity_huge", "/lights/0/diffuse_intensity", "must be in [0, 1e+06], got 1e+30"},
    // A "type" that is no string: refused where it is, not a crash.
    {"shape_type_number", "/objects/0/shape/type", "expected one of: obj, uv_sphere"},
    {"shape_type_null", "/objects/0/shape/type", "got null"},
    {"shape_type_array", "/objects/0/shape/type", "got array"},
    // Counts the schema allows whose product is over the triangle budget.
    {"uv_sphere_huge", "/objects/0/shape", "would make 8589803520 triangles, over the scene's budget of 16777216"},
};

class BadScene : public ::testing::TestWithParam<BadFixture> {};

TEST_P(BadScene, IsRefusedWithPointerAndProblem) {
  const BadFixture& f = GetParam();
  const std::string path = kData + "/bad/" + f.file + ".json";
  ASSERT_TRUE(std::filesystem::exists(path)) << path;
  try {
    load_scene(path);
    ADD_FAILURE() << "accepted " << path;
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), path);
    EXPECT_EQ(e.where(), f.where) << e.what();
    EXPECT_NE(e.problem().find(f.problem), std::string::npos)
        << "problem '" << e.problem() << "' lacks '" << f.problem << "'";
    EXPECT_EQ(std::string(e.what()),
              path + ": " + (e.where().empty() ? "" : e.where() + ": ") + e.problem());
  }
}

std::string fixture_name(const ::testing::TestParamInfo<BadFixture>& fixture) {
  return fixture.param.file;
}
INSTANTIATE_TEST_SUITE_P(Fixtures, BadScene, ::testing::ValuesIn(kBadFixtures), fixture_name);

TEST(SceneRefusal, MissingObjNamesTheResolvedPathAndReason) {
  try {
    load_scene(kData + "/bad/missing_obj.json");
    ADD_FAILURE() << "accepted";
  } catch (const InputError& e) {
    EXPECT_NE(e.problem().find("missing.obj': No such file or directory"), std::string::npos)
        << e.problem();
  }
}

TEST(SceneRefusal, ObjIndexOutOfRangeNamesTheObjFileAndLine) {
  try {
    load_scene(kData + "/bad/obj_index_out_of_range.json");
    ADD_FAILURE() << "accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(std::filesystem::path(e.file()).filename(), "index_out_of_range.obj");
    EXPECT_EQ(e.where(), "line 6");
    EXPECT_NE(e.problem().find("vertex index 4 is out of range (3 in the file)"),
              std::string::npos)
        << e.problem();
  }
}

TEST(SceneRefusal, UnreadableObjIsADirectory) {
  const auto dir = std::filesystem::temp_directory_path() / "shadeproof_model_test_dir.obj";
  std::filesystem::create_directories(dir);
  expect_refused(with(minimal_scene(), "/objects/0/shape",
                      {{"type", "obj"}, {"path", dir.string()}}),
                 "/objects/0/shape/path", "': Is a directory");
}

TEST(SceneRefusal, UnreadableSceneFile) {
  try {
    load_scene(kData + "/bad/no_such_scene.json");
    ADD_FAILURE() << "accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.where(), "");
    EXPECT_NE(e.problem().find("No such file or directory"), std::string::npos);
  }
  try {
    load_scene(kData + "/bad");
    ADD_FAILURE() << "accepted";
  } catch (const InputError& e) {
    EXPECT_NE(e.problem().find("Is a directory"), std::string::npos);
  }
}

TEST(SceneRefusal, PixelBudget) {
  LoadOptions options;
  options.max_pixels = 64 * 48 - 1;
  expect_refused(minimal_scene(), "/camera", "3072 pixels exceeds the budget of 3071", options);
}

TEST(SceneRefusal, WrongTypesAtEachLevel) {
  expect_refused_text("[1, 2]", "", "expected an object, got array");
  expect_refused(with(minimal_scene(), "/camera", 3), "/camera", "expected an object, got number");
  expect_refused(with(minimal_scene(), "/lights", json::object()), "/lights", "expected an array, got object");
  expect_refused(with(minimal_scene(), "/lights", {1}), "/lights/0", "expected an object, got number");
  expect_refused(with(minimal_scene(), "/materials", json::array()), "/materials",
                 "expected an object mapping names to materials, got array");
  expect_refused(with(minimal_scene(), "/materials/white", "x"), "/materials/white",
                 "expected an object, got string");
  expect_refused(with(minimal_scene(), "/objects/0/shape", "cube"), "/objects/0/shape",
                 "expected an object, got string");
  expect_refused(with(minimal_scene(), "/two_sided", 1), "/two_sided", "expected true or false, got number");
  expect_refused(with(minimal_scene(), "/name", 7), "/name", "expected a string, got number");
  expect_refused(with(minimal_scene(), "/camera/eye/2", "5"), "/camera/eye/2", "expected a number, got string");
  expect_refused(with(minimal_scene(), "/camera/eye", 5), "/camera/eye", "expected an array of 3 numbers, got number");
  expect_refused(with(minimal_scene(), "/objects/0/transform", {{"rotate", {{"axis", {0, 1, 0}}}}}),
                 "/objects/0/transform/rotate", "missing required key 'degrees'");
  expect_refused(with(minimal_scene(), "/objects/0/transform", {{"matrix", {1, 0, 0}}}),
                 "/objects/0/transform/matrix", "expected an array of 16 numbers");
}

TEST(SceneRefusal, MaterialPointerEscapesSlashAndTilde) {
  json scene = minimal_scene();
  scene["materials"]["a/b~c"] = {{"shininess", -2}};
  expect_refused(scene, "/materials/a~1b~0c/shininess", "must be in [0, 1e+06], got -2");
}

TEST(SceneRefusal, NearAboveDefaultFar) {
  expect_refused(with(minimal_scene(), "/camera/near", 2000), "/camera/near",
                 "must be < far (default 1000), got 2000");
}

TEST(SceneRefusal, IntensityWithoutColor) {
  expect_refused(with(minimal_scene(), "/lights",
                      json::parse(R"([{"type": "point", "position": [0, 0, 0],
                                       "diffuse_intensity": 2}])")),
                 "/lights/0/diffuse_intensity", "needs 'color'");
}

TEST(SceneRefusal, ObjFileNormalsOnlyWhereTheFileHasThem) {
  expect_refused(with(with(minimal_scene(), "/objects/0/shape",
                           {{"type", "obj"}, {"path", "../obj/quad.obj"}}),
                      "/objects/0/normals", "file"),
                 "/objects/0/normals", "line 6 has a vertex without one");
}

TEST(SceneRefusal, RotationArrayElementPointer) {
  expect_refused(with(minimal_scene(), "/objects/0/transform",
                      json::parse(R"({"rotate": [{"axis": [1, 0, 0], "degrees": 30},
                                                 {"axis": [0, 0, 0], "degrees": 30}]})")),
                 "/objects/0/transform/rotate/1/axis", "must not be zero");
}

}  // namespace
}  // namespace shadeproof::model::testing
