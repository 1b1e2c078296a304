#include "runtime/engine/report_codec.h"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <stdexcept>
#include <vector>

#include "ir/state_vocabulary.h"

// JSON of the records (nlohmann's to_json/from_json, found by argument-dependent lookup,
// so they live in the records' namespace). The key names are the journal's format: do
// not rename them.
namespace csl::ir {
namespace {

using nlohmann::json;

// A number read back from the journal: JSON holds only finite numbers, but a damaged or
// hand-edited file may hold null, text, or a literal too large for a double (inf).
double finite(const json& j, const char* key) {
  const double value = j.at(key).get<double>();
  if (!std::isfinite(value)) throw std::runtime_error(fmt::format("{} is not finite", key));
  return value;
}

template <typename T>
void put_optional(json& j, const char* key, const std::optional<T>& value) {
  if (value) j[key] = *value;
}
void get_optional(const json& j, const char* key, std::optional<std::string>& value) {
  if (j.contains(key)) value = j.at(key).get<std::string>();
}
void get_optional(const json& j, const char* key, std::optional<double>& value) {
  if (j.contains(key)) value = finite(j, key);
}

}  // namespace

void to_json(json& j, const TaskRecord& t) {
  j = json{{"id", t.id},
           {"mission", t.mission},
           {"creation_time", t.creation_time},
           {"status", std::string(to_string(t.status))},
           {"status_time", t.status_time},
           {"agent", t.agent_id},
           {"step", t.step},
           {"cost", t.cost}};
}

void from_json(const json& j, TaskRecord& t) {
  t.id = j.at("id").get<std::string>();
  t.mission = j.at("mission").get<std::string>();
  t.creation_time = finite(j, "creation_time");
  const auto status = parse_task_status(j.at("status").get<std::string>());
  if (!status) throw std::runtime_error("bad task status");
  t.status = *status;
  t.status_time = finite(j, "status_time");
  t.agent_id = j.at("agent").get<std::string>();
  t.step = j.at("step").get<int>();
  t.cost = finite(j, "cost");
}

void to_json(json& j, const ResourceRecord& r) {
  j = json{{"agent", r.agent_id},
           {"status", std::string(to_string(r.status))},
           {"status_time", r.status_time},
           {"lat", r.lat},
           {"lon", r.lon},
           {"alt", r.alt}};
  put_optional(j, "task", r.task_id);
  put_optional(j, "pitch", r.pitch);
  put_optional(j, "roll", r.roll);
  put_optional(j, "yaw", r.yaw);
  put_optional(j, "velocity", r.velocity);
  put_optional(j, "fuel_level", r.fuel_level);
  put_optional(j, "battery_level", r.battery_level);
  put_optional(j, "error_message", r.error_message);
}

void from_json(const json& j, ResourceRecord& r) {
  r.agent_id = j.at("agent").get<std::string>();
  const auto status = parse_resource_status(j.at("status").get<std::string>());
  if (!status) throw std::runtime_error("bad resource status");
  r.status = *status;
  r.status_time = finite(j, "status_time");
  r.lat = finite(j, "lat");
  r.lon = finite(j, "lon");
  r.alt = finite(j, "alt");
  get_optional(j, "task", r.task_id);
  get_optional(j, "pitch", r.pitch);
  get_optional(j, "roll", r.roll);
  get_optional(j, "yaw", r.yaw);
  get_optional(j, "velocity", r.velocity);
  get_optional(j, "fuel_level", r.fuel_level);
  get_optional(j, "battery_level", r.battery_level);
  get_optional(j, "error_message", r.error_message);
}

void to_json(json& j, const ResourceState& s) {
  j = json{{"agent", s.agent_id}, {"send_time", s.send_time}, {"resources", s.resources}};
}

void from_json(const json& j, ResourceState& s) {
  s.agent_id = j.at("agent").get<std::string>();
  s.send_time = finite(j, "send_time");
  s.resources = j.at("resources").get<std::vector<ResourceRecord>>();
}

}  // namespace csl::ir

namespace csl::runtime {

std::string encode_report(const CcsReport& report) {
  nlohmann::json j{{"tasks", report.task_updates}};
  if (report.resources) j["resources"] = *report.resources;
  return j.dump();
}

namespace {

bool non_finite(double v) { return !std::isfinite(v); }

std::optional<std::string> non_finite_task_field(const ir::TaskRecord& t) {
  for (auto [name, value] :
       {std::pair{"creation_time", t.creation_time}, std::pair{"status_time", t.status_time},
        std::pair{"cost", t.cost}}) {
    if (non_finite(value)) return fmt::format("task {} {} = {}", t.id, name, value);
  }
  return std::nullopt;
}

std::optional<std::string> non_finite_resource_field(const ir::ResourceRecord& r) {
  for (auto [name, value] : {std::pair{"status_time", r.status_time}, std::pair{"lat", r.lat},
                             std::pair{"lon", r.lon}, std::pair{"alt", r.alt}}) {
    if (non_finite(value)) return fmt::format("resource {} {} = {}", r.agent_id, name, value);
  }
  for (auto [name, value] : {std::pair{"pitch", &r.pitch}, std::pair{"roll", &r.roll},
                             std::pair{"yaw", &r.yaw}, std::pair{"velocity", &r.velocity},
                             std::pair{"fuel_level", &r.fuel_level},
                             std::pair{"battery_level", &r.battery_level}}) {
    if (*value && non_finite(**value)) {
      return fmt::format("resource {} {} = {}", r.agent_id, name, **value);
    }
  }
  return std::nullopt;
}

}  // namespace

std::optional<std::string> non_finite_field(const CcsReport& report) {
  for (const ir::TaskRecord& t : report.task_updates) {
    if (auto field = non_finite_task_field(t)) return field;
  }
  if (!report.resources) return std::nullopt;
  if (non_finite(report.resources->send_time)) {
    return fmt::format("Resource_State send_time = {}", report.resources->send_time);
  }
  for (const ir::ResourceRecord& r : report.resources->resources) {
    if (auto field = non_finite_resource_field(r)) return field;
  }
  return std::nullopt;
}

std::vector<std::string> drop_non_finite_records(CcsReport& report) {
  std::vector<std::string> dropped;
  std::erase_if(report.task_updates, [&](const ir::TaskRecord& t) {
    auto field = non_finite_task_field(t);
    if (field) dropped.push_back(std::move(*field));
    return field.has_value();
  });
  if (report.resources) {
    if (non_finite(report.resources->send_time)) {
      dropped.push_back(fmt::format("Resource_State send_time = {}", report.resources->send_time));
      report.resources->send_time = 0;
    }
    std::erase_if(report.resources->resources, [&](const ir::ResourceRecord& r) {
      auto field = non_finite_resource_field(r);
      if (field) dropped.push_back(std::move(*field));
      return field.has_value();
    });
  }
  return dropped;
}

std::optional<CcsReport> decode_report(const std::string& text, std::string& error) {
  // nlohmann reports malformed input by exceptions; they stay inside this function.
  try {
    const nlohmann::json j = nlohmann::json::parse(text);
    CcsReport report;
    report.task_updates = j.at("tasks").get<std::vector<ir::TaskRecord>>();
    if (j.contains("resources")) report.resources = j.at("resources").get<ir::ResourceState>();
    return report;
  } catch (const std::exception& e) {
    error = std::string("malformed CCS report in journal: ") + e.what();
    return std::nullopt;
  }
}

}  // namespace csl::runtime
