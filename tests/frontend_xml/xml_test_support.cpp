#include "xml_test_support.h"

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "tests/common/temp_dir.h"

namespace csl::frontend::testing {

std::vector<std::string> ReadResult::messages() const {
  std::vector<std::string> out;
  for (const Diagnostic& d : diagnostics.all()) {
    out.push_back(std::to_string(d.location.line) + ":" + std::to_string(d.location.column) +
                  (d.severity == Severity::Error ? ": error: " : ": warning: ") + d.message);
  }
  return out;
}

std::string ReadResult::all_messages() const {
  std::string out;
  for (const std::string& m : messages()) out += m + "\n";
  return out;
}

const Diagnostic* ReadResult::error_containing(const std::string& part) const {
  for (const Diagnostic& d : diagnostics.all()) {
    if (d.severity == Severity::Error && d.message.find(part) != std::string::npos) return &d;
  }
  return nullptr;
}

std::string data_path(const std::string& name) {
  return std::string(CSL_SOURCE_DIR) + "/tests/frontend_xml/data/" + name;
}

std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

ReadResult read_text(std::string text, std::string path, const XmlReadOptions& options) {
  ReadResult result;
  SourceId id = result.sources.add(std::move(path), std::move(text));
  result.document = read_xml(result.sources, id, result.diagnostics, options);
  return result;
}

ReadResult read_data(const std::string& name) {
  return read_text(read_file(data_path(name)), name);
}

std::optional<std::string> xmllint_errors(const std::string& text, const std::string& dtd) {
  const test::TempDir dir("csl-xmllint");
  const std::string file = dir.write("doc.xml", text);
  const std::string errors = dir / "errors.txt";
  std::string command = "xmllint --noout --nonet --dtdvalid '" + std::string(CSL_SOURCE_DIR) +
                        "/frontend/xml/" + dtd + "' '" + file + "' 2> '" + errors + "'";
  int status = std::system(command.c_str());
  std::string output = read_file(errors);
  if (status == 0) return std::string{};
  return output.empty() ? "xmllint failed with status " + std::to_string(status) : output;
}

}  // namespace csl::frontend::testing
