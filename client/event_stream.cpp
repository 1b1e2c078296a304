#include "client/event_stream.h"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <tuple>

namespace csl::client {
namespace {

using nlohmann::json;

std::string string_or_empty(const json& j, const char* key) {
  const auto it = j.find(key);
  return it != j.end() && it->is_string() ? it->get<std::string>() : std::string();
}

double number(const json& j, const char* key) {
  const auto it = j.find(key);
  return it != j.end() && it->is_number() ? it->get<double>() : 0.0;
}

// "TIME  WHAT  WHO": the run's time in seconds, what changed, who changed it.
std::string line(double time, const std::string& what, const std::string& who) {
  return fmt::format("{:>10.2f}  {:<44}  {}", time, what, who);
}

std::string patch_line(double time, const json& p) {
  const std::string author = string_or_empty(p, "author");
  return line(
      time,
      fmt::format("patch {} {}", p.value("number", std::int64_t{0}), string_or_empty(p, "status")),
      author.empty() ? "(the RPL folder)" : author);
}

std::string firing_line(double time, const std::string& transition) {
  return line(time, fmt::format("transition {} fired", transition), "controller");
}

std::string task_line(double time, const json& t) {
  const std::string from = string_or_empty(t, "from");
  const std::string what =
      from.empty() ? fmt::format("task {} ({}) created {}", string_or_empty(t, "task"),
                                 string_or_empty(t, "mission"), string_or_empty(t, "to"))
                   : fmt::format("task {} ({}) {} -> {}", string_or_empty(t, "task"),
                                 string_or_empty(t, "mission"), from, string_or_empty(t, "to"));
  const std::string agent = string_or_empty(t, "agent");
  const std::string cause = string_or_empty(t, "cause");
  return line(time, what, agent.empty() ? cause : fmt::format("{} ({})", agent, cause));
}

}  // namespace

std::vector<StreamEvent> EventStreamParser::feed(std::string_view bytes) {
  std::vector<StreamEvent> events;
  if (failed_) return events;
  pending_.append(bytes);
  std::size_t start = 0;
  while (true) {
    const std::size_t end = pending_.find('\n', start);
    if (end == std::string::npos) break;
    std::string_view field(pending_.data() + start, end - start);
    start = end + 1;
    if (!field.empty() && field.back() == '\r') field.remove_suffix(1);
    if (field.empty()) {  // a blank line ends an event
      if (has_field_) {
        if (event_.type.empty()) event_.type = "message";
        events.push_back(std::move(event_));
      }
      event_ = StreamEvent{};
      has_field_ = false;
      continue;
    }
    if (field.front() == ':') continue;  // a comment
    const std::size_t colon = field.find(':');
    std::string_view name = field.substr(0, colon);
    std::string_view value = colon == std::string_view::npos ? std::string_view() : field.substr(colon + 1);
    if (!value.empty() && value.front() == ' ') value.remove_prefix(1);
    has_field_ = true;
    if (name == "id") {
      event_.id = std::string(value);
    } else if (name == "event") {
      event_.type = std::string(value);
    } else if (name == "data") {
      if (!event_.data.empty()) event_.data += '\n';
      event_.data.append(value);
    }
  }
  pending_.erase(0, start);
  if (pending_.size() + event_.data.size() > kMaxStreamEventBytes) failed_ = true;
  return events;
}

std::vector<std::string> event_lines(const StreamEvent& event) {
  if (event.type == "resync") {
    return {"resync: some events were missed (the server restarted, or this client fell behind); "
            "`cslc state` shows the state now"};
  }
  if (event.type != "cycle") return {};
  const json j = json::parse(event.data, nullptr, /*allow_exceptions=*/false);
  if (!j.is_object()) return {fmt::format("event {} (cycle): its data is not JSON", event.id)};
  const double time = number(j, "time");
  std::vector<std::string> lines;
  if (const auto p = j.find("patch"); p != j.end() && p->is_object()) lines.push_back(patch_line(time, *p));
  if (const auto f = j.find("firings"); f != j.end() && f->is_array()) {
    for (const json& t : *f) {
      if (t.is_string()) lines.push_back(firing_line(time, t.get<std::string>()));
    }
  }
  if (const auto t = j.find("tasks"); t != j.end() && t->is_array()) {
    for (const json& e : *t) {
      if (e.is_object()) lines.push_back(task_line(time, e));
    }
  }
  return lines;
}

std::optional<std::string> history_text(std::string_view body, std::string& error) {
  const json j = json::parse(body, nullptr, /*allow_exceptions=*/false);
  if (!j.is_object()) {
    error = "the history answer is not a JSON object";
    return std::nullopt;
  }
  // (cycle, kind, order) keeps the journal's order within a cycle: patch, firings, tasks.
  std::vector<std::tuple<std::int64_t, int, std::size_t, std::string>> rows;
  const auto each = [&](const char* key, int kind, auto&& format) {
    const auto list = j.find(key);
    if (list == j.end() || !list->is_array()) return;
    for (const json& row : *list) {
      if (!row.is_object()) continue;
      rows.emplace_back(row.value("cycle", std::int64_t{0}), kind, rows.size(), format(row));
    }
  };
  each("patches", 0, [](const json& r) { return patch_line(number(r, "time"), r); });
  each("firings", 1, [](const json& r) {
    return firing_line(number(r, "time"), string_or_empty(r, "transition"));
  });
  each("task_events", 2, [](const json& r) { return task_line(number(r, "time"), r); });
  std::stable_sort(rows.begin(), rows.end());
  std::string out;
  for (const auto& row : rows) out += std::get<3>(row) + "\n";
  if (j.value("truncated", false)) {
    out += "(truncated: the server gives at most --serve-history-rows rows of each kind; narrow "
           "--from/--to)\n";
  }
  return out;
}

}  // namespace csl::client
