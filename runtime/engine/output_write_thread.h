#pragma once
// The thread that writes the output documents off the Publisher cycle (docs/ENGINE.md,
// "Outputs"). The engine hands it each changed document as an immutable text; one slot per
// file holds the newest text not yet written, so a text that comes while the file's
// previous one waits replaces it (the file always ends at the newest text; an older one
// may never be written). The first failed write is kept for the engine to report and stops
// every later write. The destructor writes what is pending and joins the thread.
#include <condition_variable>
#include <memory>
#include <mutex>
#include <stop_token>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include "runtime/engine/atomic_file.h"

namespace csl::runtime {

class OutputWriteThread {
 public:
  using Text = std::shared_ptr<const std::string>;

  // `writer` (not owned, outlives this) is called from the thread; it must allow calls
  // from another thread at the same time (PosixFileWriter keeps no state).
  explicit OutputWriteThread(FileWriter& writer);
  OutputWriteThread(const OutputWriteThread&) = delete;
  OutputWriteThread& operator=(const OutputWriteThread&) = delete;
  ~OutputWriteThread() = default;  // the jthread stops after the pending writes, then joins

  // Queues `text` for `path`, replacing a text for `path` not yet written. Ignored after a
  // failure (the run ends on it).
  void submit(const std::string& path, Text text);
  // Waits until every queued text is written. false with the first failure's reason
  // ("PATH: cannot write: ...").
  bool flush(std::string& error);
  // Does not wait: false with the first failure's reason if a write has failed.
  bool check(std::string& error) const;

 private:
  void loop(const std::stop_token& stop);

  FileWriter& writer_;
  mutable std::mutex mutex_;
  std::condition_variable_any wake_;  // something to write, or stop
  std::condition_variable idle_;      // a write ended
  std::vector<std::pair<std::string, Text>> pending_;  // one slot per path, in order came
  bool writing_ = false;
  std::string error_;
  std::jthread thread_;  // last: starts after, and is joined before, what it uses
};

}  // namespace csl::runtime
