#include "sim/ccs/problem.h"

#include <algorithm>

namespace csl::ccs {

Problem make_problem(std::vector<Agent> agents, std::vector<Task> tasks) {
  std::sort(agents.begin(), agents.end(),
            [](const Agent& a, const Agent& b) { return a.id < b.id; });
  std::sort(tasks.begin(), tasks.end(), [](const Task& a, const Task& b) { return a.id < b.id; });
  return Problem{std::move(agents), std::move(tasks)};
}

bool never_ends(ir::PrimitiveKind kind) {
  switch (kind) {
    case ir::PrimitiveKind::VisitPoint:
    case ir::PrimitiveKind::VisitLine:
    case ir::PrimitiveKind::SweepArea:
      return false;
    case ir::PrimitiveKind::LoiterPoint:
    case ir::PrimitiveKind::PatrolLine:
    case ir::PrimitiveKind::PatrolArea:
      return true;
  }
  return false;
}

}  // namespace csl::ccs
