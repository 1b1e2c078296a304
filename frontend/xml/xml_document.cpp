#include "frontend/xml/xml_document.h"

#include <fmt/format.h>
#include <libxml/SAX2.h>
#include <libxml/parserInternals.h>

#include <climits>

#include "frontend/xml/dtd_precheck.h"
#include "frontend/xml/limits.h"
#include "support/xml_text.h"

namespace csl::frontend::xml_detail {
namespace {
void ignore_generic_error(void*, const char*, ...) {}
}  // namespace

ErrorHandlerGuard::ErrorHandlerGuard(void* context, xmlStructuredErrorFunc handler)
    : saved_structured_(xmlStructuredError),
      saved_structured_context_(xmlStructuredErrorContext),
      saved_generic_(xmlGenericError),
      saved_generic_context_(xmlGenericErrorContext) {
  xmlSetStructuredErrorFunc(context, handler);
  // Errors without a structured channel would otherwise go to stderr.
  xmlSetGenericErrorFunc(nullptr, ignore_generic_error);
}

ErrorHandlerGuard::~ErrorHandlerGuard() {
  xmlSetGenericErrorFunc(saved_generic_context_, saved_generic_);
  xmlSetStructuredErrorFunc(saved_structured_context_, saved_structured_);
}

namespace {

enum class Phase { Parse, LoadDtd, Validate };

// Where libxml2's errors go during one parse_xml call.
struct ErrorSink {
  SourceId file;
  Diagnostics* diagnostics = nullptr;
  std::vector<ValidityError>* validity = nullptr;
  Phase phase = Phase::Parse;
  bool stopped = false;        // the reader stopped the parser (and said why)
  std::size_t elements = 0;
  std::size_t errors_before = 0;
  XmlLimits limits;
};

std::string trimmed(const char* message) {
  std::string text = message != nullptr ? message : "unknown libxml2 error";
  while (!text.empty() && (text.back() == '\n' || text.back() == ' ')) text.pop_back();
  return text;
}

// libxml2's wording, where it is written for developers rather than for CSL users.
std::string user_message(const xmlError& error) {
  std::string text = trimmed(error.message);
  if (text.find("Excessive depth in document") != std::string::npos) {
    return fmt::format("elements are nested too deeply (more than {} levels); see --max-depth",
                       kMaxXmlNesting);
  }
  return text;
}

void on_error(void* data, xmlErrorPtr error) {
  auto* sink = static_cast<ErrorSink*>(data);
  if (sink == nullptr || error == nullptr || sink->stopped) return;
  if (error->code == XML_ERR_USER_STOP) return;  // we said why already
  switch (sink->phase) {
    case Phase::Validate:
      if (error->domain == XML_FROM_VALID || error->domain == XML_FROM_TREE) {
        sink->validity->push_back(ValidityError{
            static_cast<const xmlNode*>(error->node),
            error->line > 0 ? static_cast<std::uint32_t>(error->line) : 0,
            trimmed(error->message)});
        return;
      }
      break;
    case Phase::LoadDtd:
      sink->diagnostics->error(Location{sink->file, 0, 0},
                               "internal error: the embedded CSL DTD does not parse: " +
                                   trimmed(error->message));
      return;
    case Phase::Parse:
      break;
  }
  Location where{sink->file, error->line > 0 ? static_cast<std::uint32_t>(error->line) : 0,
                 error->int2 > 0 ? static_cast<std::uint32_t>(error->int2) : 0};
  Severity severity = error->level == XML_ERR_WARNING ? Severity::Warning : Severity::Error;
  sink->diagnostics->report(severity, where, user_message(*error));
}

ErrorSink* sink_of(void* ctx) {
  auto* ctxt = static_cast<xmlParserCtxtPtr>(ctx);
  return static_cast<ErrorSink*>(ctxt->_private);
}

Location here(xmlParserCtxtPtr ctxt, const ErrorSink& sink) {
  int line = xmlSAX2GetLineNumber(ctxt);
  int column = xmlSAX2GetColumnNumber(ctxt);
  return Location{sink.file, line > 0 ? static_cast<std::uint32_t>(line) : 0,
                  column > 0 ? static_cast<std::uint32_t>(column) : 0};
}

// An entity declaration ends the parse: no entity is ever expanded or fetched, so a
// document has no use for one, and refusing them outright defuses entity bombs.
void stop_at_entity(void* ctx, const xmlChar* name) {
  auto* ctxt = static_cast<xmlParserCtxtPtr>(ctx);
  ErrorSink* sink = sink_of(ctx);
  if (sink->stopped) return;
  sink->diagnostics->error(
      here(ctxt, *sink),
      fmt::format("the DOCTYPE declares entity '{}'; CSL documents may not declare entities "
                  "(entities are never expanded or fetched)",
                  name != nullptr ? reinterpret_cast<const char*>(name) : ""));
  sink->stopped = true;
  xmlStopParser(ctxt);
}

void on_entity_decl(void* ctx, const xmlChar* name, int, const xmlChar*, const xmlChar*,
                    xmlChar*) {
  stop_at_entity(ctx, name);
}

void on_unparsed_entity_decl(void* ctx, const xmlChar* name, const xmlChar*, const xmlChar*,
                             const xmlChar*) {
  stop_at_entity(ctx, name);
}

void on_start_element(void* ctx, const xmlChar* localname, const xmlChar* prefix,
                      const xmlChar* uri, int nb_namespaces, const xmlChar** namespaces,
                      int nb_attributes, int nb_defaulted, const xmlChar** attributes) {
  auto* ctxt = static_cast<xmlParserCtxtPtr>(ctx);
  ErrorSink* sink = sink_of(ctx);
  if (sink->stopped) return;
  if (++sink->elements > sink->limits.max_elements) {
    sink->diagnostics->error(here(ctxt, *sink),
                             fmt::format("too many elements: the XML reader accepts at most {} "
                                         "(raise the limit with --max-elements)",
                                         sink->limits.max_elements));
    sink->stopped = true;
    xmlStopParser(ctxt);
    return;
  }
  // nameNr: the open ancestors of this element.
  if (static_cast<std::size_t>(ctxt->nameNr) + 1 > sink->limits.max_depth) {
    sink->diagnostics->error(here(ctxt, *sink),
                             fmt::format("elements are nested too deeply (more than {} levels); "
                                         "see --max-depth",
                                         sink->limits.max_depth));
    sink->stopped = true;
    xmlStopParser(ctxt);
    return;
  }
  xmlSAX2StartElementNs(ctx, localname, prefix, uri, nb_namespaces, namespaces, nb_attributes,
                        nb_defaulted, attributes);
}

DocPtr parse(const SourceFile& source, ErrorSink& sink) {
  ParserCtxtPtr ctxt(xmlNewParserCtxt());
  if (!ctxt) return nullptr;
  // ctxt->sax is this context's own copy of the SAX2 handler: changing it is local.
  ctxt->sax->serror = [](void* ctx, xmlErrorPtr error) { on_error(sink_of(ctx), error); };
  ctxt->sax->entityDecl = on_entity_decl;
  ctxt->sax->unparsedEntityDecl = on_unparsed_entity_decl;
  ctxt->sax->startElementNs = on_start_element;
  ctxt->_private = &sink;
  // No XML_PARSE_NOENT (entity substitution), DTDLOAD, DTDATTR, DTDVALID or XINCLUDE;
  // HUGE (which lifts the depth and size limits) only for a depth limit beyond libxml2's
  // own, which on_start_element then enforces (limits.h).
  // COMPACT keeps short text (most attribute values) inside its node: one allocation
  // less per attribute, the same tree to read.
  const int huge = sink.limits.max_depth > static_cast<std::size_t>(kMaxXmlNesting) ? XML_PARSE_HUGE : 0;
  const int options = XML_PARSE_NONET | XML_PARSE_BIG_LINES | XML_PARSE_COMPACT | huge;
  std::string_view text = source.text();
  // No document URL: nothing is resolved against it (no external entity or DTD is ever
  // loaded), messages are located by SourceId, and libxml2 raises each error on a node of
  // a document with a URL by walking back over every node before it (for XInclude
  // markers): 16,000 validity errors in one flat document took 100 s instead of 0.1.
  DocPtr doc(xmlCtxtReadMemory(ctxt.get(), text.data(), static_cast<int>(text.size()),
                               nullptr, nullptr, options));
  if (sink.stopped || !ctxt->wellFormed) return nullptr;
  return doc;
}

}  // namespace

std::optional<ParsedXml> parse_xml(const SourceManager& sources, SourceId file,
                                   std::string_view dtd, std::string_view what_roots,
                                   Diagnostics& diagnostics, const XmlLimits& limits) {
  const SourceFile& source = sources.file(file);
  std::string_view text = source.text();
  Location start{file, 1, 1};
  if (text.size() > limits.max_bytes) {
    diagnostics.error(start, fmt::format("the file is too large for the XML reader ({} bytes; "
                                         "the limit is {} bytes, see --max-bytes)",
                                         text.size(), limits.max_bytes));
    return std::nullopt;
  }
  if (is_xml_blank(text)) {
    diagnostics.error(start, fmt::format("empty document: expected a {} root element",
                                         what_roots));
    return std::nullopt;
  }

  ParsedXml parsed;
  ErrorSink sink;
  sink.file = file;
  sink.diagnostics = &diagnostics;
  sink.validity = &parsed.validity_errors;
  sink.limits = limits;
  sink.errors_before = diagnostics.error_count();
  ErrorHandlerGuard guard(&sink, on_error);

  parsed.doc = parse(source, sink);
  if (!parsed.doc || diagnostics.error_count() > sink.errors_before) {
    if (diagnostics.error_count() == sink.errors_before) {
      diagnostics.error(start, "the document is not well-formed XML");
    }
    return std::nullopt;
  }
  if (xmlDocGetRootElement(parsed.doc.get()) == nullptr) {
    diagnostics.error(start, fmt::format("no root element: expected {}", what_roots));
    return std::nullopt;
  }
  parsed.positions = SourcePositions(sources, file, parsed.doc.get());
  if (xmlDtd* own = parsed.doc->intSubset; own != nullptr && own->children != nullptr) {
    diagnostics.warning(parsed.positions.element(xmlDocGetRootElement(parsed.doc.get())),
                        "the document's internal DTD subset is ignored: CSL documents are "
                        "validated against the CSL DTD");
  }

  sink.phase = Phase::LoadDtd;
  // xmlIOParseDTD takes ownership of the buffer, also on failure.
  xmlParserInputBufferPtr buffer = xmlParserInputBufferCreateMem(
      dtd.data(), static_cast<int>(dtd.size()), XML_CHAR_ENCODING_UTF8);
  DtdPtr schema(buffer != nullptr ? xmlIOParseDTD(nullptr, buffer, XML_CHAR_ENCODING_UTF8)
                                  : nullptr);
  if (!schema) {
    if (diagnostics.error_count() == sink.errors_before) {
      diagnostics.error(start, "internal error: the embedded CSL DTD does not parse");
    }
    return std::nullopt;
  }

  // The common case, a plainly valid document, needs no libxml2 validation run: nothing
  // it could say would be reported.
  if (plainly_valid(parsed.doc.get(), schema.get())) return parsed;

  sink.phase = Phase::Validate;
  ValidCtxtPtr validator(xmlNewValidCtxt());
  if (!validator) return std::nullopt;
  validator->userData = nullptr;
  validator->error = nullptr;    // errors reach the structured handler above
  validator->warning = nullptr;
  int valid = xmlValidateDtd(validator.get(), parsed.doc.get(), schema.get());
  if (valid == 0 && parsed.validity_errors.empty()) {
    parsed.validity_errors.push_back(ValidityError{
        xmlDocGetRootElement(parsed.doc.get()), 0, "the document is not valid"});
  }
  return parsed;
}

}  // namespace csl::frontend::xml_detail
