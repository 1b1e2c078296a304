#pragma once
// Internal: RPL commands (ADD_ACTION, DELETE_ACTION, UPDATE_ACTION) from a libxml2 tree.
#include "frontend/xml/node_reader.h"
#include "ir/ast.h"

namespace csl::frontend::xml_detail {

ast::RplProgram read_rpl(ReadContext& context, const xmlNode* root);

}  // namespace csl::frontend::xml_detail
