// libFuzzer target for the XML front end: any bytes go through read_xml; a document
// that reads is written back, read again and must give the same canonical text.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "frontend/xml/xml_reader.h"
#include "frontend/xml/xml_writer.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  csl::SourceManager sources;
  csl::SourceId file =
      sources.add("fuzz.xml", std::string(reinterpret_cast<const char*>(data), size));
  csl::Diagnostics diagnostics;
  std::optional<csl::ast::Document> document = csl::frontend::read_xml(sources, file, diagnostics);
  if (!document) return 0;
  std::string once = csl::frontend::write_xml(*document);
  csl::SourceId again_file = sources.add("fuzz-canonical.xml", once);
  csl::Diagnostics again_diagnostics;
  std::optional<csl::ast::Document> again =
      csl::frontend::read_xml(sources, again_file, again_diagnostics);
  if (!again || csl::frontend::write_xml(*again) != once) std::abort();  // a writer bug
  return 0;
}
