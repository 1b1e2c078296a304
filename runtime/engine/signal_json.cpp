#include "runtime/engine/signal_json.h"

#include <nlohmann/json.hpp>

namespace csl::runtime {

std::optional<SignalUpdate> parse_signal_json(std::string_view text, std::string name,
                                              std::string source, std::string& error) {
  const nlohmann::json j = nlohmann::json::parse(text, nullptr, false);
  if (j.is_discarded() || !j.is_object()) {
    error = "the body is not a JSON object such as {\"value\": true, \"lat\": 35.7, \"lon\": -120.7}";
    return std::nullopt;
  }
  for (const auto& [key, member] : j.items()) {
    if (key != "value" && key != "lat" && key != "lon") {
      error = "unknown member '" + key + "': a signal has value, lat and lon";
      return std::nullopt;
    }
  }
  auto value = j.find("value");
  if (value == j.end() || !value->is_boolean()) {
    error = "'value' must be given, true or false";
    return std::nullopt;
  }
  SignalUpdate update;
  update.name = std::move(name);
  update.value = value->get<bool>();
  update.source = std::move(source);
  const bool has_lat = j.contains("lat"), has_lon = j.contains("lon");
  if (has_lat != has_lon) {
    error = "'lat' and 'lon' come together or not at all";
    return std::nullopt;
  }
  if (has_lat) {
    if (!j["lat"].is_number() || !j["lon"].is_number()) {
      error = "'lat' and 'lon' must be numbers (degrees)";
      return std::nullopt;
    }
    update.point = GeoPoint{j["lat"].get<double>(), j["lon"].get<double>()};
  }
  if (auto bad = signal_update_error(update)) {
    error = *bad;
    return std::nullopt;
  }
  return update;
}

}  // namespace csl::runtime
