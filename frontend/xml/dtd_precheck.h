#pragma once
// Internal: a fast, conservative stand-in for libxml2's DTD validation. Validating a
// large tree with xmlValidateDtd costs more than parsing it (a string copy and two hash
// lookups per attribute, a regexp run per element); plainly_valid walks the tree once
// against the same parsed DTD and answers true only when xmlValidateDtd would report
// nothing at all. It only understands the plain case (no namespaces, no DOCTYPE, no
// standalone="yes", element and text nodes only, CDATA and enumerated attributes, EMPTY
// and element-content declarations); anything else answers false, and the caller then
// runs the real validation, whose messages the readers report.
#include "frontend/xml/libxml_ptr.h"

namespace csl::frontend::xml_detail {

[[nodiscard]] bool plainly_valid(const xmlDoc* doc, const xmlDtd* dtd);

}  // namespace csl::frontend::xml_detail
