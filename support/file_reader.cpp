#include "support/file_reader.h"

#include <fcntl.h>
#include <fmt/format.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>

namespace csl {
namespace {

// Closes the descriptor it owns (not standard input).
class Descriptor {
 public:
  explicit Descriptor(int fd, bool owned) : fd_(fd), owned_(owned) {}
  Descriptor(const Descriptor&) = delete;
  Descriptor& operator=(const Descriptor&) = delete;
  ~Descriptor() {
    if (owned_ && fd_ >= 0) ::close(fd_);
  }
  [[nodiscard]] int get() const { return fd_; }

 private:
  int fd_;
  bool owned_;
};

FileContents failure(std::string message) { return FileContents{{}, std::move(message)}; }

std::string too_large(const std::string& path, std::size_t size, std::size_t limit) {
  return fmt::format("'{}' is {}; the limit is {} (check the path, or raise the limit "
                     "with --max-bytes)",
                     path, human_size(size), human_size(limit));
}

}  // namespace

std::string human_size(std::size_t bytes) {
  if (bytes >= (std::size_t{1} << 20)) {
    return fmt::format("{:.1f} MiB", static_cast<double>(bytes) / (1024.0 * 1024.0));
  }
  return fmt::format("{} bytes", bytes);
}

FileContents read_file(const std::string& path, const FileReadOptions& options) {
  const bool from_stdin = path == "-";
  int flags = O_RDONLY | O_CLOEXEC | O_NOCTTY | O_NONBLOCK;
  if (!options.follow_symlinks) flags |= O_NOFOLLOW;
  Descriptor fd(from_stdin ? STDIN_FILENO : ::open(path.c_str(), flags), !from_stdin);
  if (fd.get() < 0) {
    if (errno == ELOOP && !options.follow_symlinks) {
      return failure(fmt::format("'{}' is a symbolic link; links are not followed here", path));
    }
    return failure(fmt::format("cannot open '{}': {}", path, std::strerror(errno)));
  }
  std::size_t expected = 0;
  if (!from_stdin) {
    // fstat on the opened file, so what is checked is what is read.
    struct stat info {};
    if (::fstat(fd.get(), &info) != 0) return failure(fmt::format("cannot stat '{}': {}", path, std::strerror(errno)));
    if (!S_ISREG(info.st_mode)) return failure(fmt::format("'{}' is not a regular file", path));
    expected = static_cast<std::size_t>(info.st_size);
    if (expected > options.max_bytes) return failure(too_large(path, expected, options.max_bytes));
    // O_NONBLOCK only kept open() from hanging on a FIFO swapped in; reads block as usual.
    ::fcntl(fd.get(), F_SETFL, ::fcntl(fd.get(), F_GETFL) & ~O_NONBLOCK);
  }
  std::string text;
  // One read of the size fstat gave (files in /proc say 0), then whatever else there is.
  // One byte more than that size, so that the read which finds the end has room and the
  // buffer is not doubled (a copy and a clear of the whole file) just to learn it.
  text.resize(expected > 0 ? expected + 1 : std::min<std::size_t>(64 * 1024, options.max_bytes + 1));
  std::size_t used = 0;
  for (;;) {
    if (used == text.size()) {
      if (used > options.max_bytes) return failure(too_large(path, used, options.max_bytes));
      text.resize(std::min(text.size() * 2, options.max_bytes + 1));
    }
    ssize_t got = ::read(fd.get(), text.data() + used, text.size() - used);
    if (got < 0) {
      if (errno == EINTR) continue;
      return failure(fmt::format("cannot read '{}': {}", path, std::strerror(errno)));
    }
    if (got == 0) break;
    used += static_cast<std::size_t>(got);
  }
  if (used > options.max_bytes) return failure(too_large(path, used, options.max_bytes));
  text.resize(used);
  return FileContents{std::move(text), std::nullopt};
}

}  // namespace csl
