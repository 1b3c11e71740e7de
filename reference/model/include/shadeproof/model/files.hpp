// The one place inputs are opened and outputs written (docs/robustness.md, "Paths and files").
//
// Inputs: only regular files are read (a FIFO would block forever, /dev/zero never ends), each
// up to a bound of its kind. Outputs: written beside the target and renamed over it, so a
// reader never sees half a file; a character device or a pipe (/dev/null, /dev/stdout) is
// written directly instead, since renaming over it would replace the device by a file.
// Names that become file names (scene and configuration names) pass one check.
#pragma once

#include <cstdint>
#include <cstdio>
#include <memory>
#include <string>
#include <string_view>

namespace shadeproof::model {

class TemporaryPath;  // interrupt.hpp

// Input size bounds, far above any real file and far below what exhausts memory.
constexpr std::uint64_t kMaxJsonInputBytes = 64ull << 20;      // scene.json, gate.json
constexpr std::uint64_t kMaxSummaryBytes = 512ull << 20;       // summary.json of a run
constexpr std::uint64_t kMaxObjBytes = 2ull << 30;             // one OBJ mesh
// Longest scene or configuration name: the file names derived from it (NAME.exr,
// A--B.heat.png, their temporary names) stay under the 255 bytes of a Linux file name.
constexpr std::size_t kMaxNameBytes = 100;

// Why `path` cannot be read as an input ("is a FIFO (only regular files are read)", "No
// such file or directory"), or "" when it is a regular file (symbolic links followed).
std::string input_file_problem(const std::string& path);

// The whole of a regular file. Opened without blocking and checked after opening, so a file
// swapped for a FIFO between a check and the open cannot hang the read. Throws
// InputError(path, "", "cannot read KIND: problem") for a missing, non-regular, unreadable or
// larger than `max_bytes` file.
std::string read_input_file(const std::string& path, std::uint64_t max_bytes,
                            const std::string& kind);

// Opens a regular input file for reading (the same checks as read_input_file, no size
// bound: a binary image's size is bounded by its header's checks). Throws IoError.
std::FILE* open_input_file(const std::string& path);

// Why `name` cannot become a file name, or "": empty, longer than kMaxNameBytes, a '/', a
// '\\', "..", a NUL or control character, or a leading '.'.
std::string file_name_problem(std::string_view name);

// Whether `path` is `dir` or lies inside it, by file identity (device and inode) of `dir`
// and each existing ancestor of `path` after resolving symbolic links; `path` need not exist.
bool is_within(const std::string& path, const std::string& dir);

// Why `path` cannot be an output file, or "": empty, an existing directory or other
// non-regular file that is neither a character device nor a pipe, a FIFO no process reads
// (opening it would block), a parent that is no
// directory, or a name too long for its temporary file; then a probe: the temporary file is
// created and removed, so an unwritable directory is found before any work is done.
std::string output_file_problem(const std::string& path);

// An output file being written: write to `path()`; commit() makes it the target. For a
// regular target (or none yet) path() is a temporary file beside it, renamed over it by
// commit() and removed by the destructor when not committed (and by an interrupted run:
// interrupt.hpp); for a character device or a pipe it is the target itself.
class OutputFile {
 public:
  explicit OutputFile(std::string target);  // throws IoError (output_file_problem)
  ~OutputFile();
  OutputFile(const OutputFile&) = delete;
  OutputFile& operator=(const OutputFile&) = delete;
  const std::string& path() const { return write_path_; }
  void commit();  // throws IoError naming the target

 private:
  std::string target_, write_path_;
  bool direct_ = false, committed_ = false;
  std::unique_ptr<TemporaryPath> registered_;
};

// `bytes` as the whole of the output file `path`, through an OutputFile. Throws IoError.
void write_output_file(const std::string& path, std::string_view bytes);

}  // namespace shadeproof::model
