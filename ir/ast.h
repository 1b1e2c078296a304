#pragma once
// The document IR: what an MCL controller or an RPL program says, as both front ends
// produce it and both printers consume it. Ids and references are the strings of the
// source (ids are strings: docs/SEMANTICS.md section 1); resolving them is the job of
// the Net (ir/net.h) and the checker. Every node carries the location of its element,
// and every reference the location of the attribute or word that names it.
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "ir/vocabulary.h"
#include "support/source.h"

namespace csl::ast {

// The syntax a document was read from: XML (the paper's format) or the text syntax
// (docs/SYNTAX.md). The checker words its messages in it (ir/checker_messages.h).
enum class Syntax { Xml, Text };

// A name in the source with where it was written.
struct Ref {
  std::string text;
  Location location;
  friend bool operator==(const Ref& a, const Ref& b) { return a.text == b.text; }
};

struct Point {
  double lat = 0;
  double lon = 0;
  std::optional<double> alt;  // metres
  Location location;
};

// TRAVEL or TRACK with its points: one of the six primitives of Table I.
struct Primitive {
  ir::Behavior behavior = ir::Behavior::Travel;
  int dimension = 0;                  // 0, 1 or 2
  std::string reference = "INERTIAL";
  std::optional<double> radius;       // loiter radius, metres
  std::optional<double> width;        // sweep lane spacing, metres
  std::vector<Point> points;
  // `at signal NAME` (docs/SEMANTICS.md section 10): no points; each task of the mission
  // takes the signal's last point when it is created. Points and a signal exclude each other.
  std::optional<Ref> at_signal;
  Location location;
  [[nodiscard]] ir::PrimitiveKind kind() const { return ir::primitive_kind(behavior, dimension); }
};

struct StatusCondition {
  ir::TaskStatus status = ir::TaskStatus::Done;
  ir::Scope scope = ir::Scope::Task;
};
struct TimerCondition {
  double seconds = 0;
};
// A named external signal (docs/SEMANTICS.md section 10): holds while the signal is set.
struct SignalCondition {
  Ref name;
};
struct Condition {
  std::variant<StatusCondition, TimerCondition, SignalCondition> test;
  Location location;
};

struct Element;

// MISSION: a primitive (one TRAVEL/TRACK) or a composite (a scope of elements).
struct Mission {
  Ref mid;
  std::optional<std::string> name;
  std::optional<Primitive> primitive;  // set: primitive; empty: composite
  std::vector<Element> children;       // composite only: missions, transitions, arcs
  Location location;
  [[nodiscard]] bool is_primitive() const { return primitive.has_value(); }
};

struct Transition {
  Ref id;
  Location location;
};

// IARC: mission -> transition, with a condition and an action.
struct InputArc {
  Ref id;
  Ref mission;
  Ref transition;
  Condition condition;
  ir::RemoveAction action = ir::RemoveAction::One;
  bool action_written = false;  // an explicit ACTION element (canonical output writes it always)
  // ACTION clear: firing clears the arc's signal (signal conditions only; section 10).
  bool clear_signal = false;
  Location location;
};

// OARC: transition -> mission.
struct OutputArc {
  Ref id;
  Ref transition;
  Ref mission;
  Location location;
};

// TOKEN: creates task `task` in mission `mission` with a token.
struct Token {
  Ref mission;
  Ref task;
  Location location;
};

// TASK: creates task `task` in mission `mission` without a token.
struct Task {
  Ref mission;
  Ref task;
  Location location;
};

struct Element {
  std::variant<Mission, Transition, InputArc, OutputArc, Token, Task> node;
  [[nodiscard]] ir::ElementKind kind() const { return static_cast<ir::ElementKind>(node.index()); }
  [[nodiscard]] Location location() const;
  // The id the element declares (mid, id) or, for TOKEN/TASK, its task id.
  [[nodiscard]] const Ref& id() const;
};

// <MCL>: a controller.
struct MclDocument {
  std::vector<Element> elements;
  Location location;
  Syntax syntax = Syntax::Xml;
};

// RPL commands. ADD carries the element to add; UPDATE the replacement element.
struct AddCommand {
  std::optional<Ref> parent;  // composite mission to add into; empty = top level
  Element element;
  Location location;
};
struct DeleteCommand {
  Ref target;
  std::optional<ir::ElementKind> kind;  // picks the id space when an id is in both
  Location location;
};
struct UpdateCommand {
  Ref target;
  std::variant<Mission, InputArc> replacement;  // a primitive MISSION or an IARC
  Location location;
};
struct Command {
  std::variant<AddCommand, DeleteCommand, UpdateCommand> action;
  [[nodiscard]] Location location() const;
};

// <RPL>: a patch program.
struct RplProgram {
  std::vector<Command> commands;
  Location location;
  Syntax syntax = Syntax::Xml;
};

struct Document {
  std::variant<MclDocument, RplProgram> body;
  [[nodiscard]] bool is_mcl() const { return body.index() == 0; }
  [[nodiscard]] Location location() const {
    return std::visit([](const auto& b) { return b.location; }, body);
  }
};

}  // namespace csl::ast
