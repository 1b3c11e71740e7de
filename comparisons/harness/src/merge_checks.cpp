// A shard's summary.json and scene folders are untrusted input to `report --merge`: every
// name that becomes a path and every link the reports show is checked before anything is
// written, and a scene folder holds nothing but directories and regular files.
#include "shadeproof/harness/merge.hpp"

#include "shadeproof/harness/runner.hpp"
#include "shadeproof/model/errors.hpp"
#include "shadeproof/model/files.hpp"

#include <filesystem>

namespace shadeproof::harness {
namespace {

namespace fs = std::filesystem;

// The text of a refused value in a message: control characters shown as '?', so a name
// cannot drive the terminal that prints the error.
std::string printable(const std::string& text) {
  std::string out = text.substr(0, 2 * model::kMaxNameBytes);
  for (char& c : out)
    if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) c = '?';
  return out;
}

struct Checker {
  const std::string& file;  // the summary.json

  void name(const std::string& value, const std::string& where) const {
    if (const std::string problem = model::file_name_problem(value); !problem.empty())
      throw model::InputError(file, where, "'" + printable(value) +
                                               "' cannot name a file or folder: " + problem);
  }
  // A link is empty or names a file directly in `folder` ("" for the report's own folder).
  void link(const std::string& value, const std::string& folder, const std::string& where) const {
    if (value.empty()) return;
    const std::string prefix = folder.empty() ? "" : folder + "/";
    const bool inside = value.compare(0, prefix.size(), prefix) == 0 &&
                        model::file_name_problem(value.substr(prefix.size())).empty();
    if (!inside)
      throw model::InputError(file, where, "link '" + printable(value) + "' is not a file in " +
                                               (folder.empty() ? "the report's folder" : folder));
  }
};

}  // namespace

void check_shard_summary(const Summary& summary, const std::string& path) {
  const Checker check{path};
  for (std::size_t i = 0; i < summary.configurations.size(); ++i)
    check.name(summary.configurations[i].name, "/configurations/" + std::to_string(i) + "/name");
  check.link(summary.plot, "", "/plot");
  for (std::size_t i = 0; i < summary.scenes.size(); ++i) {
    const SceneRecord& scene = summary.scenes[i];
    const std::string w = "/scenes/" + std::to_string(i);
    check.name(scene.name, w + "/name");
    const std::string folder = scene_folder(scene.name);
    check.link(scene.plot, folder, w + "/plot");
    for (std::size_t j = 0; j < scene.renders.size(); ++j) {
      const RenderRecord& r = scene.renders[j];
      const std::string rw = w + "/renders/" + std::to_string(j);
      check.name(r.configuration, rw + "/configuration");
      check.link(r.preview, folder, rw + "/preview");
      check.link(r.image, folder, rw + "/image");
    }
    for (std::size_t k = 0; k < scene.pairs.size(); ++k) {
      const std::string pw = w + "/pairs/" + std::to_string(k);
      check.link(scene.pairs[k].heatmap, folder, pw + "/heatmap");
      check.link(scene.pairs[k].coverage_mask, folder, pw + "/coverage_mask");
    }
  }
}

void check_scene_folder(const std::string& folder) {
  std::error_code error;
  const fs::file_status top = fs::symlink_status(folder, error);
  if (!fs::exists(top)) return;
  auto refuse = [](const fs::path& p, const char* what) {
    throw model::InputError(p.string(), "", std::string(what) +
                                                " in a shard's scene folder (only directories "
                                                "and regular files are merged)");
  };
  if (!fs::is_directory(top)) refuse(folder, "not a directory");
  for (const auto& entry : fs::recursive_directory_iterator(folder)) {
    const fs::file_status s = entry.symlink_status();
    if (fs::is_symlink(s)) refuse(entry.path(), "a symbolic link");
    if (!fs::is_directory(s) && !fs::is_regular_file(s)) refuse(entry.path(), "a special file");
  }
}

}  // namespace shadeproof::harness
