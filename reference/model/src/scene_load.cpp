// scene.json → Scene (scene_io.hpp).
#include "shadeproof/model/errors.hpp"
#include "shadeproof/model/scene_io.hpp"

namespace shadeproof::model {

Scene load_scene(const std::string& path, const LoadOptions&, LoadStats*) {
  throw InputError(path, "", "scene loading is not implemented yet");
}

Scene parse_scene(const std::string&, const std::string& path_for_messages, const std::string&,
                  const LoadOptions&, LoadStats*) {
  throw InputError(path_for_messages, "", "scene loading is not implemented yet");
}

}  // namespace shadeproof::model
