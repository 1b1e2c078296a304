#pragma once
// The enumerations of CSL (docs/SEMANTICS.md section 1) and their spellings.
// The XML attribute values and the text syntax keywords are the same words, so both
// front ends and both printers use these tables.
#include <optional>
#include <string_view>

namespace csl::ir {

enum class TaskStatus { Todo, Assigned, Done, Cancelled };
enum class Scope { Task, Mission };
enum class RemoveAction { One, All };
enum class Behavior { Travel, Track };
// The six primitives of the paper's Table I, as (behavior, dimension).
enum class PrimitiveKind { VisitPoint, VisitLine, SweepArea, LoiterPoint, PatrolLine, PatrolArea };
// The kinds an RPL DELETE_ACTION may name; also the kinds of MCL elements.
enum class ElementKind { Mission, Transition, InputArc, OutputArc, Token, Task };

std::string_view to_string(TaskStatus s);   // "todo" "assigned" "done" "cancelled"
std::string_view to_string(Scope s);        // "task" "mission"
std::string_view to_string(RemoveAction a); // "one" "all"
std::string_view to_string(Behavior b);     // "TRAVEL" "TRACK"
std::string_view to_string(PrimitiveKind k);// "visit point" ... "patrol area"
std::string_view to_string(ElementKind k);  // "MISSION" "TRANSITION" "IARC" "OARC" "TOKEN" "TASK"

std::optional<TaskStatus> parse_task_status(std::string_view s);
std::optional<Scope> parse_scope(std::string_view s);
std::optional<RemoveAction> parse_remove_action(std::string_view s);
std::optional<ElementKind> parse_element_kind(std::string_view s);

[[nodiscard]] bool is_terminal(TaskStatus s);
PrimitiveKind primitive_kind(Behavior b, int dimension);
// Minimum number of POINTs for a dimension: 1, 2, 3; a 0-D primitive has exactly 1.
int min_points(int dimension);

}  // namespace csl::ir
