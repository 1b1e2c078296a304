// Cross-check with spin: the exported Promela model of the paper's figures and of
// generated nets, searched exhaustively by spin, agrees with the native bounded search
// on dead transitions and on reachable deadlocks. Skips when spin or gcc is missing.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <random>

#include "analysis/codes.h"
#include "analysis/promela.h"
#include "tests/analysis/net_fixture.h"
#include "tests/common/temp_dir.h"

namespace csl::analysis {
namespace {

bool have(const char* tool) { return std::system(fmt::format("command -v {} >/dev/null 2>&1", tool).c_str()) == 0; }

// Runs spin + gcc + pan on a model in a fresh directory; nullopt if a step failed. The
// directory goes with the run: one that failed or did not complete prints the tools' logs.
std::optional<PanVerdict> run_spin(const std::string& model, const std::string& name) {
  const test::TempDir dir("csl-spin-" + name);
  dir.write("m.pml", model);
  const std::string cmd = fmt::format(
      "cd '{}' && timeout 20 spin -o3 -a m.pml > spin.txt 2>&1 && timeout 30 gcc -O0 -w -DSAFETY -o pan pan.c "
      "> gcc.txt 2>&1 && timeout 20 ./pan -m200000 -c0 -w18 > pan.txt 2>&1",
      dir.path().string());
  const int rc = std::system(cmd.c_str());
  std::optional<PanVerdict> verdict;
  if (rc == 0) verdict = parse_pan_output(dir.read("pan.txt"));
  if (!verdict || !verdict->complete) {
    for (const char* log : {"spin.txt", "gcc.txt", "pan.txt"}) {
      std::cerr << name << ": " << log << ":\n" << dir.read(log) << "\n";
    }
  }
  return verdict;
}

struct Native {
  std::vector<std::string> dead;
  bool deadlock = false;
  bool complete = false;
};

Native native(const runtime::CslState& state, std::uint32_t bound) {
  AnalysisOptions o;
  o.skip_exact = true;  // the bounded model, exactly what the Promela export encodes
  o.bound = bound;
  o.state_budget = 200000;
  AnalysisResult r = analyze(state, o);
  return {testing::ids(r, codes::kDeadTransition), !r.elements(codes::kDeadlock).empty(), r.structural == 0};
}

void expect_agreement(const std::string& body, const std::string& name) {
  runtime::CslState state = testing::state_from(body);
  PromelaOptions po;
  PromelaModel model = to_promela(state.net(), marking_of(state), po);
  Native n = native(state, po.bound);
  ASSERT_TRUE(n.complete) << name;
  std::optional<PanVerdict> v = run_spin(model.text, name);
  ASSERT_TRUE(v.has_value()) << name << ": spin, gcc or pan failed\n" << model.text;
  ASSERT_TRUE(v->complete) << name << ": spin's search did not complete";
  std::vector<std::string> spin_dead;
  for (std::size_t k : v->unreached_transitions) spin_dead.push_back(model.transitions.at(k));
  std::sort(spin_dead.begin(), spin_dead.end());
  spin_dead.erase(std::unique(spin_dead.begin(), spin_dead.end()), spin_dead.end());
  EXPECT_EQ(spin_dead, n.dead) << name << "\n" << body;
  EXPECT_EQ(v->errors > 0, n.deadlock) << name << "\n" << body;
}

class Spin : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!have("spin") || !have("gcc")) GTEST_SKIP() << "spin or gcc is not installed";
  }
};

TEST_F(Spin, PaperFigures) {
  for (const char* name : {"fig3-sequencing.xml", "fig5-constrained-concurrency.xml", "fig6-repeated-script.xml"}) {
    expect_agreement(testing::example_body(name), name);
  }
}

TEST_F(Spin, HandMadeNets) {
  using testing::iarc;
  using testing::mission;
  using testing::oarc;
  // Deadlock after T1 (T2 waits for A and B together); T2 dead.
  expect_agreement("<TRANSITION id=\"T1\"/><TRANSITION id=\"T2\"/>" + iarc("A1", "A", "T1", "done") +
                       oarc("A2", "T1", "B") + iarc("A3", "B", "T2", "done") + iarc("A4", "A", "T2", "done") +
                       oarc("A5", "T2", "C") + mission("A") + mission("B") + mission("C") + "<TOKEN mid=\"A\" id=\"1\"/>",
                   "deadlock");
  // A TRACK never done; a transition without inputs.
  expect_agreement("<TRANSITION id=\"T1\"/><TRANSITION id=\"Orphan\"/>" + iarc("A1", "M1", "T1", "done") +
                       oarc("A2", "T1", "M2") + oarc("A3", "Orphan", "M2") + mission("M1", true) + mission("M2") +
                       "<TOKEN mid=\"M1\" id=\"1\"/>",
                   "track");
  // Unbounded growth (bounded by the cap in both models).
  expect_agreement("<TRANSITION id=\"T1\"/>" + iarc("A1", "A", "T1", "done") + oarc("A2", "T1", "A") +
                       oarc("A3", "T1", "B") + mission("A") + mission("B") + "<TOKEN mid=\"A\" id=\"1\"/>",
                   "unbounded");
}

TEST_F(Spin, GeneratedNets) {
  std::mt19937 rng(20240601);
  for (int i = 0; i < 12; ++i) expect_agreement(testing::random_net(rng, 3, 3), fmt::format("gen{}", i));
}

TEST(PanOutput, Parse) {
  PanVerdict v = parse_pan_output(
      "State-vector 20 byte, depth reached 6, errors: 2\nunreached in proctype controller\n"
      "\tm.pml:12, state 15, \"t_fired = 1\"\n\tm.pml:17, state 24, \"t_fired = 255\"\n");
  EXPECT_TRUE(v.complete);
  EXPECT_EQ(v.errors, 2U);
  EXPECT_EQ(v.unreached_transitions, std::vector<std::size_t>{1});
}

}  // namespace
}  // namespace csl::analysis
