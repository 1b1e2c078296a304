#include "analysis/model.h"

#include <numeric>
#include <variant>

#include "runtime/core/csl_state.h"

namespace csl::analysis {
namespace {

bool live_primitive(const ir::Net& net, ir::MissionId m) {
  const ir::MissionNode& node = net.mission(m);
  return node.alive && node.is_primitive();
}

// Union-find over missions (slots 0..M-1) and transitions (M + slot).
class Partition {
 public:
  explicit Partition(std::size_t n) : parent_(n) { std::iota(parent_.begin(), parent_.end(), 0); }
  std::size_t find(std::size_t x) {
    while (parent_[x] != x) {
      parent_[x] = parent_[parent_[x]];
      x = parent_[x];
    }
    return x;
  }
  void join(std::size_t a, std::size_t b) { parent_[find(a)] = find(b); }

 private:
  std::vector<std::size_t> parent_;
};

}  // namespace

Marking marking_of(const runtime::CslState& state) {
  const ir::Net& net = state.net();
  Marking marking;
  marking.counts.resize(net.mission_count());
  for (std::size_t i = 0; i < net.mission_count(); ++i) {
    ir::MissionId m(static_cast<std::int32_t>(i));
    if (!live_primitive(net, m)) continue;
    const runtime::MissionTokens& tokens = state.tokens(m);
    for (int s = 0; s < kStatusCount; ++s) {
      marking.counts[i][s] = static_cast<std::uint32_t>(tokens.count(static_cast<ir::TaskStatus>(s)));
    }
  }
  return marking;
}

Marking marking_of(const ir::LoadedController& loaded) {
  Marking marking;
  marking.counts.resize(loaded.net.mission_count());
  for (const ir::InitialTask& task : loaded.tasks) {
    if (task.token && task.mission.valid()) {
      ++marking.counts[task.mission.slot()][status_index(ir::TaskStatus::Todo)];
    }
  }
  return marking;
}

ComponentMap component_map(const ir::Net& net) {
  const std::size_t nm = net.mission_count();
  const std::size_t nt = net.transition_count();
  Partition partition(nm + nt);
  for (std::size_t i = 0; i < net.input_arc_count(); ++i) {
    const ir::InputArcNode& arc = net.input_arc(ir::InputArcId(static_cast<std::int32_t>(i)));
    if (arc.alive) partition.join(arc.mission.slot(), nm + arc.transition.slot());
  }
  for (std::size_t i = 0; i < net.output_arc_count(); ++i) {
    const ir::OutputArcNode& arc = net.output_arc(ir::OutputArcId(static_cast<std::int32_t>(i)));
    if (arc.alive) partition.join(arc.mission.slot(), nm + arc.transition.slot());
  }
  ComponentMap map;
  map.mission.assign(nm, -1);
  map.transition.assign(nt, -1);
  std::vector<int> number(nm + nt, -1);
  auto assign = [&](std::size_t node) {
    std::size_t root = partition.find(node);
    if (number[root] < 0) number[root] = map.count++;
    return number[root];
  };
  for (std::size_t i = 0; i < nm; ++i) {
    if (live_primitive(net, ir::MissionId(static_cast<std::int32_t>(i)))) map.mission[i] = assign(i);
  }
  for (std::size_t i = 0; i < nt; ++i) {
    if (net.transition(ir::TransitionId(static_cast<std::int32_t>(i))).alive) {
      map.transition[i] = assign(nm + i);
    }
  }
  return map;
}

std::vector<Component> build_components(const ir::Net& net, const Marking& marking,
                                        const std::vector<ir::MissionId>& focus_missions,
                                        const std::vector<ir::TransitionId>& focus_transitions) {
  const ComponentMap map = component_map(net);
  // Which components to build, and their index in the output.
  std::vector<int> out_index(static_cast<std::size_t>(map.count), -1);
  const bool focused = !focus_missions.empty() || !focus_transitions.empty();
  int built = 0;
  if (focused) {
    auto want = [&](int c) {
      if (c >= 0 && out_index[static_cast<std::size_t>(c)] < 0) out_index[static_cast<std::size_t>(c)] = 0;
    };
    for (ir::MissionId m : focus_missions) {
      if (m.valid() && m.slot() < map.mission.size()) want(map.mission[m.slot()]);
    }
    for (ir::TransitionId t : focus_transitions) {
      if (t.valid() && t.slot() < map.transition.size()) want(map.transition[t.slot()]);
    }
    for (int& i : out_index) {
      if (i == 0) i = built++;
    }
  } else {
    for (int& i : out_index) i = built++;
  }
  std::vector<Component> components(static_cast<std::size_t>(built));
  std::vector<int> local_mission(map.mission.size(), -1);
  std::vector<int> local_transition(map.transition.size(), -1);

  for (std::size_t i = 0; i < map.mission.size(); ++i) {
    int c = map.mission[i];
    if (c < 0 || out_index[static_cast<std::size_t>(c)] < 0) continue;
    Component& comp = components[static_cast<std::size_t>(out_index[static_cast<std::size_t>(c)])];
    ir::MissionId m(static_cast<std::int32_t>(i));
    local_mission[i] = static_cast<int>(comp.missions.size());
    ModelMission mm;
    mm.id = m;
    mm.track = net.mission(m).primitive->behavior == ir::Behavior::Track;
    comp.missions.push_back(mm);
  }
  for (std::size_t i = 0; i < map.transition.size(); ++i) {
    int c = map.transition[i];
    if (c < 0 || out_index[static_cast<std::size_t>(c)] < 0) continue;
    Component& comp = components[static_cast<std::size_t>(out_index[static_cast<std::size_t>(c)])];
    ir::TransitionId t(static_cast<std::int32_t>(i));
    local_transition[i] = static_cast<int>(comp.transitions.size());
    ModelTransition mt;
    mt.id = t;
    const ir::TransitionNode& node = net.transition(t);
    for (ir::InputArcId a : node.input_arcs) {
      const ir::InputArcNode& arc = net.input_arc(a);
      if (!arc.alive) continue;
      ModelArc ma;
      ma.id = a;
      ma.mission = local_mission[arc.mission.slot()];
      ma.transition = local_transition[i];
      ma.action = arc.action;
      if (const auto* timer = std::get_if<ast::TimerCondition>(&arc.condition.test)) {
        ma.timer = true;
        ma.timer_seconds = timer->seconds;
        ma.timer_slot = comp.timer_count++;
      } else if (std::holds_alternative<ast::SignalCondition>(arc.condition.test)) {
        ma.timer = true;  // set by the environment at any moment (ModelArc::signal)
        ma.signal = true;
        ma.timer_slot = comp.timer_count++;
      } else {
        const auto& status = std::get<ast::StatusCondition>(arc.condition.test);
        ma.status = status.status;
        ma.scope = status.scope;
      }
      mt.input_arcs.push_back(static_cast<int>(comp.arcs.size()));
      comp.missions[static_cast<std::size_t>(ma.mission)].input_arcs.push_back(static_cast<int>(comp.arcs.size()));
      comp.arcs.push_back(ma);
    }
    for (ir::OutputArcId a : node.output_arcs) {
      const ir::OutputArcNode& arc = net.output_arc(a);
      if (!arc.alive) continue;
      int target = local_mission[arc.mission.slot()];
      mt.output_missions.push_back(target);
      mt.output_arcs.push_back(a);
      comp.missions[static_cast<std::size_t>(target)].output_from.push_back(local_transition[i]);
    }
    comp.transitions.push_back(std::move(mt));
  }
  for (Component& comp : components) {
    comp.initial.assign(comp.width(), 0);
    for (std::size_t i = 0; i < comp.missions.size(); ++i) {
      StatusCounts counts = marking.of(comp.missions[i].id);
      for (int s = 0; s < kStatusCount; ++s) comp.initial[i * kStatusCount + static_cast<std::size_t>(s)] = counts[static_cast<std::size_t>(s)];
    }
  }
  return components;
}

}  // namespace csl::analysis
