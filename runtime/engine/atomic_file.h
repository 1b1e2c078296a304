#pragma once
// Whole-file writes that are never seen half done: the text goes to `PATH.tmp` in the
// same directory, is fsync'ed, renamed over PATH, and the directory is fsync'ed. On any
// failure (full disk, read-only or missing folder) PATH is left as it was, the
// temporary is removed, and the reason is returned.
#include <string>
#include <string_view>

namespace csl::runtime {

struct WriteResult {
  bool ok = true;
  std::string error;  // "PATH: reason" when !ok
};

// The engine writes every output through this interface, so tests can inject failures
// (ENOSPC) that root cannot provoke with permissions.
class FileWriter {
 public:
  virtual ~FileWriter() = default;
  virtual WriteResult write_atomic(const std::string& path, std::string_view content) = 0;
};

class PosixFileWriter final : public FileWriter {
 public:
  WriteResult write_atomic(const std::string& path, std::string_view content) override;
};

WriteResult write_file_atomic(const std::string& path, std::string_view content);

}  // namespace csl::runtime
