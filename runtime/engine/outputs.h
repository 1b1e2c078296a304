#pragma once
// The engine's output documents in --out, each canonical XML written atomically
// (atomic_file.h): controller.xml (the running controller, as MCL), tasks.xml
// (Task_State), resources.xml (Resource_State), tokens.xml (Token_State).
// refresh() renders the documents whose inputs changed in the cycle and rewrites a file
// only when its text differs from what it holds. Each text is kept immutable behind a
// shared_ptr, so the operator server's snapshot shares it instead of copying it.
// The writes happen in refresh() (OutputWrites::InCycle) or on an OutputWriteThread
// (OutputWrites::Background; docs/ENGINE.md, "Outputs").
#include <memory>
#include <optional>
#include <string>

#include "runtime/core/csl_state.h"
#include "runtime/engine/atomic_file.h"
#include "runtime/engine/output_write_thread.h"

namespace csl::runtime {

struct OutputChanges {
  bool state = false;      // the controller, tasks or tokens may have changed
  bool resources = false;  // a Resource_State came in
};

// Where the files are written. InCycle: in refresh(), on the caller's thread, which
// returns once they are (a failure is its result). Background: refresh() renders and hands
// the changed texts to a writer thread, and returns; a failure is reported by the next
// check() or flush().
enum class OutputWrites { InCycle, Background };

class OutputWriter {
 public:
  OutputWriter(std::string dir, FileWriter& writer, OutputWrites mode = OutputWrites::InCycle);

  // Writes the changed documents (or hands them to the writer thread); `now` is the cycle
  // time (the Task_State's send_time). On failure returns false with `error`; the files
  // keep their previous content.
  bool refresh(const CslState& state, double now, OutputChanges changes, std::string& error);
  // Renders all four and returns when they are written (after start-up or recovery).
  bool write_all(const CslState& state, double now, std::string& error) {
    return refresh(state, now, {true, true}, error) && flush(error);
  }
  // Background: false with the reason if a write has failed (does not wait). InCycle: true.
  bool check(std::string& error) const;
  // Returns when every text handed over is in its file (at once for InCycle); false with
  // the first failure's reason.
  bool flush(std::string& error);

  [[nodiscard]] std::string path_of(const char* name) const;
  // What each file holds now, or (Background) will hold once written (never null; a text that changes is a new string, the old
  // one stays as it was for whoever shares it).
  using Text = std::shared_ptr<const std::string>;
  [[nodiscard]] const Text& controller_text() const { return controller_; }
  [[nodiscard]] const Text& tasks_text() const { return tasks_; }
  [[nodiscard]] const Text& resources_text() const { return resources_; }
  [[nodiscard]] const Text& tokens_text() const { return tokens_; }

 private:
  bool put(const char* name, std::string text, Text& last, std::string& error);

  std::string dir_;
  FileWriter& writer_;
  std::optional<OutputWriteThread> thread_;  // Background only
  Text controller_ = empty(), tasks_ = empty(), resources_ = empty(), tokens_ = empty();
  static Text empty() { return std::make_shared<const std::string>(); }
};

}  // namespace csl::runtime
