#pragma once
// Internal: RAII owners for libxml2 objects, and a guard that routes libxml2's
// thread-local error handlers to a callback for one scope and restores them after.
#include <libxml/parser.h>
#include <libxml/tree.h>
#include <libxml/valid.h>
#include <libxml/xmlerror.h>

#include <memory>

namespace csl::frontend::xml_detail {

struct DocDeleter {
  void operator()(xmlDoc* doc) const { xmlFreeDoc(doc); }
};
struct ParserCtxtDeleter {
  void operator()(xmlParserCtxt* ctxt) const { xmlFreeParserCtxt(ctxt); }
};
struct DtdDeleter {
  void operator()(xmlDtd* dtd) const { xmlFreeDtd(dtd); }
};
struct ValidCtxtDeleter {
  void operator()(xmlValidCtxt* ctxt) const { xmlFreeValidCtxt(ctxt); }
};
struct XmlCharDeleter {
  void operator()(xmlChar* text) const { xmlFree(text); }
};

using DocPtr = std::unique_ptr<xmlDoc, DocDeleter>;
using ParserCtxtPtr = std::unique_ptr<xmlParserCtxt, ParserCtxtDeleter>;
using DtdPtr = std::unique_ptr<xmlDtd, DtdDeleter>;
using ValidCtxtPtr = std::unique_ptr<xmlValidCtxt, ValidCtxtDeleter>;
using XmlCharPtr = std::unique_ptr<xmlChar, XmlCharDeleter>;

// libxml2 reports validation against a separately parsed DTD (and a few encoding
// errors) only through its per-thread structured handler. This guard installs one for
// its lifetime and puts the previous handlers back, so nothing leaks between calls.
class ErrorHandlerGuard {
 public:
  ErrorHandlerGuard(void* context, xmlStructuredErrorFunc handler);
  ~ErrorHandlerGuard();
  ErrorHandlerGuard(const ErrorHandlerGuard&) = delete;
  ErrorHandlerGuard& operator=(const ErrorHandlerGuard&) = delete;

 private:
  xmlStructuredErrorFunc saved_structured_;
  void* saved_structured_context_;
  xmlGenericErrorFunc saved_generic_;
  void* saved_generic_context_;
};

}  // namespace csl::frontend::xml_detail
