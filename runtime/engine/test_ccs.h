#pragma once
// TestCcs: a CcsPort driven by a script (test_ccs_script.h) instead of a fleet, so that
// the engine can be run and tested on its own. It keeps a view of the tasks from what
// the engine publishes and, at each collect(), reports the scripted events due in the
// cycle just published and what its rules decide.
//
// It is restart-safe without any saved state: a scripted event is due in the one cycle
// k with (k-1) x period < T <= k x period (k from the Task_State's send_time), and the
// rules depend only on the published task records and the time, so an engine restarted
// at cycle k (which publishes every task first) gets the same reports as one that never
// stopped.
#include <map>
#include <string>
#include <vector>

#include "runtime/engine/ccs_port.h"
#include "runtime/engine/test_ccs_script.h"

namespace csl::runtime {

class TestCcs final : public CcsPort {
 public:
  TestCcs(TestCcsScript script, double period);

  void publish(const ir::TaskState& changed) override;
  CcsReport collect() override;

 private:
  void apply_update(const ir::TaskRecord& record, std::vector<ir::TaskRecord>& updates);
  [[nodiscard]] ir::ResourceState resources() const;
  [[nodiscard]] std::vector<const ir::TaskRecord*> tasks_in_order() const;

  TestCcsScript script_;
  double period_;
  double now_ = 0;
  bool published_ = false;
  bool reported_resources_ = false;
  std::map<std::string, ir::TaskRecord> view_;
};

}  // namespace csl::runtime
