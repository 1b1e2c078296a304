#include "runtime/engine/atomic_file.h"

#include <fcntl.h>
#include <sys/random.h>
#include <fmt/format.h>
#include <unistd.h>

#include <cerrno>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <random>

namespace csl::runtime {
namespace {

WriteResult failure(const std::string& path, const char* what, int err) {
  // fmt rather than operator+: g++ 12 reports a false -Wrestrict on the concatenation.
  return {false, fmt::format("{}: {}: {}", path, what, std::strerror(err))};
}

// Closes a descriptor on every path out of a write.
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

// An unpredictable suffix (from the kernel's random source, no state kept here): a
// temporary's name cannot be planted in advance.
std::string random_suffix() {
  std::uint64_t value = 0;
  if (::getrandom(&value, sizeof value, 0) != static_cast<ssize_t>(sizeof value)) {
    value = std::random_device{}();  // getrandom cannot fail for 8 bytes; belt and braces
  }
  return fmt::format("{:016x}", value);
}

bool write_all(int fd, std::string_view content) {
  const char* data = content.data();
  std::size_t left = content.size();
  while (left > 0) {
    ssize_t n = ::write(fd, data, left);
    if (n < 0) {
      if (errno == EINTR) continue;
      return false;
    }
    data += n;
    left -= static_cast<std::size_t>(n);
  }
  return true;
}

std::string parent_of(const std::string& path) {
  std::filesystem::path dir = std::filesystem::path(path).parent_path();
  return dir.empty() ? std::string(".") : dir.string();
}

}  // namespace

void sync_directory(const std::string& dir) {
  Fd dfd(::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC));
  if (dfd.get() >= 0) ::fsync(dfd.get());
}

std::string write_temporary(const std::string& dir, const std::string& base,
                            std::string_view content, SyncMode sync, mode_t mode,
                            std::string& error) {
  const std::string target = (std::filesystem::path(dir) / base).string();
  std::string tmp;
  int raw = -1;
  for (int attempt = 0; attempt < 16 && raw < 0; ++attempt) {
    tmp = (std::filesystem::path(dir) / fmt::format(".{}.{}.tmp", base, random_suffix())).string();
    raw = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, mode);
    if (raw < 0 && errno != EEXIST) break;
  }
  Fd fd(raw);
  if (fd.get() < 0) {
    error = failure(target, "cannot create temporary file", errno).error;
    return {};
  }
  if (!write_all(fd.get(), content)) {
    error = failure(target, "cannot write", errno).error;
    ::unlink(tmp.c_str());
    return {};
  }
  if (sync == SyncMode::Full && ::fsync(fd.get()) != 0) {
    error = failure(target, "cannot sync", errno).error;
    ::unlink(tmp.c_str());
    return {};
  }
  if (fd.release_close() != 0) {
    error = failure(target, "cannot close", errno).error;
    ::unlink(tmp.c_str());
    return {};
  }
  return tmp;
}

WriteResult write_file_atomic(const std::string& path, std::string_view content,
                              SyncMode sync, mode_t mode) {
  const std::string dir = parent_of(path);
  const std::string base = std::filesystem::path(path).filename().string();
  // Anyone who can write the folder can delete our temporary between its creation and
  // the rename (ENOENT). The content is still in memory: write it again, a few times,
  // rather than stop the run for a file that is only a view of the journal.
  constexpr int kAttempts = 4;
  for (int attempt = 1;; ++attempt) {
    std::string error;
    const std::string tmp = write_temporary(dir, base, content, sync, mode, error);
    if (tmp.empty()) return {false, error};
    if (::rename(tmp.c_str(), path.c_str()) == 0) break;
    const int err = errno;
    ::unlink(tmp.c_str());
    if (err != ENOENT || attempt == kAttempts) {
      return failure(path, "cannot rename temporary file", err);
    }
  }
  if (sync == SyncMode::Full) sync_directory(dir);  // make the rename itself durable
  return {};
}

WriteResult PosixFileWriter::write_atomic(const std::string& path, std::string_view content,
                                          mode_t mode) {
  return write_file_atomic(path, content, sync_, mode);
}

}  // namespace csl::runtime
