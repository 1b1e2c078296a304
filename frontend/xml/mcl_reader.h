#pragma once
// Internal: MCL elements (MISSION, TRANSITION, IARC, OARC, TOKEN, TASK) from a libxml2
// tree. Every reader returns its best reading and reports every problem it finds; the
// caller keeps the result only if nothing was reported.
#include <array>
#include <optional>
#include <string_view>

#include "frontend/xml/node_reader.h"
#include "ir/ast.h"

namespace csl::frontend::xml_detail {

// The elements of the CSL document type (csl.dtd), for ReadContext's vocabulary.
inline constexpr std::array<std::string_view, 16> kCslVocabulary = {
    "MCL",  "MISSION", "TRAVEL", "TRACK", "POINT",      "TRANSITION",    "IARC",         "CONDITION",
    "ACTION", "OARC",  "TOKEN",  "TASK",  "RPL",        "ADD_ACTION",    "DELETE_ACTION", "UPDATE_ACTION"};

inline constexpr std::string_view kElementNames = "MISSION, TRANSITION, IARC, OARC, TOKEN, TASK";

// Any MCL element; nullopt (after reporting it) for a node that is not one.
std::optional<ast::Element> read_element(ReadContext& context, const xmlNode* parent,
                                         const xmlNode* node, int depth);
ast::Mission read_mission(ReadContext& context, const xmlNode* node, int depth);
ast::InputArc read_input_arc(ReadContext& context, const xmlNode* node);
ast::MclDocument read_mcl(ReadContext& context, const xmlNode* root);

}  // namespace csl::frontend::xml_detail
