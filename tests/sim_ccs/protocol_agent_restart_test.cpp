// A vehicle process that restarts within its peers' timeout (docs/CCS.md, "Network and
// membership"): its new agent starts alone, with nothing of what its former self said,
// and adopts the epoch the others still hold, which names it. What its former self said
// in that epoch (a greedy bid, a start state, a proposal) is still held by some peers,
// and what the new agent says there differs (it starts from another pose): so the
// restarted agent starts the next epoch, and the fleet allocates again from there.
#include <gtest/gtest.h>

#include <set>
#include <string>
#include <vector>

#include "instances.h"
#include "sim/ccs/protocol_agent.h"
#include "view_fleet.h"

namespace csl::ccs {
namespace {

using testing::Driver;
using testing::FleetSetup;
using testing::ViewFleet;

class ProtocolAgentRestart : public ::testing::TestWithParam<Driver> {};

TEST_P(ProtocolAgentRestart, AGreedyBidderRestartedMidStageMakesTheFleetAllocateAgainNotDisagree) {
  // a, b and c on the x axis (0, 5 and 10 km); t000 200 m from b, t001 3 km north of a,
  // t002 3 km north of c. Stage 0: b's bid (t000, 10 s) is the least. It reaches c, which
  // decides (t000, b), but not a; then b's process dies and restarts 20 km east (its new
  // agent hears a, not c). In the epoch it adopts, its new bid (t002, over 500 s) loses
  // to a's or c's, and a, which hears it, agrees on that: a stage decided two ways. With
  // the restarted agent starting the next epoch instead, every agent allocates again.
  TaskBook book;
  book["t000"] = testing::visit(5200, 0);
  book["t001"] = testing::visit(4000, 500);
  book["t002"] = testing::visit(10000, 3000);
  const std::vector<std::string> open = {"t000", "t001", "t002"};
  ViewFleet fleet(FleetSetup{AllocatorKind::Greedy, GetParam()}, book, 1);
  const auto at = [](const std::string& id, double x) {
    return Agent{id, sim::Pose{sim::Vec2(x, 0), 0}, 20, 100};
  };
  fleet.start({at("a", 0), at("b", 5000), at("c", 10000)}, open);
  const int r0 = fleet.round();  // stage 0's bids are sent in this round
  fleet.lost = [r0](const std::string& from, const std::string& to, int round) {
    if (from == "b" && to == "a" && round == r0) return true;  // b's bid reaches c only
    if (from == "c" && round > r0 && round <= r0 + 2) return true;  // c's decision, late
    return from == "b" && to == "c" && round > r0 && round <= r0 + 6;  // and the new b's
  };
  fleet.run_round();
  fleet.fail("b");
  fleet.join(at("b", 20000), open);  // the restarted process, elsewhere
  // Before the fix: all agreed on t002 twice (c, then c again, from a bid of c's made
  // after its own decision of stage 0) and never on t000.
  const int rounds = fleet.run_until_allocated(open, 60);
  ASSERT_GE(rounds, 0) << "no agreement on every task once:\n" << fleet.describe();
}

TEST_P(ProtocolAgentRestart, AProposerRestartedAfterProposingIsPlannedFromWhereItIsNow) {
  // Plan consensus, the same vehicles and tasks: every member proposes with b's start
  // state 200 m from t000, then b's process dies and restarts 20 km east, and hears the
  // proposals relayed (its former self's too, so it would not propose again). Deciding
  // them would plan the new b from where the old one was (t000 done in 10 s); in the
  // next epoch, which it starts, every plan of b starts where it is now (here: none).
  TaskBook book;
  book["t000"] = testing::visit(5200, 0);
  book["t001"] = testing::visit(4000, 500);
  book["t002"] = testing::visit(10000, 3000);
  const std::vector<std::string> open = {"t000", "t001", "t002"};
  ViewFleet fleet(FleetSetup{AllocatorKind::Improved, GetParam()}, book, 1);
  const auto at = [](const std::string& id, double x) {
    return Agent{id, sim::Pose{sim::Vec2(x, 0), 0}, 20, 100};
  };
  fleet.start({at("a", 0), at("b", 5000), at("c", 10000)}, open);
  fleet.run_round();  // the start states
  fleet.run_round();  // the proposals
  fleet.fail("b");
  const Agent restarted = at("b", 20000);
  fleet.join(restarted, open);
  ASSERT_GE(fleet.run_until_allocated(open, 60), 0) << fleet.describe();
  for (const Claim& c : fleet.claims()) {
    if (c.agent != "b") continue;
    const double least = (book.at(c.task).points.front() - restarted.pose.position).norm() / 20;
    EXPECT_GE(c.bid, least) << c.task << " planned from b's former pose:\n" << fleet.describe();
  }
}

INSTANTIATE_TEST_SUITE_P(Drivers, ProtocolAgentRestart,
                         ::testing::Values(Driver::EveryRound, Driver::OnChange),
                         [](const ::testing::TestParamInfo<Driver>& param) {
                           return testing::name(param.param);
                         });

}  // namespace
}  // namespace csl::ccs
