// The scripted TestCcs: its script language and its restart-safe timing.
#include "runtime/engine/test_ccs.h"

#include <gtest/gtest.h>

#include <sstream>

#include "support/diagnostic_printer.h"
#include "tests/runtime_engine/engine_fixture.h"

namespace csl::runtime {
namespace {

ir::TaskState tasks_at(double time, std::vector<ir::TaskRecord> tasks) {
  ir::TaskState s;
  s.agent_id = "publisher";
  s.send_time = time;
  s.tasks = std::move(tasks);
  return s;
}

ir::TaskRecord todo(const std::string& id, double since) {
  ir::TaskRecord r;
  r.id = id;
  r.mission = "M";
  r.creation_time = since;
  r.status_time = since;
  return r;
}

TEST(TestCcsScript, ParsesEventsAndRules) {
  SourceManager sources;
  Diagnostics diags;
  SourceId id = sources.add("s.txt",
                            "# a comment\n"
                            "at 5 done 352\n"
                            "at 2.0 assign 352 uav1 step 1 cost 40.5  # trailing comment\n"
                            "at 6 todo 352\n"
                            "rule assign uav2 after 1.5\n"
                            "rule done after 3\n");
  auto script = parse_test_ccs_script(sources, id, diags);
  ASSERT_TRUE(script.has_value());
  ASSERT_EQ(script->events.size(), 3u);
  EXPECT_EQ(script->events[0].time, 2.0);  // sorted by time
  EXPECT_EQ(script->events[0].agent, "uav1");
  EXPECT_EQ(script->events[0].step, 1);
  EXPECT_EQ(script->events[0].cost, 40.5);
  EXPECT_EQ(script->events[1].status, ir::TaskStatus::Done);
  EXPECT_EQ(script->events[2].status, ir::TaskStatus::Todo);
  EXPECT_EQ(script->rule_agent, "uav2");
  EXPECT_EQ(script->rule_assign_after, 1.5);
  EXPECT_EQ(script->rule_done_after, 3.0);
}

TEST(TestCcsScript, ErrorsHaveLineAndColumn) {
  SourceManager sources;
  Diagnostics diags;
  SourceId id = sources.add("s.txt", "at 1 done 3\nat soon done 3\nrule fly\nat 1 assign 3\n");
  EXPECT_FALSE(parse_test_ccs_script(sources, id, diags).has_value());
  std::ostringstream out;
  print_diagnostics(out, sources, diags);
  EXPECT_NE(out.str().find("s.txt:2:4: error: expected a time (a number >= 0), found 'soon'"),
            std::string::npos)
      << out.str();
  EXPECT_NE(out.str().find("s.txt:3:6: error: expected assign or done"), std::string::npos);
  EXPECT_NE(out.str().find("s.txt:4:"), std::string::npos);
  EXPECT_EQ(diags.error_count(), 3u);
}

TEST(TestCcsScript, AStepThatIsNotAnIntIsRefusedAtItsLocation) {
  SourceManager sources;
  Diagnostics diags;
  SourceId id = sources.add("s.txt",
                            "at 1 assign 3 uav1 step 99999999999999999999\nat 1 assign 3 uav1 step 1.5\n"
                            "at 1 assign 3 uav1 step 2147483647\n");
  EXPECT_FALSE(parse_test_ccs_script(sources, id, diags).has_value());
  std::ostringstream out;
  print_diagnostics(out, sources, diags);
  EXPECT_NE(out.str().find("s.txt:1:25: error: expected a step (a whole number from 0 to 2147483647), "
                           "found '99999999999999999999'"),
            std::string::npos)
      << out.str();
  EXPECT_NE(out.str().find("s.txt:2:25: error: expected a step"), std::string::npos) << out.str();
  EXPECT_EQ(diags.error_count(), 2u) << out.str();
}
TEST(TestCcs, ScriptedEventIsDueInTheFirstCycleAtOrAfterItsTime) {
  auto ccs = testing::make_test_ccs("at 0.6 assign a uav1\n");
  ccs->publish(tasks_at(0.5, {todo("a", 0)}));
  EXPECT_TRUE(ccs->collect().task_updates.empty());
  ccs->publish(tasks_at(0.75, {}));
  auto report = ccs->collect();
  ASSERT_EQ(report.task_updates.size(), 1u);
  EXPECT_EQ(report.task_updates[0].status, ir::TaskStatus::Assigned);
  EXPECT_EQ(report.task_updates[0].agent_id, "uav1");
  EXPECT_EQ(report.task_updates[0].status_time, 0.75);
  ccs->publish(tasks_at(1.0, {}));
  EXPECT_TRUE(ccs->collect().task_updates.empty());
}

TEST(TestCcs, RulesAssignThenFinishAfterTheirDelays) {
  auto ccs = testing::make_test_ccs("rule assign uav1 after 0.5\nrule done after 1\n");
  ccs->publish(tasks_at(0.25, {todo("a", 0)}));
  EXPECT_TRUE(ccs->collect().task_updates.empty());
  ccs->publish(tasks_at(0.5, {}));
  auto assigned = ccs->collect();
  ASSERT_EQ(assigned.task_updates.size(), 1u);
  EXPECT_EQ(assigned.task_updates[0].status, ir::TaskStatus::Assigned);
  ASSERT_TRUE(assigned.resources.has_value());
  EXPECT_EQ(assigned.resources->resources[0].status, ir::ResourceStatus::Assigned);
  ccs->publish(tasks_at(1.25, {}));
  EXPECT_TRUE(ccs->collect().task_updates.empty());
  ccs->publish(tasks_at(1.5, {}));
  auto done = ccs->collect();
  ASSERT_EQ(done.task_updates.size(), 1u);
  EXPECT_EQ(done.task_updates[0].status, ir::TaskStatus::Done);
}

TEST(TestCcs, AFreshInstanceAnswersLikeOneThatNeverStopped) {
  const char* script = "at 1 assign b uav2\nrule assign uav1 after 0.5\nrule done after 1\n";
  auto running = testing::make_test_ccs(script);
  running->publish(tasks_at(0.75, {todo("a", 0), todo("b", 0.5)}));
  running->collect();
  running->publish(tasks_at(1.0, {}));
  auto a = running->collect();

  auto fresh = testing::make_test_ccs(script);  // a restarted engine publishes everything
  auto resumed_view = todo("a", 0);
  resumed_view.status = ir::TaskStatus::Assigned;
  resumed_view.agent_id = "uav1";
  resumed_view.step = 0;
  resumed_view.status_time = 0.75;
  fresh->publish(tasks_at(1.0, {resumed_view, todo("b", 0.5)}));
  auto b = fresh->collect();
  ASSERT_EQ(a.task_updates.size(), b.task_updates.size());
  for (std::size_t i = 0; i < a.task_updates.size(); ++i) {
    EXPECT_EQ(a.task_updates[i].id, b.task_updates[i].id);
    EXPECT_EQ(a.task_updates[i].status, b.task_updates[i].status);
    EXPECT_EQ(a.task_updates[i].agent_id, b.task_updates[i].agent_id);
  }
}

}  // namespace
}  // namespace csl::runtime
