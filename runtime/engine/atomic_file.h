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

// Full: fsync the file before the rename and the directory after it, so the new text
// survives power loss. None: skip both; still atomic for readers and across kill -9
// (the kernel keeps the data), for tests and benchmarks (cslrun --no-sync).
enum class SyncMode { Full, None };

class PosixFileWriter final : public FileWriter {
 public:
  explicit PosixFileWriter(SyncMode sync = SyncMode::Full) : sync_(sync) {}
  WriteResult write_atomic(const std::string& path, std::string_view content) override;

 private:
  SyncMode sync_;
};

WriteResult write_file_atomic(const std::string& path, std::string_view content,
                              SyncMode sync = SyncMode::Full);

}  // namespace csl::runtime
