#pragma once
// Whole-file writes that are never seen half done: the text goes to a new temporary file
// in the same directory (`.NAME.<random>.tmp`, created with O_EXCL|O_NOFOLLOW, so a name
// planted in advance, a symbolic link included, is never opened), is fsync'ed, renamed
// over PATH (rename replaces a symbolic link at PATH, it never writes through it), and the
// directory is fsync'ed. On any failure (full disk, read-only or missing folder) PATH is
// left as it was, the temporary is removed, and the reason is returned.
#include <string>
#include <string_view>
#include <sys/types.h>

namespace csl::runtime {

struct WriteResult {
  bool ok = true;
  std::string error;  // "PATH: reason" when !ok
};

// The permission bits of the files the engine creates (before the umask): outputs are for
// anyone who may read the folder; rejection files echo lines of a patch, so only the
// engine's user reads them.
inline constexpr mode_t kPublicFileMode = 0644;
inline constexpr mode_t kPrivateFileMode = 0600;

// The engine writes every output through this interface, so tests can inject failures
// (ENOSPC) that root cannot provoke with permissions.
class FileWriter {
 public:
  virtual ~FileWriter() = default;
  virtual WriteResult write_atomic(const std::string& path, std::string_view content,
                                   mode_t mode) = 0;
  WriteResult write_atomic(const std::string& path, std::string_view content) {
    return write_atomic(path, content, kPublicFileMode);
  }
};

// Full: fsync the file before the rename and the directory after it, so the new text
// survives power loss. None: skip both; still atomic for readers and across kill -9
// (the kernel keeps the data), for tests and benchmarks (cslrun --no-sync).
enum class SyncMode { Full, None };

class PosixFileWriter final : public FileWriter {
 public:
  explicit PosixFileWriter(SyncMode sync = SyncMode::Full) : sync_(sync) {}
  using FileWriter::write_atomic;
  WriteResult write_atomic(const std::string& path, std::string_view content,
                           mode_t mode) override;

 private:
  SyncMode sync_;
};

WriteResult write_file_atomic(const std::string& path, std::string_view content,
                              SyncMode sync = SyncMode::Full, mode_t mode = kPublicFileMode);

// A new file DIR/.BASE.<random>.tmp holding `content` (O_CREAT|O_EXCL|O_NOFOLLOW, fsync'ed
// when `sync` is Full), for a caller that then renames or links it into place. Returns its
// path, or an empty string with `error` ("PATH: reason") set.
std::string write_temporary(const std::string& dir, const std::string& base,
                            std::string_view content, SyncMode sync, mode_t mode,
                            std::string& error);

// fsync on a directory, so that a rename or link in it is durable.
void sync_directory(const std::string& dir);

}  // namespace csl::runtime
