#include "analysis/structural.h"

namespace csl::analysis {
namespace {

constexpr unsigned status_bit(ir::TaskStatus s) {
  return 1U << static_cast<unsigned>(status_index(s));
}
constexpr unsigned kOpen = status_bit(ir::TaskStatus::Todo) | status_bit(ir::TaskStatus::Assigned);

unsigned close(unsigned mask, bool track, bool allow_cancel) {
  if ((mask & kOpen) == 0) return mask;
  mask |= kOpen;
  if (!track) mask |= status_bit(ir::TaskStatus::Done);
  if (allow_cancel) mask |= status_bit(ir::TaskStatus::Cancelled);
  return mask;
}

bool may_hold(const ModelArc& arc, unsigned mask) {
  return arc.timer || (mask & status_bit(arc.status)) != 0;
}

}  // namespace

StructuralResult structural(const Component& comp, bool allow_cancel) {
  StructuralResult r;
  r.statuses.assign(comp.missions.size(), 0);
  r.may_fire.assign(comp.transitions.size(), 0);
  r.arc_may_hold.assign(comp.arcs.size(), 0);
  for (std::size_t m = 0; m < comp.missions.size(); ++m) {
    unsigned mask = 0;
    for (int s = 0; s < kStatusCount; ++s) {
      if (comp.initial[m * kStatusCount + static_cast<std::size_t>(s)] != 0) mask |= 1U << static_cast<unsigned>(s);
    }
    r.statuses[m] = close(mask, comp.missions[m].track, allow_cancel);
  }
  std::vector<int> work;
  std::vector<char> queued(comp.transitions.size(), 1);
  for (std::size_t t = comp.transitions.size(); t > 0; --t) work.push_back(static_cast<int>(t - 1));
  while (!work.empty()) {
    const auto t = static_cast<std::size_t>(work.back());
    work.pop_back();
    queued[t] = 0;
    const ModelTransition& tr = comp.transitions[t];
    if (r.may_fire[t] || tr.input_arcs.empty()) continue;
    bool all = true;
    for (int a : tr.input_arcs) {
      const ModelArc& arc = comp.arcs[static_cast<std::size_t>(a)];
      all = all && may_hold(arc, r.statuses[static_cast<std::size_t>(arc.mission)]);
    }
    if (!all) continue;
    r.may_fire[t] = 1;
    for (int m : tr.output_missions) {
      const auto mi = static_cast<std::size_t>(m);
      unsigned next = close(r.statuses[mi] | status_bit(ir::TaskStatus::Todo), comp.missions[mi].track, allow_cancel);
      if (next == r.statuses[mi]) continue;
      r.statuses[mi] = next;
      for (int a : comp.missions[mi].input_arcs) {
        const auto wt = static_cast<std::size_t>(comp.arcs[static_cast<std::size_t>(a)].transition);
        if (!queued[wt] && !r.may_fire[wt]) {
          queued[wt] = 1;
          work.push_back(static_cast<int>(wt));
        }
      }
    }
  }
  for (std::size_t a = 0; a < comp.arcs.size(); ++a) {
    const ModelArc& arc = comp.arcs[a];
    r.arc_may_hold[a] = may_hold(arc, r.statuses[static_cast<std::size_t>(arc.mission)]) ? 1 : 0;
  }
  return r;
}

}  // namespace csl::analysis
