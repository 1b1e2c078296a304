#pragma once
// The abstract model of a controller (docs/ANALYSIS.md, "The model"). A controller is cut
// into connected components (missions and transitions joined by arcs): tokens never flow
// between components, so each is analysed alone. In a component, a marking holds, per
// primitive mission, the number of tokened tasks in each status (todo, assigned, done,
// cancelled) and, per timer or signal arc, one bit "elapsed" / "set". Task identities, ages, agents and
// time are abstracted away; tokenless tasks are ignored (conditions never look at them).
#include <array>
#include <cstdint>
#include <vector>

#include "ir/checker.h"
#include "ir/ids.h"
#include "ir/net.h"
#include "ir/vocabulary.h"

namespace csl::runtime {
class CslState;
}

namespace csl::analysis {

// Per-status token counts: index = ir::TaskStatus.
using StatusCounts = std::array<std::uint32_t, 4>;

// The tokened tasks of every mission, indexed by MissionId slot (missing = none).
struct Marking {
  std::vector<StatusCounts> counts;
  [[nodiscard]] StatusCounts of(ir::MissionId m) const {
    return m.slot() < counts.size() ? counts[m.slot()] : StatusCounts{};
  }
};

Marking marking_of(const runtime::CslState& state);
// A freshly loaded controller: every TOKEN is a todo task.
Marking marking_of(const ir::LoadedController& loaded);

inline constexpr int kStatusCount = 4;
inline constexpr int status_index(ir::TaskStatus s) { return static_cast<int>(s); }

// An input arc of a component (local indices).
struct ModelArc {
  ir::InputArcId id;
  int mission = 0;
  int transition = 0;
  bool timer = false;
  double timer_seconds = 0;
  ir::TaskStatus status = ir::TaskStatus::Done;  // status conditions
  ir::Scope scope = ir::Scope::Task;
  ir::RemoveAction action = ir::RemoveAction::One;
  int timer_slot = -1;  // index of its bit in the marking (timer arcs)
  // A signal condition (docs/SEMANTICS.md section 10) is modelled as a timer arc: its bit
  // may be set by the environment at any moment and is reset when the transition fires
  // (timer = true as well). No "can never" claim then rests on a signal never being set.
  bool signal = false;
};

struct ModelMission {
  ir::MissionId id;
  bool track = false;            // TRACK tasks never become done
  std::vector<int> input_arcs;   // arcs leaving this mission (local arc indices)
  std::vector<int> output_from;  // transitions with an output arc to it
};

struct ModelTransition {
  ir::TransitionId id;
  std::vector<int> input_arcs;       // added order
  std::vector<int> output_missions;  // one entry per output arc, added order
  std::vector<ir::OutputArcId> output_arcs;
};

// One connected component. A marking of it is a vector of 4 counters per mission
// (mission i at 4*i + status) followed by one bit per timer arc.
struct Component {
  std::vector<ModelMission> missions;
  std::vector<ModelTransition> transitions;
  std::vector<ModelArc> arcs;
  int timer_count = 0;
  std::vector<std::uint32_t> initial;  // exact initial marking
  [[nodiscard]] std::size_t width() const { return missions.size() * kStatusCount + timer_count; }
};

// The components of the live controller, in order of their first mission or transition.
// focus_missions / focus_transitions: when not both empty, only the components that
// contain one of them are built.
std::vector<Component> build_components(const ir::Net& net, const Marking& marking,
                                        const std::vector<ir::MissionId>& focus_missions = {},
                                        const std::vector<ir::TransitionId>& focus_transitions = {});

// Component index of every live mission and transition (-1 for dead or composite).
struct ComponentMap {
  std::vector<int> mission;
  std::vector<int> transition;
  int count = 0;
};
ComponentMap component_map(const ir::Net& net);

}  // namespace csl::analysis
