#pragma once
// The engine's output documents in --out, each canonical XML written atomically
// (atomic_file.h): controller.xml (the running controller, as MCL), tasks.xml
// (Task_State), resources.xml (Resource_State), tokens.xml (Token_State).
// refresh() renders the documents whose inputs changed in the cycle and rewrites a file
// only when its text differs from what it holds. Each text is kept immutable behind a
// shared_ptr, so the operator server's snapshot shares it instead of copying it.
#include <memory>
#include <string>

#include "runtime/core/csl_state.h"
#include "runtime/engine/atomic_file.h"

namespace csl::runtime {

struct OutputChanges {
  bool state = false;      // the controller, tasks or tokens may have changed
  bool resources = false;  // a Resource_State came in
};

class OutputWriter {
 public:
  OutputWriter(std::string dir, FileWriter& writer) : dir_(std::move(dir)), writer_(writer) {}

  // Writes the changed documents; `now` is the cycle time (the Task_State's send_time).
  // On failure returns false with `error`; the files keep their previous content.
  bool refresh(const CslState& state, double now, OutputChanges changes, std::string& error);
  // Renders and writes all four (after start-up or recovery, and at the end of a run).
  bool write_all(const CslState& state, double now, std::string& error) {
    return refresh(state, now, {true, true}, error);
  }

  [[nodiscard]] std::string path_of(const char* name) const;
  // What each file holds now (never null; a text that changes is a new string, the old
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
  Text controller_ = empty(), tasks_ = empty(), resources_ = empty(), tokens_ = empty();
  static Text empty() { return std::make_shared<const std::string>(); }
};

}  // namespace csl::runtime
