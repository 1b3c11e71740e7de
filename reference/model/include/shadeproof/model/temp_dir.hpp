// A fresh private temporary directory (mkdtemp under $TMPDIR or /tmp), removed with everything
// in it by the destructor unless kept, and by an interrupted run whether kept or not
// (interrupt.hpp). Used by the external backends for their files.
#pragma once

#include "shadeproof/model/errors.hpp"
#include "shadeproof/model/interrupt.hpp"

#include <stdlib.h>

#include <cstdlib>
#include <filesystem>
#include <optional>
#include <string>
#include <system_error>

namespace shadeproof::model {

class TempDir {
 public:
  // `prefix` names the directory for people looking at /tmp: "shadeproof-povray".
  explicit TempDir(const std::string& prefix) {
    const char* root = std::getenv("TMPDIR");
    std::string pattern = std::string(root && *root ? root : "/tmp") + "/" + prefix + "-XXXXXX";
    if (mkdtemp(pattern.data()) == nullptr)
      throw IoError(pattern + ": cannot create a temporary directory");
    path_ = pattern;
    registered_.emplace(pattern);
  }
  ~TempDir() {
    std::error_code ignored;
    if (!keep_) std::filesystem::remove_all(path_, ignored);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  const std::filesystem::path& path() const { return path_; }
  void keep() { keep_ = true; }

 private:
  std::filesystem::path path_;
  bool keep_ = false;
  std::optional<TemporaryPath> registered_;
};

}  // namespace shadeproof::model
