#pragma once
// An exclusive advisory lock (flock) on a folder itself, held for the object's lifetime,
// so that two engines never share an --out or an RPL folder. The lock is taken on a
// descriptor of the directory, not on a lock file: there is no file to delete (which let
// a second engine start) and none to plant as a symbolic link (which made the engine
// truncate whatever it pointed to). The lock goes with the process, also on kill -9, so a
// crashed engine never leaves a stale lock behind.
#include <optional>
#include <string>

namespace csl::runtime {

class FolderLock {
 public:
  // Locks the directory `dir` without waiting. nullopt with `error` set when another
  // process (or another FolderLock in this one) holds it, or it cannot be opened.
  static std::optional<FolderLock> acquire(const std::string& dir, std::string& error);

  FolderLock(FolderLock&& other) noexcept;
  FolderLock& operator=(FolderLock&& other) noexcept;
  FolderLock(const FolderLock&) = delete;
  FolderLock& operator=(const FolderLock&) = delete;
  ~FolderLock();

  [[nodiscard]] const std::string& dir() const { return dir_; }
  // Whether `dir` names the folder this lock holds (the same device and inode).
  [[nodiscard]] bool holds(const std::string& dir) const;

 private:
  FolderLock(int fd, std::string dir) : fd_(fd), dir_(std::move(dir)) {}
  int fd_ = -1;
  std::string dir_;
};

}  // namespace csl::runtime
