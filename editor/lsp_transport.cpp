#include "editor/lsp_transport.h"

#include <istream>
#include <ostream>

namespace csl::editor {

std::optional<std::string> read_message(std::istream& in, std::size_t max_bytes) {
  std::optional<std::size_t> length;
  std::string line;
  while (std::getline(in, line)) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty()) break;  // the end of the header
    constexpr std::string_view kLength = "Content-Length:";
    if (line.size() > kLength.size() && line.compare(0, kLength.size(), kLength) == 0) {
      try {
        length = std::stoull(line.substr(kLength.size()));
      } catch (...) {
        return std::nullopt;
      }
    }
  }
  if (!in || !length || *length > max_bytes) return std::nullopt;
  std::string body(*length, '\0');
  in.read(body.data(), static_cast<std::streamsize>(*length));
  if (static_cast<std::size_t>(in.gcount()) != *length) return std::nullopt;
  return body;
}

void write_message(std::ostream& out, const std::string& body) {
  out << "Content-Length: " << body.size() << "\r\n\r\n" << body;
  out.flush();
}

}  // namespace csl::editor
