#include "ir/vocabulary.h"

namespace csl::ir {

std::string_view to_string(TaskStatus s) {
  switch (s) {
    case TaskStatus::Todo: return "todo";
    case TaskStatus::Assigned: return "assigned";
    case TaskStatus::Done: return "done";
    case TaskStatus::Cancelled: return "cancelled";
  }
  return "todo";
}

std::string_view to_string(Scope s) {
  switch (s) {
    case Scope::Task: return "task";
    case Scope::Mission: return "mission";
  }
  return "task";
}

std::string_view to_string(RemoveAction a) {
  switch (a) {
    case RemoveAction::One: return "one";
    case RemoveAction::All: return "all";
  }
  return "one";
}

std::string_view to_string(Behavior b) {
  switch (b) {
    case Behavior::Travel: return "TRAVEL";
    case Behavior::Track: return "TRACK";
  }
  return "TRAVEL";
}

std::string_view to_string(PrimitiveKind k) {
  switch (k) {
    case PrimitiveKind::VisitPoint: return "visit point";
    case PrimitiveKind::VisitLine: return "visit line";
    case PrimitiveKind::SweepArea: return "sweep area";
    case PrimitiveKind::LoiterPoint: return "loiter point";
    case PrimitiveKind::PatrolLine: return "patrol line";
    case PrimitiveKind::PatrolArea: return "patrol area";
  }
  return "visit point";
}

std::string_view to_string(ElementKind k) {
  switch (k) {
    case ElementKind::Mission: return "MISSION";
    case ElementKind::Transition: return "TRANSITION";
    case ElementKind::InputArc: return "IARC";
    case ElementKind::OutputArc: return "OARC";
    case ElementKind::Token: return "TOKEN";
    case ElementKind::Task: return "TASK";
  }
  return "MISSION";
}

std::optional<TaskStatus> parse_task_status(std::string_view s) {
  if (s == "todo") return TaskStatus::Todo;
  if (s == "assigned") return TaskStatus::Assigned;
  if (s == "done") return TaskStatus::Done;
  if (s == "cancelled") return TaskStatus::Cancelled;
  return std::nullopt;
}

std::optional<Scope> parse_scope(std::string_view s) {
  if (s == "task") return Scope::Task;
  if (s == "mission") return Scope::Mission;
  return std::nullopt;
}

std::optional<RemoveAction> parse_remove_action(std::string_view s) {
  if (s == "one") return RemoveAction::One;
  if (s == "all") return RemoveAction::All;
  return std::nullopt;
}

std::optional<ElementKind> parse_element_kind(std::string_view s) {
  if (s == "MISSION") return ElementKind::Mission;
  if (s == "TRANSITION") return ElementKind::Transition;
  if (s == "IARC") return ElementKind::InputArc;
  if (s == "OARC") return ElementKind::OutputArc;
  if (s == "TOKEN") return ElementKind::Token;
  if (s == "TASK") return ElementKind::Task;
  return std::nullopt;
}

bool is_terminal(TaskStatus s) { return s == TaskStatus::Done || s == TaskStatus::Cancelled; }

PrimitiveKind primitive_kind(Behavior b, int dimension) {
  static constexpr PrimitiveKind travel[] = {PrimitiveKind::VisitPoint, PrimitiveKind::VisitLine,
                                             PrimitiveKind::SweepArea};
  static constexpr PrimitiveKind track[] = {PrimitiveKind::LoiterPoint, PrimitiveKind::PatrolLine,
                                            PrimitiveKind::PatrolArea};
  int d = dimension < 0 ? 0 : (dimension > 2 ? 2 : dimension);
  return b == Behavior::Travel ? travel[d] : track[d];
}

int min_points(int dimension) { return dimension + 1; }

}  // namespace csl::ir
