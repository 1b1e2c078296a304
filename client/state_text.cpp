#include "client/state_text.h"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <map>

#include "ir/vocabulary.h"
#include "sim/runner/summary.h"

namespace csl::client {
namespace {

using nlohmann::json;

std::string text(const json& j, const char* key, const char* none = "-") {
  const auto it = j.find(key);
  if (it == j.end() || it->is_null()) return none;
  if (it->is_string()) return it->get<std::string>().empty() ? none : it->get<std::string>();
  return it->dump();
}

std::string fixed(const json& j, const char* key, int digits) {
  const auto it = j.find(key);
  if (it == j.end() || !it->is_number()) return "-";
  return fmt::format("{:.{}f}", it->get<double>(), digits);
}

// The journal's task history (as summary.txt reads it) with the live statuses on top: a
// task the history lacks (it is bounded by --serve-history-rows) still gets its row.
std::string task_table(const json& state, const json& history) {
  std::vector<sim_runner::HistoryEvent> events;
  if (const auto list = history.find("task_events"); list != history.end() && list->is_array()) {
    for (const json& e : *list) {
      sim_runner::HistoryEvent event;
      event.task = text(e, "task", "");
      event.mission = text(e, "mission", "");
      if (e.contains("from") && e["from"].is_string()) event.from = ir::parse_task_status(e["from"].get<std::string>());
      event.to = ir::parse_task_status(text(e, "to", "")).value_or(ir::TaskStatus::Todo);
      event.agent = text(e, "agent", "");
      event.cause = text(e, "cause", "");
      event.time = e.value("time", 0.0);
      events.push_back(std::move(event));
    }
  }
  std::vector<sim_runner::TaskSummary> tasks = sim_runner::summarise_tasks(events);
  std::map<std::string, std::size_t> index;
  for (std::size_t i = 0; i < tasks.size(); ++i) index[tasks[i].task] = i;
  std::vector<sim_runner::TaskSummary> live;
  for (const json& t : state.at("tasks")) {
    const std::string id = text(t, "id", "");
    const auto status = ir::parse_task_status(text(t, "status", "")).value_or(ir::TaskStatus::Todo);
    auto it = index.find(id);
    sim_runner::TaskSummary row =
        it != index.end() ? tasks[it->second]
                          : sim_runner::TaskSummary{id, text(t, "mission", ""), t.value("created", 0.0), {}, {}, {},
                                                    status, 0};
    if (it == index.end()) {
      const double since = t.value("status_time", 0.0);
      if (status == ir::TaskStatus::Assigned) row.assigned = since;
      if (ir::is_terminal(status)) row.ended = since;
      row.agent = text(t, "agent", "");
    }
    row.status = status;
    live.push_back(std::move(row));
  }
  return sim_runner::format_task_table(live);
}

std::string vehicle_table(const json& state) {
  std::string out = fmt::format("vehicles\n{:<10} {:<9} {:<8} {:>11} {:>12} {:>8} {:>8}\n", "vehicle",
                                "status", "task", "lat", "lon", "alt m", "heading");
  for (const json& r : state.at("resources")) {
    out += fmt::format("{:<10} {:<9} {:<8} {:>11} {:>12} {:>8} {:>8}\n", text(r, "id"), text(r, "status"),
                       text(r, "task"), fixed(r, "lat", 6), fixed(r, "lon", 6), fixed(r, "alt", 1),
                       fixed(r, "heading", 1));
  }
  return out;
}

std::string controller_tables(const json& state) {
  const json& controller = state.at("controller");
  std::string out = fmt::format("missions\n{:<14} {:<20} {:<14} {}\n", "mission", "name", "parent", "primitive");
  for (const json& m : controller.at("missions")) {
    out += fmt::format("{:<14} {:<20} {:<14} {}\n", text(m, "id"), text(m, "name"), text(m, "parent"),
                       text(m, "primitive"));
  }
  out += fmt::format("\ntransitions\n{:<14} {:<14} {:>10}\n", "transition", "scope", "last fired");
  for (const json& t : controller.at("transitions")) {
    out += fmt::format("{:<14} {:<14} {:>10}\n", text(t, "id"), text(t, "scope"), fixed(t, "last_fired", 2));
  }
  out += fmt::format("\ntokens\n{:<14} {}\n", "mission", "task");
  for (const json& k : state.at("tokens")) out += fmt::format("{:<14} {}\n", text(k, "mission"), text(k, "task"));
  return out;
}

}  // namespace

std::optional<std::string> state_text(std::string_view state_body, std::string_view history_body,
                                      const StateParts& parts, std::string& error) {
  const json state = json::parse(state_body, nullptr, /*allow_exceptions=*/false);
  const json history =
      history_body.empty() ? json::object() : json::parse(history_body, nullptr, /*allow_exceptions=*/false);
  if (!state.is_object() || !history.is_object()) {
    error = "the server's state (or history) is not a JSON object";
    return std::nullopt;
  }
  try {
    std::string out = fmt::format("cycle {} at t={:.2f} s; the next patch is {}.xml\n",
                                  state.at("cycle").get<std::int64_t>(), state.at("time").get<double>(),
                                  state.at("next_rpl").get<std::int64_t>());
    if (parts.tasks) out += "\n" + task_table(state, history);
    if (parts.vehicles) out += "\n" + vehicle_table(state);
    if (parts.controller) out += "\n" + controller_tables(state);
    return out;
  } catch (const json::exception& e) {
    error = std::string("the server's state lacks a field or has the wrong type: ") + e.what();
    return std::nullopt;
  }
}

}  // namespace csl::client
