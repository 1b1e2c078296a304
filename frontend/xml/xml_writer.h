#pragma once
// Writes a document in canonical XML (docs/XML.md, "Canonical form"):
//   - <?xml version="1.0" encoding="UTF-8"?>, one element a line, 2-space indentation,
//     empty elements as <NAME .../>, a final newline;
//   - attributes in the order of docs/SEMANTICS.md section 1 (MISSION mid name; TRAVEL/
//     TRACK DIMENSION REFERENCE RADIUS WIDTH; POINT LAT LON ALT; IARC id mission
//     transition; CONDITION onStatus scope | timer; ACTION remove; OARC id transition
//     mission; TOKEN/TASK mid id; ADD_ACTION parent; DELETE_ACTION id kind;
//     UPDATE_ACTION id); scope and ACTION always written; numbers by csl::format_number;
//   - element order, decided by the lead: in a composite MISSION, TRANSITION*, IARC*,
//     OARC*, MISSION* (the paper's DTD order); at the MCL root TRANSITION*, IARC*, OARC*,
//     MISSION*, TOKEN*, TASK*; within one kind the document order is kept. RPL commands
//     keep their order.
// The output validates against csl_dtd(), and write_xml(read_xml(write_xml(d))) ==
// write_xml(d).
#include <string>

#include "ir/ast.h"

namespace csl::frontend {

std::string write_xml(const ast::Document& document);

}  // namespace csl::frontend
