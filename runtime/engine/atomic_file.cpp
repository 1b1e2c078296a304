#include "runtime/engine/atomic_file.h"

#include <fcntl.h>
#include <fmt/format.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>

namespace csl::runtime {
namespace {

WriteResult failure(const std::string& path, const char* what, int err) {
  // fmt rather than operator+: g++ 12 reports a false -Wrestrict on the concatenation.
  return {false, fmt::format("{}: {}: {}", path, what, std::strerror(err))};
}

// Closes a descriptor on every path out of write_file_atomic.
class Fd {
 public:
  explicit Fd(int fd) : fd_(fd) {}
  Fd(const Fd&) = delete;
  Fd& operator=(const Fd&) = delete;
  ~Fd() {
    if (fd_ >= 0) ::close(fd_);
  }
  [[nodiscard]] int get() const { return fd_; }
  int release_close() {
    int rc = ::close(fd_);
    fd_ = -1;
    return rc;
  }

 private:
  int fd_;
};

}  // namespace

WriteResult write_file_atomic(const std::string& path, std::string_view content,
                              SyncMode sync) {
  std::string tmp = path;
  tmp.append(".tmp");
  Fd fd(::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644));
  if (fd.get() < 0) return failure(path, "cannot create temporary file", errno);
  const char* data = content.data();
  std::size_t left = content.size();
  while (left > 0) {
    ssize_t n = ::write(fd.get(), data, left);
    if (n < 0) {
      if (errno == EINTR) continue;
      int err = errno;
      ::unlink(tmp.c_str());
      return failure(path, "cannot write", err);
    }
    data += n;
    left -= static_cast<std::size_t>(n);
  }
  if (sync == SyncMode::Full && ::fsync(fd.get()) != 0) {
    int err = errno;
    ::unlink(tmp.c_str());
    return failure(path, "cannot sync", err);
  }
  if (fd.release_close() != 0) {
    int err = errno;
    ::unlink(tmp.c_str());
    return failure(path, "cannot close", err);
  }
  if (::rename(tmp.c_str(), path.c_str()) != 0) {
    int err = errno;
    ::unlink(tmp.c_str());
    return failure(path, "cannot rename temporary file", err);
  }
  if (sync == SyncMode::None) return {};
  // Make the rename itself durable.
  std::filesystem::path dir = std::filesystem::path(path).parent_path();
  if (dir.empty()) dir = std::filesystem::path(".");
  Fd dfd(::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC));
  if (dfd.get() >= 0) ::fsync(dfd.get());
  return {};
}

WriteResult PosixFileWriter::write_atomic(const std::string& path, std::string_view content) {
  return write_file_atomic(path, content, sync_);
}

}  // namespace csl::runtime
