#pragma once
// An exclusive advisory lock (flock) on a lock file, held for the object's lifetime, so
// that two engines never share an --out or an RPL folder. The lock goes with the
// process, also on kill -9, so a crashed engine never leaves a stale lock behind.
#include <optional>
#include <string>

namespace csl::runtime {

class FileLock {
 public:
  // Creates `path` if needed and locks it without waiting. nullopt with `error` set when
  // another process (or another FileLock in this one) holds it or it cannot be opened.
  static std::optional<FileLock> acquire(const std::string& path, std::string& error);

  FileLock(FileLock&& other) noexcept;
  FileLock& operator=(FileLock&& other) noexcept;
  FileLock(const FileLock&) = delete;
  FileLock& operator=(const FileLock&) = delete;
  ~FileLock();

  [[nodiscard]] const std::string& path() const { return path_; }

 private:
  FileLock(int fd, std::string path) : fd_(fd), path_(std::move(path)) {}
  int fd_ = -1;
  std::string path_;
};

}  // namespace csl::runtime
