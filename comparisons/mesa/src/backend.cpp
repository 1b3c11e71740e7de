// render, available: the parent's side. The scene is classified here and refused before any
// process starts when a term is not expressible; the user's shader files are read here; the
// frame itself is drawn in a child process (child.cpp) with GALLIUM_DRIVER and LP_NUM_THREADS
// set, which writes its image as EXR (with the log in its metadata) or its refusal as a
// status file into a private temporary directory.
#include "shadeproof/mesa/faults.hpp"
#include "gl_frame.hpp"
#include "shadeproof/mesa/mesa_backend.hpp"
#include "shadeproof/model/errors.hpp"
#include "shadeproof/model/files.hpp"
#include "shadeproof/model/process.hpp"
#include "shadeproof/model/temp_dir.hpp"

#include <fstream>
#include <map>
#include <sstream>
#include <thread>

namespace shadeproof::mesa {
namespace {

namespace fs = std::filesystem;

// The child's refusal, one field per line: kind, then the exception's fields.
constexpr const char* kStatusFile = "status.txt";
constexpr const char* kImageFile = "image.exr";
constexpr int kChildOk = 0;
constexpr int kChildRefused = 2;

std::string read_text(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

void write_status(const fs::path& directory, const std::vector<std::string>& fields) {
  std::ofstream out(directory / kStatusFile, std::ios::binary);
  for (const std::string& f : fields) out << f << '\n' << '\x1e' << '\n';  // record separator
}

std::vector<std::string> read_status(const fs::path& directory) {
  std::vector<std::string> fields;
  const std::string text = read_text(directory / kStatusFile);
  std::size_t start = 0;
  for (std::size_t end; (end = text.find("\n\x1e\n", start)) != std::string::npos;
       start = end + 3)
    fields.push_back(text.substr(start, end - start));
  return fields;
}

// Runs work() in a child and rethrows what it refused with. `work` returns the child's exit
// code after writing its result; exceptions are turned into the status file here.
void run_refusing(Driver driver, int threads, double timeout, const fs::path& directory,
                  const std::function<void()>& work) {
  const unsigned cores = std::max(1u, std::thread::hardware_concurrency());
  const std::string lp_threads = std::to_string(threads > 0 ? threads : static_cast<int>(cores));
  const auto child = [&]() -> int {
    // Before the first context: Mesa reads both once per process.
    setenv("GALLIUM_DRIVER", to_string(driver), 1);
    setenv("LP_NUM_THREADS", lp_threads.c_str(), 1);
    try {
      work();
      return kChildOk;
    } catch (const model::InputError& e) {
      write_status(directory, {"input", e.file(), e.where(), e.problem()});
    } catch (const model::NotExpressible& e) {
      write_status(directory, {"not-expressible", e.what()});
    } catch (const model::BackendUnavailable& e) {
      write_status(directory, {"unavailable", e.what()});
    } catch (const std::exception& e) {
      write_status(directory, {"error", e.what()});
    }
    return kChildRefused;
  };
  model::ProcessOptions process;
  process.directory = directory.string();
  process.stdout_path = (directory / "stdout.txt").string();
  process.stderr_path = (directory / "stderr.txt").string();
  process.time_limit_seconds = timeout;
  const model::ProcessResult result = model::run_forked(child, process);
  // What Mesa (and a shader's compiler) said, kept short in messages.
  std::string said = read_text(directory / "stderr.txt") + read_text(directory / "stdout.txt");
  if (said.size() > 1500) said = "…" + said.substr(said.size() - 1500);
  const std::string driver_name = std::string("mesa (") + to_string(driver) + ")";
  auto tail = [&] { return said.empty() ? std::string() : "; stderr: " + said; };
  if (!result.started)
    throw model::BackendUnavailable(driver_name + ": cannot fork: " + result.start_error);
  if (result.timed_out)
    throw model::IoError(driver_name + ": killed after " + std::to_string(timeout) +
                         " s (time limit)" + tail());
  if (result.signal != 0)
    throw model::IoError(driver_name + ": the renderer crashed (signal " +
                         std::to_string(result.signal) + ")" + tail());
  if (result.exit_code == kChildOk) return;
  const std::vector<std::string> f = read_status(directory);
  if (result.exit_code != kChildRefused || f.empty())
    throw model::IoError(driver_name + ": the renderer failed (exit " +
                         std::to_string(result.exit_code) + ")" + tail());
  const std::string& kind = f[0];
  const std::string first = f.size() > 1 ? f[1] : "";
  if (kind == "input" && f.size() == 4) throw model::InputError(f[1], f[2], f[3]);
  if (kind == "not-expressible") throw model::NotExpressible(driver_name + ": " + first);
  if (kind == "unavailable") throw model::BackendUnavailable(driver_name + ": " + first + tail());
  throw model::IoError(driver_name + ": " + first + tail());
}

detail::UserShader read_shader(const std::string& path, const char* option) {
  detail::UserShader shader;
  if (path.empty()) return shader;
  constexpr std::uint64_t kMaxShaderBytes = 1 << 20;  // far above any real shader
  shader.path = path;
  shader.text = model::read_input_file(path, kMaxShaderBytes, "GLSL shader");
  if (shader.text.find_first_not_of(" \t\r\n") == std::string::npos)
    throw model::InputError(path, option, "the shader is empty");
  if (shader.text.find('\0') != std::string::npos)
    throw model::InputError(path, option, "a NUL byte: GLSL is text");
  return shader;
}

std::string programs_summary(const std::vector<Program>& programs) {
  std::map<std::string, int> counts;
  for (Program p : programs) ++counts[to_string(p)];
  std::string out;
  for (const auto& [name, count] : counts)
    out += (out.empty() ? "" : ", ") + name + " " + std::to_string(count);
  return out;
}

}  // namespace

bool available(Driver driver, std::string* why) {
  try {
    model::TempDir dir("shadeproof-mesa");
    run_refusing(driver, 1, 30.0, dir.path(), [&] {
      const Log log = detail::probe_context();
      std::ofstream(dir.path() / "probe.txt") << log.renderer << ", OpenGL " << log.version;
    });
    const std::string probe = read_text(dir.path() / "probe.txt");
    if (probe.find(to_string(driver)) == std::string::npos) {
      if (why) *why = std::string("asked for ") + to_string(driver) + ", got " + probe;
      return false;
    }
    if (why) *why = probe;
    return true;
  } catch (const std::exception& e) {
    if (why) *why = e.what();
    return false;
  }
}

model::Image render(const model::Scene& scene, const Options& options, Log* log) {
  faults::selected();  // an unknown SHADEPROOF_MESA_FAULT is refused before anything runs
  const std::vector<TermClass> terms = classify(scene, options);
  for (const TermClass& term : terms) {
    if (term.fidelity == Fidelity::not_expressible)
      throw model::NotExpressible("mesa: " + term.term + ": " + term.why);
  }
  if (options.vertex_shader.size() && options.fragment_shader.empty())
    throw model::InputError(options.vertex_shader, "--vertex-shader",
                            "a vertex shader needs a fragment shader (--fragment-shader)");
  const detail::UserShader vertex = read_shader(options.vertex_shader, "--vertex-shader");
  const detail::UserShader fragment = read_shader(options.fragment_shader, "--fragment-shader");
  const std::vector<Program> programs = choose_programs(scene, options);

  model::TempDir dir("shadeproof-mesa");
  const fs::path image_path = dir.path() / kImageFile;
  run_refusing(options.driver, options.threads, options.timeout_seconds, dir.path(), [&] {
    Log child_log;
    model::Image image = detail::render_frame(scene, programs, vertex, fragment, child_log);
    image.metadata["shadeproof:gl_renderer"] = child_log.renderer;
    image.metadata["shadeproof:gl_version"] = child_log.version;
    image.metadata["shadeproof:glsl_version"] = child_log.glsl_version;
    image.metadata["shadeproof:mesa_setup_seconds"] = std::to_string(child_log.setup_seconds);
    image.metadata["shadeproof:seconds"] = std::to_string(child_log.seconds);
    image.metadata["shadeproof:mesa_messages"] = child_log.messages;
    model::write_exr(image_path.string(), image);
  });
  model::Image image = model::read_exr(image_path.string());
  if (image.width != scene.camera.width || image.height != scene.camera.height)
    throw model::IoError("mesa: the renderer wrote an image of the wrong size");
  image.metadata["shadeproof:gl_driver"] = to_string(options.driver);
  image.metadata["shadeproof:mesa_programs"] = programs_summary(programs);
  if (log) {
    log->renderer = image.metadata["shadeproof:gl_renderer"];
    log->version = image.metadata["shadeproof:gl_version"];
    log->glsl_version = image.metadata["shadeproof:glsl_version"];
    log->setup_seconds = std::stod(image.metadata["shadeproof:mesa_setup_seconds"]);
    log->seconds = std::stod(image.metadata["shadeproof:seconds"]);
    log->messages = image.metadata["shadeproof:mesa_messages"];
    log->terms = terms;
    log->programs = programs;
  }
  image.metadata.erase("shadeproof:mesa_messages");
  return image;
}

}  // namespace shadeproof::mesa
