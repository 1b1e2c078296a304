#include "sim/runner/summary.h"

#include <fmt/format.h>

#include <map>

#include "support/numbers.h"

namespace csl::sim_runner {
namespace {

std::string seconds(const std::optional<double>& t) {
  return t ? fmt::format("{:.2f}", *t) : std::string("-");
}

}  // namespace

std::optional<std::vector<HistoryEvent>> read_task_history(runtime::sql::Database& journal,
                                                           std::string& error) {
  auto statement = runtime::sql::Statement::prepare(
      journal,
      "SELECT task, mission, from_status, to_status, agent, cause, time FROM task_events "
      "ORDER BY seq");
  if (!statement) {
    error = "reading the journal's task history: " + journal.error();
    return std::nullopt;
  }
  std::vector<HistoryEvent> events;
  while (true) {
    const auto step = statement->step();
    if (step == runtime::sql::Statement::Step::Done) break;
    if (step == runtime::sql::Statement::Step::Error) {
      error = "reading the journal's task history: " + journal.error();
      return std::nullopt;
    }
    HistoryEvent e;
    e.task = statement->column_text(0);
    e.mission = statement->column_text(1);
    if (!statement->column_is_null(2)) e.from = ir::parse_task_status(statement->column_text(2));
    e.to = ir::parse_task_status(statement->column_text(3)).value_or(ir::TaskStatus::Todo);
    e.agent = statement->column_text(4);
    e.cause = statement->column_text(5);
    e.time = statement->column_double(6);
    events.push_back(std::move(e));
  }
  return events;
}

std::vector<TaskSummary> summarise_tasks(const std::vector<HistoryEvent>& history) {
  std::vector<TaskSummary> tasks;
  std::map<std::string, std::size_t> index;
  for (const HistoryEvent& e : history) {
    auto [it, fresh] = index.try_emplace(e.task, tasks.size());
    if (fresh) tasks.push_back(TaskSummary{e.task, e.mission, e.time, {}, {}, {}, e.to, 0});
    TaskSummary& t = tasks[it->second];
    t.status = e.to;
    if (e.to == ir::TaskStatus::Assigned) {
      t.assigned = e.time;
      t.agent = e.agent;
      ++t.assignments;
    }
    if (ir::is_terminal(e.to)) t.ended = e.time;
  }
  return tasks;
}

std::string format_task_table(const std::vector<TaskSummary>& tasks) {
  std::string out = fmt::format("tasks\n{:<8} {:<14} {:>9} {:>9} {:<10} {:>9} {:<9} {}\n", "task",
                                "mission", "created", "assigned", "agent", "ended", "status",
                                "assignments");
  for (const TaskSummary& t : tasks) {
    out += fmt::format("{:<8} {:<14} {:>9.2f} {:>9} {:<10} {:>9} {:<9} {}\n", t.task, t.mission,
                       t.created, seconds(t.assigned), t.agent.empty() ? "-" : t.agent,
                       seconds(t.ended), ir::to_string(t.status), t.assignments);
  }
  return out;
}

std::string format_summary(const std::vector<TaskSummary>& tasks, const FleetPort& port,
                           const RunFacts& facts) {
  std::string out = fmt::format("simulated {:.2f} s in {:.2f} s of wall time ({:.0f}x)\n",
                                facts.end_time, facts.wall_seconds,
                                facts.wall_seconds > 0 ? facts.end_time / facts.wall_seconds : 0);
  out += "CCS: " + facts.allocator + "\n";
  for (const runtime::SubmissionRecord& p : facts.patches) {
    out += fmt::format("patch {} submitted as {}.xml at t={:.2f}\n", p.source, p.number, p.time);
  }
  out += "\n" + format_task_table(tasks);
  out += fmt::format("\nvehicles\n{:<10} {:>9} {:>9} {:>12}  {}\n", "vehicle", "joined", "left",
                     "distance m", "tasks done");
  for (const auto& [id, log] : port.vehicle_logs()) {
    std::string done;
    for (const std::string& t : log.tasks_done) done += (done.empty() ? "" : " ") + t;
    out += fmt::format("{:<10} {:>9.2f} {:>9} {:>12.0f}  {}\n", id, log.joined, seconds(log.left),
                       log.distance, done.empty() ? "-" : done);
  }
  return out;
}

}  // namespace csl::sim_runner
