#pragma once
// Words for the moves of a witness ("a task of mission 1 is done; T1 fires").
#include <string>
#include <vector>

#include "analysis/model.h"
#include "analysis/semantics.h"
#include "ir/net.h"

namespace csl::analysis {

std::string describe(const ir::Net& net, const Component& component, const Move& move);
// Moves joined by "; ", at most `limit` of them (then "... (N more)"); "nothing" if empty.
std::string describe(const ir::Net& net, const Component& component, const std::vector<Move>& moves,
                     std::size_t limit = 24);

}  // namespace csl::analysis
