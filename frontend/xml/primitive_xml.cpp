#include "frontend/xml/primitive_xml.h"

#include <fmt/format.h>

#include "support/numbers.h"

namespace csl::frontend::xml_detail {
namespace {

std::optional<int> parse_dimension(std::string_view text) {
  if (text == "0") return 0;
  if (text == "1") return 1;
  if (text == "2") return 2;
  return std::nullopt;
}

std::optional<std::string_view> parse_reference(std::string_view text) {
  if (text == "INERTIAL") return text;
  return std::nullopt;
}

ast::Point read_point(ReadContext& context, const xmlNode* node) {
  ast::Point point;
  point.location = context.where(node);
  AttributeReader attributes(context, node, {{"LAT", true}, {"LON", true}, {"ALT", false}});
  point.lat = attributes.number("LAT").value_or(0);
  point.lon = attributes.number("LON").value_or(0);
  point.alt = attributes.number("ALT");
  for (const xmlNode* child : context.children(node)) {
    context.unexpected_child(node, child, "nothing (POINT is empty)");
  }
  return point;
}

}  // namespace

bool is_primitive_element(const xmlNode* node) {
  std::string_view name = element_name(node);
  return name == "TRAVEL" || name == "TRACK";
}

ast::Primitive read_primitive(ReadContext& context, const xmlNode* node) {
  ast::Primitive primitive;
  primitive.location = context.where(node);
  primitive.behavior = element_name(node) == "TRACK" ? ir::Behavior::Track : ir::Behavior::Travel;
  AttributeReader attributes(context, node,
                             {{"DIMENSION", true}, {"REFERENCE", true}, {"RADIUS", false},
                              {"WIDTH", false}, {"SIGNAL", false}});
  primitive.dimension =
      attributes.choice<int>("DIMENSION", parse_dimension, "a dimension", "one of 0, 1, 2")
          .value_or(0);
  attributes.choice<std::string_view>("REFERENCE", parse_reference, "a reference frame",
                                      "INERTIAL");
  primitive.radius = attributes.number("RADIUS");
  primitive.width = attributes.number("WIDTH");
  primitive.at_signal = attributes.optional_ref("SIGNAL");
  for (const xmlNode* child : context.children(node)) {
    if (element_name(child) == "POINT") {
      primitive.points.push_back(read_point(context, child));
    } else {
      context.unexpected_child(node, child, "POINT");
    }
  }
  if (primitive.points.empty() && !primitive.at_signal) {
    context.error(node, fmt::format("{} has no POINT; it needs at least one (or SIGNAL, docs/SEMANTICS.md section 10)", tag(node)));
  }
  return primitive;
}

void write_primitive(XmlEmitter& out, const ast::Primitive& primitive) {
  XmlAttributes attributes{{"DIMENSION", std::to_string(primitive.dimension)},
                           {"REFERENCE", primitive.reference}};
  if (primitive.radius) attributes.emplace_back("RADIUS", format_number(*primitive.radius));
  if (primitive.width) attributes.emplace_back("WIDTH", format_number(*primitive.width));
  if (primitive.at_signal) attributes.emplace_back("SIGNAL", primitive.at_signal->text);
  std::string_view name = ir::to_string(primitive.behavior);
  if (primitive.points.empty()) {
    out.empty(name, attributes);
    return;
  }
  out.open(name, attributes);
  for (const ast::Point& point : primitive.points) {
    XmlAttributes coordinates{{"LAT", format_number(point.lat)},
                              {"LON", format_number(point.lon)}};
    if (point.alt) coordinates.emplace_back("ALT", format_number(*point.alt));
    out.empty("POINT", coordinates);
  }
  out.close(name);
}

}  // namespace csl::frontend::xml_detail
