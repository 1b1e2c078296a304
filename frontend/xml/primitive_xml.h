#pragma once
// Internal: TRAVEL / TRACK with their POINTs, read and written the same way in MCL
// documents and in the TASK records of a Task_State.
#include "frontend/xml/node_reader.h"
#include "frontend/xml/xml_emitter.h"
#include "ir/ast.h"

namespace csl::frontend::xml_detail {

[[nodiscard]] bool is_primitive_element(const xmlNode* node);
// node: a TRAVEL or TRACK element.
ast::Primitive read_primitive(ReadContext& context, const xmlNode* node);
void write_primitive(XmlEmitter& out, const ast::Primitive& primitive);

}  // namespace csl::frontend::xml_detail
