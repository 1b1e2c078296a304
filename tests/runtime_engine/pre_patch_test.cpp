// The engine runs the pre-patch check before every patch (issue: "the engine runs the
// same check before applying every patch and records the warnings in its journal; a
// setting makes it reject patches with warnings").
#include <gtest/gtest.h>

#include "analysis/prepatch_reviewer.h"
#include "runtime/core/debug_serialize.h"
#include "runtime/engine/patch_intake.h"
#include "tests/runtime_engine/engine_fixture.h"

namespace csl::runtime {
namespace {

using namespace testing;

class PrePatch : public ::testing::Test {
 protected:
  void SetUp() override { setup_ = {tmp_ / "rpl", tmp_ / "out"}; }
  Engine& open(bool reject_on_warnings) {
    EngineConfig config = setup_.config();
    reviewer_.emplace(analysis::PrePatchReviewerOptions{config.period, reject_on_warnings});
    config.reviewer = &*reviewer_;
    auto opened = Engine::open(config, null_, writer_);
    EXPECT_TRUE(opened.engine) << opened.error;
    engine_ = std::move(opened.engine);
    return *engine_;
  }
  void cycles(int n) {
    for (int i = 0; i < n; ++i) {
      std::string error;
      ASSERT_TRUE(engine_->run_cycle(error)) << error;
    }
  }
  // A transition whose only input arc waits for "done" on a TRACK mission: it can never
  // fire, which the analysis reports as a warning.
  std::string dead_transition_patch() const {
    return rpl({"<ADD_ACTION><MISSION mid=\"P\"><TRACK DIMENSION=\"0\" REFERENCE=\"INERTIAL\">"
                "<POINT LAT=\"35.7\" LON=\"-120.7\"/></TRACK></MISSION></ADD_ACTION>",
                add_token("P", "p1"), add_transition("T"), add_iarc("WaitsForP", "P", "T", "done")});
  }

  TempDir tmp_;
  EngineSetup setup_;
  std::optional<analysis::PrePatchReviewer> reviewer_;
  NullCcs null_;
  PosixFileWriter writer_{SyncMode::None};
  std::unique_ptr<Engine> engine_;
};

TEST_F(PrePatch, WarningsOfTheCheckAreJournaledWithTheAppliedPatch) {
  open(false);
  publish_rpl(setup_.rpl_dir, 1, dead_transition_patch());
  cycles(1);
  auto rows = journal_rows(setup_.out_dir, "SELECT outcome, diagnostics FROM patches");
  ASSERT_EQ(rows.size(), 1u);
  EXPECT_EQ(rows[0].substr(0, 8), "applied|");
  EXPECT_NE(rows[0].find("warning: transition T can never fire"), std::string::npos) << rows[0];
  EXPECT_NE(rows[0].find("[dead-transition]"), std::string::npos) << rows[0];
}

TEST_F(PrePatch, SettingRejectsPatchesWithWarningsAndLeavesTheStateAsItWas) {
  open(true);
  publish_rpl(setup_.rpl_dir, 1, rpl({add_visit("A"), add_token("A", "a1")}));
  publish_rpl(setup_.rpl_dir, 2, dead_transition_patch());
  cycles(2);
  EXPECT_EQ(journal_rows(setup_.out_dir, "SELECT number, outcome FROM patches"),
            (std::vector<std::string>{"1|applied", "2|rejected"}));
  EXPECT_EQ(engine_->state().task_count(), 1u);
  std::string rejection = read_file(setup_.rpl_dir + "/2.xml.rejected.txt");
  EXPECT_NE(rejection.find("--reject-patches-with-warnings"), std::string::npos) << rejection;
  EXPECT_NE(rejection.find("can never fire"), std::string::npos) << rejection;
}

TEST_F(PrePatch, CleanPatchIsAppliedEvenWhenWarningsAreRejected) {
  open(true);
  publish_rpl(setup_.rpl_dir, 1, rpl({add_visit("A"), add_token("A", "a1")}));
  cycles(1);
  EXPECT_EQ(journal_rows(setup_.out_dir, "SELECT outcome FROM patches"),
            std::vector<std::string>{"applied"});
}

// The analysis's reviewer, recording what it was shown.
class RecordingReviewer final : public PatchReviewer {
 public:
  explicit RecordingReviewer(bool reject_on_warnings) : inner_({0.25, reject_on_warnings}) {}
  PatchReview review(const CslState& before, const CslState& after,
                     const ast::RplProgram& program, const PatchResult& result,
                     double now) override {
    ++reviews;
    reviewed_after = debug_serialize(after);
    return inner_.review(before, after, program, result, now);
  }
  int reviews = 0;
  std::string reviewed_after;

 private:
  analysis::PrePatchReviewer inner_;
};

struct CountedIntake {
  PatchIntake intake;
  int applications = 0;
};

CountedIntake take_counted(CslState& state, SourceManager& sources, const std::string& text,
                           PatchReviewer* reviewer) {
  RplPoll poll{RplPoll::Status::Ready, 1, "1.xml", "rpl/1.xml", text, ""};
  CountedIntake out;
  ApplyPatch counting = [&out](CslState& s, const ast::RplProgram& p, double now) {
    ++out.applications;
    return apply_patch(s, p, now);
  };
  out.intake = take_patch(state, sources, poll, 0, 0, reviewer, counting);
  return out;
}

TEST(PatchIntake, AcceptedPatchIsAppliedExactlyOnceAndTheReviewedStateIsKept) {
  CslState state;
  SourceManager sources;
  RecordingReviewer reviewer(false);
  CountedIntake taken = take_counted(state, sources, rpl({add_visit("A"), add_token("A", "a1")}),
                                     &reviewer);
  EXPECT_TRUE(taken.intake.record.applied) << taken.intake.record.diagnostics;
  EXPECT_EQ(taken.applications, 1);
  EXPECT_EQ(reviewer.reviews, 1);
  EXPECT_EQ(debug_serialize(state), reviewer.reviewed_after);
  EXPECT_EQ(state.task_count(), 1u);
}

TEST(PatchIntake, PatchTheReviewerRejectsIsAppliedOnceToTheCopyAndTheStateStaysAsItWas) {
  CslState state;
  SourceManager sources;
  const std::string empty = debug_serialize(state);
  RecordingReviewer reviewer(true);
  CountedIntake taken = take_counted(
      state, sources,
      rpl({"<ADD_ACTION><MISSION mid=\"P\"><TRACK DIMENSION=\"0\" REFERENCE=\"INERTIAL\">"
           "<POINT LAT=\"35.7\" LON=\"-120.7\"/></TRACK></MISSION></ADD_ACTION>",
           add_token("P", "p1"), add_transition("T"), add_iarc("WaitsForP", "P", "T", "done")}),
      &reviewer);
  EXPECT_FALSE(taken.intake.record.applied);
  EXPECT_EQ(taken.applications, 1);
  EXPECT_EQ(debug_serialize(state), empty);
  EXPECT_NE(taken.intake.rejection_text.find("--reject-patches-with-warnings"), std::string::npos)
      << taken.intake.rejection_text;
}

TEST(PatchIntake, WithoutAReviewerThePatchIsAppliedOnceInPlace) {
  CslState state;
  SourceManager sources;
  CountedIntake taken =
      take_counted(state, sources, rpl({add_visit("A"), add_token("A", "a1")}), nullptr);
  EXPECT_TRUE(taken.intake.record.applied);
  EXPECT_EQ(taken.applications, 1);
  EXPECT_EQ(state.task_count(), 1u);
}

}  // namespace
}  // namespace csl::runtime
