// User variants: loading (dlopen) and evaluation in a forked child (user_variant.hpp).
#include "user_variant.hpp"

#include "shadeproof/model/errors.hpp"
#include "shadeproof/model/files.hpp"
#include "shadeproof/model/process.hpp"
#include "shadeproof/model/temp_dir.hpp"

#include <dlfcn.h>

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <set>

namespace shadeproof::formulas_report::detail {
namespace {

bool valid_name(const std::string& name) {
  if (name.empty() || name.size() > 64) return false;
  return std::all_of(name.begin(), name.end(), [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
           c == '_' || c == '-';
  });
}

std::string dl_error() {
  const char* e = dlerror();
  return e ? e : "unknown error";
}

}  // namespace

std::vector<std::shared_ptr<const LoadedUserVariant>> load_user_variants(
    const Options& options, const std::vector<std::string>& builtin_variants) {
  std::vector<std::shared_ptr<const LoadedUserVariant>> out;
  std::set<std::string> names(builtin_variants.begin(), builtin_variants.end());
  for (const UserVariant& v : options.user_variants) {
    if (!valid_name(v.name))
      throw model::InputError("--variant", v.name,
                              "a variant's name is 1 to 64 of A-Z, a-z, 0-9, '_' and '-'");
    if (v.name.rfind("fast_", 0) == 0 || !names.insert(v.name).second)
      throw model::InputError("--variant", v.name,
                              "the name is taken (by one of ours or an earlier --variant)");
    if (const std::string problem = model::input_file_problem(v.path); !problem.empty())
      throw model::InputError(v.path, "", problem);
    // A name without '/' would be searched for on the library path: it is this file.
    const std::string path = v.path.find('/') == std::string::npos ? "./" + v.path : v.path;
    dlerror();
    void* handle = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (handle == nullptr)
      throw model::InputError(v.path, "", "cannot be loaded as a shared library: " + dl_error());
    // Never unloaded: its functions are called until the report is written.
    const auto abi = reinterpret_cast<shadeproof_variant_abi_fn>(dlsym(handle, "shadeproof_variant_abi"));
    if (abi == nullptr)
      throw model::InputError(v.path, "",
                              "exports no shadeproof_variant_abi: not a shadeproof variant library "
                              "(shadeproof/formulas_report/variant_abi.h)");
    if (const int version = abi(); version != SHADEPROOF_VARIANT_ABI)
      throw model::InputError(v.path, "",
                              "shadeproof_variant_abi() is " + std::to_string(version) +
                                  ", this shadeproof reads ABI " +
                                  std::to_string(SHADEPROOF_VARIANT_ABI));
    auto loaded = std::make_shared<LoadedUserVariant>();
    loaded->info.name = v.name;
    loaded->info.path = v.path;
    for (const FormulaDef& def : catalogue()) {
      // The formulas this run measures (--only): the others are neither used nor missing.
      if (!options.only.empty() &&
          std::find(options.only.begin(), options.only.end(), def.name) == options.only.end())
        continue;
      const std::string symbol = "shadeproof_variant_" + def.name;
      if (auto* fn = reinterpret_cast<shadeproof_variant_fn>(dlsym(handle, symbol.c_str()))) {
        loaded->functions[def.name] = fn;
        loaded->info.implemented.push_back(def.name);
      } else {
        loaded->info.missing.push_back(def.name);
      }
    }
    out.push_back(std::move(loaded));
  }
  return out;
}

UserRun run_user_variant(shadeproof_variant_fn fn, const FormulaDef& def, const InputSet& set,
                         const Points& pts, bool timing, double time_limit_seconds) {
  UserRun run;
  const auto ni = static_cast<std::size_t>(def.inputs), no = static_cast<std::size_t>(def.outputs);
  const std::size_t values = pts.n * no;
  model::TempDir dir("shadeproof-variant");
  const std::string file = (dir.path() / "out.bin").string();
  model::ProcessOptions process;
  process.directory = dir.path().string();
  process.stderr_path = (dir.path() / "stderr.txt").string();
  process.time_limit_seconds = time_limit_seconds;
  const model::ProcessResult result = model::run_forked(
      [&] {
        std::vector<float> out(values, 0.0f);
        // Each call gets its own copy of the inputs: a function that writes into them
        // cannot change the next point's.
        std::vector<float> in(ni), params(set.params);
        for (std::size_t i = 0; i < pts.n; ++i) {
          std::copy_n(pts.in.data() + i * ni, ni, in.data());
          fn(in.data(), params.data(), out.data() + i * no);
        }
        double ns = -1;
        if (timing) {
          std::vector<float> scratch(values);
          ns = time_ns(pts.n, [&] {
            for (std::size_t i = 0; i < pts.n; ++i)
              fn(pts.in.data() + i * ni, set.params.data(), scratch.data() + i * no);
          });
        }
        std::FILE* f = std::fopen(file.c_str(), "wb");
        if (f == nullptr) return 71;
        const bool written = std::fwrite(out.data(), sizeof(float), values, f) == values &&
                             std::fwrite(&ns, sizeof ns, 1, f) == 1;
        return std::fclose(f) == 0 && written ? 0 : 71;
      },
      process);
  if (!result.started) {
    run.failure = "could not start a child process: " + result.start_error;
  } else if (result.timed_out) {
    run.failure = "did not finish within " + std::to_string(static_cast<int>(time_limit_seconds)) +
                  " s (killed)";
  } else if (result.signal != 0) {
    const char* name = strsignal(result.signal);
    run.failure = "crashed: signal " + std::to_string(result.signal) + " (" +
                  (name ? name : "?") + ")";
  } else if (result.exit_code != 0) {
    run.failure = "the child exited with code " + std::to_string(result.exit_code) +
                  " (the function called exit, or its outputs could not be written)";
  } else {
    std::ifstream in(file, std::ios::binary);
    run.out.resize(values);
    in.read(reinterpret_cast<char*>(run.out.data()),
            static_cast<std::streamsize>(values * sizeof(float)));
    in.read(reinterpret_cast<char*>(&run.ns_per_eval), sizeof run.ns_per_eval);
    if (!in) {
      run.out.clear();
      run.failure = "the child's outputs are incomplete";
    }
  }
  return run;
}

}  // namespace shadeproof::formulas_report::detail
