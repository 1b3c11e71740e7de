// Inputs opened, outputs written, names checked: files.hpp.
#include "shadeproof/model/files.hpp"

#include "shadeproof/model/errors.hpp"
#include "shadeproof/model/interrupt.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>

namespace shadeproof::model {
namespace {

namespace fs = std::filesystem;

const char* kind_of(mode_t mode) {
  if (S_ISDIR(mode)) return "a directory";
  if (S_ISFIFO(mode)) return "a FIFO";
  if (S_ISCHR(mode)) return "a character device";
  if (S_ISBLK(mode)) return "a block device";
  if (S_ISSOCK(mode)) return "a socket";
  return "not a regular file";
}

std::string not_regular(mode_t mode) {
  if (S_ISDIR(mode)) return std::strerror(EISDIR);  // as open() and read() would say
  return std::string("is ") + kind_of(mode) + " (only regular files are read)";
}

std::string stat_problem(const std::string& path, int error) {
  struct stat link;
  if (error == ENOENT && lstat(path.c_str(), &link) == 0 && S_ISLNK(link.st_mode))
    return "a symbolic link to a file that does not exist";
  return std::strerror(error);
}

// Opens `path` for reading without blocking (a FIFO's open would wait for a writer) and
// checks what was opened. Returns the descriptor, or -1 with the problem in `problem`.
int open_regular(const std::string& path, std::string& problem, struct stat& status) {
  const int fd = open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) {
    problem = stat_problem(path, errno);
    return -1;
  }
  if (fstat(fd, &status) != 0 || !S_ISREG(status.st_mode)) {
    problem = S_ISREG(status.st_mode) ? std::strerror(errno) : not_regular(status.st_mode);
    close(fd);
    return -1;
  }
  fcntl(fd, F_SETFL, fcntl(fd, F_GETFL) & ~O_NONBLOCK);
  return fd;
}

std::string temporary_name(const std::string& target) {
  return target + ".tmp-" + std::to_string(static_cast<long long>(::getpid()));
}
constexpr std::size_t kTemporarySuffixBytes = 16;  // ".tmp-" and a pid of up to 10 digits

// The file an output named `path` replaces: through a symbolic link to an existing file, the
// file it names (the link stays; /dev/stdout redirected to a file is that file), else `path`.
std::string replaced_file(const std::string& path) {
  std::error_code error;
  if (!fs::is_symlink(path, error) || !fs::exists(path, error)) return path;
  const fs::path target = fs::canonical(path, error);
  return error ? path : target.string();
}

// The checks of output_file_problem that need no probe; `direct` is set for a device or pipe.
std::string target_problem(const std::string& path, bool& direct) {
  direct = false;
  if (path.empty()) return "empty path";
  struct stat status;
  if (stat(path.c_str(), &status) == 0) {
    if (S_ISDIR(status.st_mode)) return "is a directory (expected a file name)";
    if (S_ISCHR(status.st_mode) || S_ISFIFO(status.st_mode)) {
      direct = true;
      if (S_ISFIFO(status.st_mode)) {  // with no reader, opening it would block forever
        const int fd = open(path.c_str(), O_WRONLY | O_NONBLOCK | O_CLOEXEC);
        if (fd < 0) return errno == ENXIO ? "is a FIFO that no process reads" : std::strerror(errno);
        close(fd);
      }
      return "";
    }
    if (!S_ISREG(status.st_mode))
      return std::string("is ") + kind_of(status.st_mode) +
             " (only regular files, character devices and pipes are written)";
  }
  const fs::path file(replaced_file(path));
  const fs::path parent = file.has_parent_path() ? file.parent_path() : fs::path(".");
  if (stat(parent.c_str(), &status) != 0)
    return "directory " + parent.string() + " does not exist";
  if (!S_ISDIR(status.st_mode)) return parent.string() + " is not a directory";
  const long limit = pathconf(parent.c_str(), _PC_NAME_MAX);
  const std::size_t max_name = limit > 0 ? static_cast<std::size_t>(limit) : 255;
  const std::size_t name = file.filename().string().size();
  if (name + kTemporarySuffixBytes > max_name)
    return "file name too long (" + std::to_string(name) + " bytes; at most " +
           std::to_string(max_name - kTemporarySuffixBytes) + " here)";
  return "";
}

}  // namespace

std::string input_file_problem(const std::string& path) {
  struct stat status;
  if (stat(path.c_str(), &status) != 0) return stat_problem(path, errno);
  return S_ISREG(status.st_mode) ? "" : not_regular(status.st_mode);
}

std::string read_input_file(const std::string& path, std::uint64_t max_bytes,
                            const std::string& kind) {
  auto refuse = [&](const std::string& problem) -> std::string {
    throw InputError(path, "", "cannot read " + kind + ": " + problem);
  };
  std::string problem;
  struct stat status;
  const int fd = open_regular(path, problem, status);
  if (fd < 0) return refuse(problem);
  const auto size = static_cast<std::uint64_t>(status.st_size);
  if (size > max_bytes) {
    close(fd);
    return refuse(std::to_string(size) + " bytes, more than the " + std::to_string(max_bytes) +
                  " a " + kind + " may have");
  }
  std::string text(static_cast<std::size_t>(size), '\0');
  std::size_t done = 0;
  while (done < text.size()) {
    const ssize_t n = read(fd, text.data() + done, text.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) {
      const int error = errno;
      close(fd);
      return refuse(std::strerror(error));
    }
    if (n == 0) break;  // shrank while read: what is there
    done += static_cast<std::size_t>(n);
  }
  close(fd);
  text.resize(done);
  return text;
}

std::FILE* open_input_file(const std::string& path) {
  std::string problem;
  struct stat status;
  const int fd = open_regular(path, problem, status);
  std::FILE* file = fd < 0 ? nullptr : fdopen(fd, "rb");
  if (fd >= 0 && file == nullptr) {
    problem = std::strerror(errno);
    close(fd);
  }
  if (file == nullptr) throw IoError(path + ": cannot open: " + problem);
  return file;
}

std::string file_name_problem(std::string_view name) {
  if (name.empty()) return "empty name";
  if (name.size() > kMaxNameBytes)
    return std::to_string(name.size()) + " bytes long (at most " + std::to_string(kMaxNameBytes) +
           ")";
  if (name.front() == '.') return "begins with '.'";
  for (const char c : name) {
    if (c == '/' || c == '\\') return "contains a '" + std::string(1, c) + "'";
    if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) return "contains a control character";
  }
  return "";
}

bool is_within(const std::string& path, const std::string& dir) {
  std::error_code error;
  fs::path p = fs::weakly_canonical(fs::absolute(path, error), error);
  for (;;) {
    if (fs::exists(p, error) && fs::equivalent(p, dir, error)) return true;
    if (!p.has_relative_path()) return false;  // reached the root
    p = p.parent_path();
  }
}

std::string output_file_problem(const std::string& path) {
  bool direct = false;
  if (std::string problem = target_problem(path, direct); !problem.empty() || direct)
    return problem;
  const std::string probe = temporary_name(replaced_file(path));
  const int fd = open(probe.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0600);
  if (fd < 0) return errno == EEXIST ? "" : std::string("cannot be created: ") + std::strerror(errno);
  close(fd);
  unlink(probe.c_str());
  return "";
}

OutputFile::OutputFile(std::string target) : target_(std::move(target)) {
  if (std::string problem = target_problem(target_, direct_); !problem.empty())
    throw IoError(target_ + ": cannot write: " + problem);
  if (!direct_) target_ = replaced_file(target_);
  write_path_ = direct_ ? target_ : temporary_name(target_);
  if (!direct_) registered_ = std::make_unique<TemporaryPath>(write_path_);
}

OutputFile::~OutputFile() {
  if (!direct_ && !committed_) std::remove(write_path_.c_str());
}

void OutputFile::commit() {
  if (direct_ || committed_) return;
  if (std::rename(write_path_.c_str(), target_.c_str()) != 0) {
    const int error = errno;
    std::remove(write_path_.c_str());
    throw IoError(target_ + ": cannot rename " + write_path_ + " over it: " + std::strerror(error));
  }
  committed_ = true;
}

void write_output_file(const std::string& path, std::string_view bytes) {
  OutputFile file(path);
  {
    std::ofstream out(file.path(), std::ios::binary | std::ios::trunc);
    out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    out.close();
    if (!out) throw IoError(path + ": cannot write");
  }
  file.commit();
}

}  // namespace shadeproof::model
