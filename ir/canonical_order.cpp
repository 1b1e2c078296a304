#include "ir/canonical_order.h"

#include <algorithm>

namespace csl::ast {

int canonical_rank(ir::ElementKind kind) {
  switch (kind) {
    case ir::ElementKind::Transition: return 0;
    case ir::ElementKind::InputArc: return 1;
    case ir::ElementKind::OutputArc: return 2;
    case ir::ElementKind::Mission: return 3;
    case ir::ElementKind::Token: return 4;
    case ir::ElementKind::Task: return 5;
  }
  return 6;
}

std::vector<const Element*> canonical_order(const std::vector<Element>& elements) {
  std::vector<const Element*> ordered;
  ordered.reserve(elements.size());
  for (const Element& element : elements) ordered.push_back(&element);
  std::stable_sort(ordered.begin(), ordered.end(), [](const Element* a, const Element* b) {
    return canonical_rank(a->kind()) < canonical_rank(b->kind());
  });
  return ordered;
}

}  // namespace csl::ast
