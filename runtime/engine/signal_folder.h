#pragma once
// The signals folder (docs/ENGINE.md, "Signals"): a file NAME.json or NAME.xml per
// signal, written like a patch (write NAME.json.tmp, then rename it to NAME.json; files
// of other names are ignored). Each cycle the folder is listed and every file written
// since it was last read (another inode, size or modification time) is read with the
// RPL folder's safe read (regular files only, never a link, at most max_file_bytes)
// and delivered as an update. A file that cannot be read or parsed is refused, with its
// reason in NAME.json.rejected.txt beside it (and on the log, when one is given, as the
// DDS signal reader does). Deleting a file changes nothing: write
// {"value": false} to clear a signal.
#include <cstddef>
#include <map>
#include <ostream>
#include <string>
#include <vector>

#include "runtime/engine/atomic_file.h"
#include "runtime/engine/signal_source.h"

namespace csl::runtime {

// Where a run reads its signals when no folder is given: the RPL folder's sibling named
// after it, "RPL.signals" (--rpl run/rpl: run/rpl.signals).
std::string default_signals_dir(const std::string& rpl_dir);

class SignalFolder final : public SignalSource {
 public:
  // `writer` (not owned) writes the rejection files; `log` (not owned, may be null) gets
  // one line per refused file.
  SignalFolder(std::string dir, FileWriter& writer, std::size_t max_file_bytes = 64 * 1024,
               std::ostream* log = nullptr)
      : dir_(std::move(dir)), writer_(writer), max_file_bytes_(max_file_bytes), log_(log) {}

  [[nodiscard]] std::string name() const override { return "folder"; }
  void resume(const std::map<std::string, std::string>& last_keys) override;
  std::vector<SignalUpdate> poll(double now) override;
  [[nodiscard]] const std::string& dir() const { return dir_; }

 private:
  std::string dir_;
  FileWriter& writer_;
  std::size_t max_file_bytes_;
  std::ostream* log_;
  std::map<std::string, std::string> seen_;  // file name -> key of the version last read
};

}  // namespace csl::runtime
