#include "client/server_diagnostics.h"

#include <nlohmann/json.hpp>

namespace csl::client {
namespace {

using nlohmann::json;

Severity severity_of(const json& d) {
  const std::string word = d.value("severity", std::string("error"));
  if (word == "warning") return Severity::Warning;
  if (word == "note") return Severity::Note;
  return Severity::Error;
}

Location location_of(const json& d, SourceId file) {
  const auto number = [&](const char* key) -> std::uint32_t {
    const auto it = d.find(key);
    if (it == d.end() || !it->is_number_unsigned()) return 0;
    return it->get<std::uint32_t>();
  };
  const std::uint32_t line = number("line");
  if (line == 0) return Location{};
  return Location{file, line, number("column")};
}

std::string text_of(const json& d, const char* key) {
  const auto it = d.find(key);
  return it != d.end() && it->is_string() ? it->get<std::string>() : std::string();
}

}  // namespace

std::size_t add_server_diagnostics(std::string_view body, SourceId file, std::string_view fallback,
                                   Diagnostics& out) {
  const json answer = json::parse(body, nullptr, /*allow_exceptions=*/false);
  std::size_t added = 0;
  if (answer.is_object()) {
    const auto list = answer.find("diagnostics");
    if (list != answer.end() && list->is_array()) {
      for (const json& d : *list) {
        if (!d.is_object()) continue;
        Diagnostic& diagnostic =
            out.report(severity_of(d), location_of(d, file), text_of(d, "message"), text_of(d, "code"));
        const auto notes = d.find("notes");
        if (notes != d.end() && notes->is_array()) {
          for (const json& n : *notes) {
            if (n.is_object()) diagnostic.notes.push_back({location_of(n, file), text_of(n, "message")});
          }
        }
        ++added;
      }
    }
    if (added == 0 && answer.contains("error") && answer["error"].is_string()) {
      out.error(Location{}, answer["error"].get<std::string>());
      return 1;
    }
  }
  if (added == 0) {
    out.error(Location{}, std::string(fallback));
    return 1;
  }
  return added;
}

}  // namespace csl::client
