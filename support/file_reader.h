#pragma once
// The one reader of user files: every program reads a file the user named (a mission, a
// patch, a fleet, a CCS script, a state file) through read_file, so each treats a missing
// file, a directory, a device, an oversized file or a read error (EIO, a /proc file that
// cannot be read) the same way: as a message, never an exception or a crash.
#include <cstddef>
#include <optional>
#include <string>

namespace csl {

struct FileReadOptions {
  // Larger files are refused before reading (what the reader accepts is up to the caller).
  std::size_t max_bytes = std::size_t{256} << 20;
  // Off: a symbolic link is refused (O_NOFOLLOW), for files in folders others can write.
  bool follow_symlinks = true;
};

struct FileContents {
  std::string text;
  // Set when the file could not be read; then text is empty. A sentence naming the path
  // and the reason, e.g. "cannot read '/proc/self/mem': Input/output error".
  std::optional<std::string> error;
};

// Reads a whole regular file. "-" reads standard input (up to max_bytes).
FileContents read_file(const std::string& path, const FileReadOptions& options = {});

// "12.3 MiB" or "512 bytes": sizes in messages.
std::string human_size(std::size_t bytes);

}  // namespace csl
