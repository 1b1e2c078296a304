#pragma once
// The structural over-approximation of one component: a fixpoint over "which statuses
// may a tokened task of this mission have", ignoring token removal and counts. Linear
// in the size of the component, and sound for every "can never" claim: a transition it
// says cannot fire never fires, a mission it says never holds a token never does.
#include <vector>

#include "analysis/model.h"

namespace csl::analysis {

struct StructuralResult {
  std::vector<unsigned> statuses;  // per mission: bit s set = a tokened task may have status s
  std::vector<char> may_fire;      // per transition
  std::vector<char> arc_may_hold;  // per arc
  [[nodiscard]] bool may_token(int mission) const { return statuses[static_cast<std::size_t>(mission)] != 0; }
};

// allow_cancel: the environment may also cancel tasks (what RPL can do).
StructuralResult structural(const Component& component, bool allow_cancel);

}  // namespace csl::analysis
