#pragma once
// Where external signals come from (docs/SEMANTICS.md section 10, docs/ENGINE.md
// "Signals"): the signals folder (signal_folder.h), the server and anything that runs on
// another thread (signal_queue.h), the simulated fleet (sim_plugin), and the DDS reader of
// rt/csl/signal (dds/signal_reader.h). The engine polls every source at the start of each
// cycle, on its own thread, checks each update (signal_update_error), applies it and
// journals it with its source.
#include <map>
#include <string>
#include <vector>

#include "runtime/core/signals.h"

namespace csl::runtime {

class SignalSource {
 public:
  virtual ~SignalSource() = default;
  // The source's name: what the journal's signals.source column starts with ("folder",
  // "server", "fleet", "dds"); the updates' `source` is this name or "NAME:detail".
  [[nodiscard]] virtual std::string name() const = 0;
  // Called once before the first cycle of a run that continues a journal, with the key
  // of the last update of each signal this source delivered (name -> key), so that it
  // does not deliver them again. Sources without keys ignore it.
  virtual void resume(const std::map<std::string, std::string>& last_keys) { (void)last_keys; }
  // The updates since the last call, in order.
  virtual std::vector<SignalUpdate> poll(double now) = 0;
};

}  // namespace csl::runtime
