// The centralised CCS: the Ccs facade, fed the whole open Task_State each time it changes.
#include <fmt/format.h>

#include "sim/ccs/ccs.h"
#include "sim/runner/allocator.h"

namespace csl::sim_runner {
namespace {

class CentralisedAllocator final : public Allocator {
 public:
  CentralisedAllocator(const sim::LocalFrame& frame, ccs::CcsOptions options)
      : ccs_(frame, nullptr, options),
        improved_(options.allocator == ccs::AllocatorKind::Improved) {}

  void set_tasks(const OpenTasks& open) override {
    ccs_.publish(open);  // it replaces what it knew: always the whole open state
  }
  void heartbeat(double now, const VehicleStatus& s) override {
    ccs_.heartbeat(now, ccs::AgentStatus{s.id, s.pose, s.speed, s.turn_radius, s.flying});
  }
  void task_done(const std::string& task, double now) override { ccs_.task_done(task, now); }
  void step(double now) override {
    ccs_.step(now);
    if (ccs_.last_step_replaced()) ++replans_;
  }
  [[nodiscard]] std::vector<std::string> plan(const std::string& vehicle) const override {
    std::vector<std::string> ids;
    for (const ccs::PlannedStep& s : ccs_.plan(vehicle)) ids.push_back(s.task);
    return ids;
  }
  [[nodiscard]] std::vector<ir::TaskRecord> take_task_updates() override {
    return ccs_.take_task_updates();
  }
  [[nodiscard]] std::string describe() const override {
    return fmt::format("centralised multi-step greedy{} with hysteresis; {} re-plans replaced "
                       "the incumbent", improved_ ? " + local search (improved)" : "", replans_);
  }

 private:
  ccs::Ccs ccs_;
  bool improved_ = false;
  int replans_ = 0;
};

}  // namespace

std::unique_ptr<Allocator> make_centralised_allocator(const sim::LocalFrame& frame,
                                                      ccs::CcsOptions options) {
  return std::make_unique<CentralisedAllocator>(frame, options);
}

}  // namespace csl::sim_runner
