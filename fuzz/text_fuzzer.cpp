// libFuzzer target for the text front end: any bytes must give either a document (which
// must then print, re-read and print the same again) or diagnostics; never a crash, a
// hang or an exception. Build with clang -fsanitize=fuzzer,address (CSL_BUILD_FUZZ).
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "frontend/text/text_printer.h"
#include "frontend/text/text_reader.h"
#include "support/diagnostics.h"
#include "support/source.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  csl::SourceManager sources;
  csl::SourceId id = sources.add("fuzz.csl", std::string(reinterpret_cast<const char*>(data), size));
  csl::Diagnostics diagnostics;
  std::optional<csl::ast::Document> document = csl::frontend::read_text(sources, id, diagnostics);
  if (!document) {
    if (!diagnostics.has_errors()) std::abort();  // a failure must say why
    return 0;
  }
  std::string printed = csl::frontend::write_text(*document);
  csl::SourceId again = sources.add("fuzz-reprint.csl", printed);
  csl::Diagnostics reprint_diagnostics;
  std::optional<csl::ast::Document> reread = csl::frontend::read_text(sources, again, reprint_diagnostics);
  if (!reread || csl::frontend::write_text(*reread) != printed) std::abort();  // canonical text is a fixed point
  return 0;
}
