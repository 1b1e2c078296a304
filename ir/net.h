#pragma once
// The Net: a resolved controller. Missions (primitive or composite, with parent links
// and ordered children), transitions, input arcs and output arcs live in one store per
// kind, named by typed ids (ir/ids.h). Deleting an entity leaves a tombstone (alive =
// false) so ids are never reused and history (tasks of deleted missions) keeps pointing
// at something. Missions, transitions and arcs share one element id space: one symbol
// table maps each live element id string to its entity.
//
// Lists kept in added order (round robin and the creation order of tasks depend on it):
// all transitions (their TransitionId order), each transition's input and output arcs,
// each mission's attached arcs, each scope's members. Lists are never shrunk on delete;
// readers skip dead entries (is_alive).
//
// The Net checks nothing beyond its own invariants: ir/checker.h validates documents
// before they are added. Runtime timer fields (since, last_fired) are kept here because
// they belong to the arc/transition; only csl::runtime changes them.
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "ir/ast.h"
#include "ir/ids.h"
#include "ir/net_limits.h"
#include "ir/vocabulary.h"
#include "support/source.h"

namespace csl::ir {

// The members of a scope (the root, or a composite mission), each list in added order.
struct ScopeMembers {
  std::vector<TransitionId> transitions;
  std::vector<InputArcId> input_arcs;
  std::vector<OutputArcId> output_arcs;
  std::vector<MissionId> missions;  // the ordered children
};

// MISSION. Primitive when `primitive` is set; otherwise a composite scope.
struct MissionNode {
  std::string id;
  std::optional<std::string> name;
  MissionId parent;  // none: top level
  std::optional<ast::Primitive> primitive;
  ScopeMembers scope;                   // composite only
  std::vector<InputArcId> input_arcs;   // arcs mission -> transition (primitive only)
  std::vector<OutputArcId> output_arcs; // arcs transition -> mission (primitive only)
  Location location;
  std::uint64_t added_seq = 0;
  bool alive = true;
  [[nodiscard]] bool is_primitive() const { return primitive.has_value(); }
};

struct TransitionNode {
  std::string id;
  MissionId scope;                      // the composite it was declared in; none: top level
  std::vector<InputArcId> input_arcs;   // in added order
  std::vector<OutputArcId> output_arcs; // in added order
  std::optional<double> last_fired;     // runtime: time of its last firing
  Location location;
  std::uint64_t added_seq = 0;
  bool alive = true;
};

struct InputArcNode {
  std::string id;
  MissionId mission;
  TransitionId transition;
  MissionId scope;
  ast::Condition condition;
  RemoveAction action = RemoveAction::One;
  bool action_written = false;
  bool clear_signal = false;  // ACTION clear (docs/SEMANTICS.md section 10)
  double since = 0;  // runtime: time the arc was added or last updated (timer reference)
  Location location;
  std::uint64_t added_seq = 0;
  bool alive = true;
};

struct OutputArcNode {
  std::string id;
  TransitionId transition;
  MissionId mission;
  MissionId scope;
  Location location;
  std::uint64_t added_seq = 0;
  bool alive = true;
};

// What an element id names. kind is Mission, Transition, InputArc or OutputArc.
struct ElementRef {
  ElementKind kind = ElementKind::Mission;
  std::int32_t index = -1;
  [[nodiscard]] MissionId mission() const { return MissionId(index); }
  [[nodiscard]] TransitionId transition() const { return TransitionId(index); }
  [[nodiscard]] InputArcId input_arc() const { return InputArcId(index); }
  [[nodiscard]] OutputArcId output_arc() const { return OutputArcId(index); }
  friend bool operator==(const ElementRef&, const ElementRef&) = default;
};

// Everything one remove() took away, in the order it was removed (undo: revive()).
struct Removed {
  std::vector<MissionId> missions;
  std::vector<TransitionId> transitions;
  std::vector<InputArcId> input_arcs;
  std::vector<OutputArcId> output_arcs;
};

class Net {
 public:
  // How deep this controller's missions may nest (ir/net_limits.h): the checks of every
  // batch added to it (add_elements, RPL patches) refuse a deeper mission.
  [[nodiscard]] std::size_t max_depth() const { return max_depth_; }
  void set_max_depth(std::size_t depth) { max_depth_ = depth; }

  // --- adding (the caller has checked ids are free and references valid) ---
  // parent: a live composite mission or none (top level). primitive empty: composite.
  MissionId add_mission(MissionId parent, std::string id, std::optional<std::string> name,
                        std::optional<ast::Primitive> primitive, Location location);
  TransitionId add_transition(MissionId scope, std::string id, Location location);
  // mission: a live primitive; transition: live.
  InputArcId add_input_arc(MissionId scope, std::string id, MissionId mission,
                           TransitionId transition, ast::Condition condition,
                           RemoveAction action, bool action_written, Location location,
                           double since = 0, bool clear_signal = false);
  OutputArcId add_output_arc(MissionId scope, std::string id, TransitionId transition,
                             MissionId mission, Location location);
  // Room for that many more of each kind, ahead of a large batch of adds (growth stays
  // geometric, so repeated small batches do not reallocate each time).
  void reserve(std::size_t missions, std::size_t transitions, std::size_t input_arcs,
               std::size_t output_arcs);
  // Undoes the most recent add of that kind (which must be the latest add overall among
  // entities sharing its lists): used to roll back a failed patch.
  void unadd_last(ElementKind kind);

  // --- removing ---
  // Removes an element and what depends on it: a mission with its subtree (missions,
  // transitions and arcs declared inside) and every arc attached to a removed mission or
  // transition; a transition with its arcs; an arc alone.
  Removed remove(ElementRef element);
  // Brings back exactly what remove() took away.
  void revive(const Removed& removed);

  // --- replacing (return the old value, for undo) ---
  ast::Primitive replace_primitive(MissionId mission, ast::Primitive primitive);
  struct ArcRule {
    ast::Condition condition;
    RemoveAction action = RemoveAction::One;
    bool action_written = false;
    double since = 0;
    bool clear_signal = false;
  };
  ArcRule replace_arc_condition(InputArcId arc, ArcRule rule);
  std::optional<std::string> rename_mission(MissionId mission, std::optional<std::string> name);

  // --- lookups ---
  [[nodiscard]] std::optional<ElementRef> find(std::string_view id) const;
  [[nodiscard]] MissionId find_mission(std::string_view id) const;       // none if not a live mission
  [[nodiscard]] TransitionId find_transition(std::string_view id) const;
  [[nodiscard]] InputArcId find_input_arc(std::string_view id) const;
  [[nodiscard]] OutputArcId find_output_arc(std::string_view id) const;

  [[nodiscard]] const MissionNode& mission(MissionId id) const { return missions_[id.slot()]; }
  [[nodiscard]] const TransitionNode& transition(TransitionId id) const { return transitions_[id.slot()]; }
  [[nodiscard]] const InputArcNode& input_arc(InputArcId id) const { return input_arcs_[id.slot()]; }
  [[nodiscard]] const OutputArcNode& output_arc(OutputArcId id) const { return output_arcs_[id.slot()]; }
  // Runtime-only mutable access to the timer fields.
  void set_last_fired(TransitionId id, std::optional<double> time) { transitions_[id.slot()].last_fired = time; }
  void set_arc_since(InputArcId id, double time) { input_arcs_[id.slot()].since = time; }

  // Store sizes (including tombstones): ids run from 0 to size-1, in added order.
  [[nodiscard]] std::size_t mission_count() const { return missions_.size(); }
  [[nodiscard]] std::size_t transition_count() const { return transitions_.size(); }
  [[nodiscard]] std::size_t input_arc_count() const { return input_arcs_.size(); }
  [[nodiscard]] std::size_t output_arc_count() const { return output_arcs_.size(); }
  [[nodiscard]] const ScopeMembers& root() const { return root_; }
  [[nodiscard]] const ScopeMembers& scope(MissionId id) const { return id.valid() ? missions_[id.slot()].scope : root_; }
  [[nodiscard]] std::uint64_t next_seq() const { return next_seq_; }

  // Live element ids of a kind, sorted in natural order ("2" before "10"); for messages.
  [[nodiscard]] std::vector<std::string> ids_of(ElementKind kind) const;

 private:
  ScopeMembers& scope_of(MissionId id) { return id.valid() ? missions_[id.slot()].scope : root_; }
  void remove_mission_tree(MissionId id, Removed& out);
  void remove_transition(TransitionId id, Removed& out);
  void remove_input_arc(InputArcId id, Removed& out);
  void remove_output_arc(OutputArcId id, Removed& out);

  std::vector<MissionNode> missions_;
  std::vector<TransitionNode> transitions_;
  std::vector<InputArcNode> input_arcs_;
  std::vector<OutputArcNode> output_arcs_;
  ScopeMembers root_;
  struct StringHash {
    using is_transparent = void;
    std::size_t operator()(std::string_view s) const noexcept { return std::hash<std::string_view>{}(s); }
  };
  std::unordered_map<std::string, ElementRef, StringHash, std::equal_to<>> symbols_;
  std::uint64_t next_seq_ = 0;
  std::size_t max_depth_ = kDefaultMaxMissionDepth;
};

// The live controller as a document, in canonical order: at each scope transitions,
// input arcs, output arcs, then missions (recursively). No TOKEN/TASK (the runtime adds
// them). Every ACTION is written. `extra_capacity` top-level elements more are reserved
// for what the caller appends (the runtime's TOKEN/TASK elements), so that appending
// does not move the whole document.
ast::MclDocument to_document(const Net& net, std::size_t extra_capacity = 0);

// How deeply a mission nests: 1 at the top level, its parent's depth + 1 below (0 for
// none, the top-level scope). Walks the parents (at most net.max_depth() of them).
std::size_t mission_depth(const Net& net, MissionId mission);

// Natural order for ids: digit runs compare as numbers ("2" < "10"), the rest bytewise.
bool natural_less(std::string_view a, std::string_view b);

}  // namespace csl::ir
