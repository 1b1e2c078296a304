#include "editor/lsp_features.h"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <set>
#include <utility>

#include "editor/format.h"
#include "editor/text_edits.h"
#include "frontend/load.h"
#include "frontend/text/text_printer.h"

namespace csl::editor {
namespace {

using nlohmann::json;

// The text syntax's reserved words (docs/SYNTAX.md, "Words").
constexpr std::array<std::string_view, 37> kKeywords = {
    "mcl",    "rpl",    "mission", "transition", "iarc",   "oarc",  "token",    "task",  "visit",
    "sweep",  "loiter", "patrol",  "point",      "line",   "area",  "alt",      "radius", "width",
    "reference", "when", "scope",  "timer",      "remove", "one",   "all",      "todo",  "assigned",
    "done",   "cancelled", "in",   "add",        "into",   "delete", "update", "signal", "at", "clear"};

bool is_keyword(std::string_view word) {
  return std::find(kKeywords.begin(), kKeywords.end(), word) != kKeywords.end();
}

// Byte column (0-based) <-> protocol character on one line.
std::uint32_t to_character(std::string_view line, std::uint32_t byte, bool utf16) {
  if (!utf16) return byte;
  std::uint32_t units = 0;
  for (std::size_t i = 0; i < byte && i < line.size(); ++i) {
    const auto c = static_cast<unsigned char>(line[i]);
    if ((c & 0xC0u) != 0x80u) units += c >= 0xF0 ? 2 : 1;  // a lead byte; 4-byte sequences are surrogate pairs
  }
  return units;
}
std::uint32_t to_byte(std::string_view line, std::uint32_t character, bool utf16) {
  if (!utf16) return character;
  std::uint32_t units = 0;
  std::size_t i = 0;
  while (i < line.size() && units < character) {
    const auto c = static_cast<unsigned char>(line[i]);
    const std::size_t length = c < 0x80 ? 1 : c >= 0xF0 ? 4 : c >= 0xE0 ? 3 : c >= 0xC0 ? 2 : 1;
    units += length == 4 ? 2 : 1;
    i += length;
  }
  return static_cast<std::uint32_t>(std::min(i, line.size()));
}

json position(const FeatureContext& ctx, SourceId file, std::uint32_t line, std::uint32_t byte_column0) {
  const std::string_view text = ctx.doc.sources.file(file).line(line);
  return {{"line", line > 0 ? line - 1 : 0}, {"character", to_character(text, byte_column0, ctx.utf16)}};
}

json range_of(const FeatureContext& ctx, const Location& at, std::uint32_t length) {
  const std::uint32_t start = at.column > 0 ? at.column - 1 : 0;
  std::uint32_t end = start + length;
  if (at.column == 0) end = static_cast<std::uint32_t>(ctx.doc.sources.file(at.file).line(at.line).size());
  return {{"start", position(ctx, at.file, at.line, start)}, {"end", position(ctx, at.file, at.line, end)}};
}

json range_of(const FeatureContext& ctx, const Occurrence& o) { return range_of(ctx, o.location, o.length); }

const std::string& uri_of(const FeatureContext& ctx, SourceId file) {
  return file == ctx.doc.file ? ctx.uri : ctx.controller_uri;
}

json location_of(const FeatureContext& ctx, const Occurrence& o) {
  return {{"uri", uri_of(ctx, o.location.file)}, {"range", range_of(ctx, o)}};
}

// The occurrence under the request's position, if any.
const Occurrence* at_position(const FeatureContext& ctx, const json& params) {
  const std::uint32_t line = params.at("position").at("line").get<std::uint32_t>() + 1;
  const std::uint32_t character = params.at("position").at("character").get<std::uint32_t>();
  const std::uint32_t column = to_byte(ctx.doc.sources.file(ctx.doc.file).line(line), character, ctx.utf16) + 1;
  return ctx.doc.index.occurrence_at(ctx.doc.file, line, column);
}

// An id a rename may write bare in both syntaxes: an identifier or a number (as the
// text syntax reads them, docs/SYNTAX.md "Words"), not a keyword.
bool valid_new_id(const std::string& id) {
  if (id.empty()) return false;
  auto letter = [](char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_'; };
  auto digit = [](char c) { return c >= '0' && c <= '9'; };
  if (letter(id[0])) {
    return std::all_of(id.begin(), id.end(), [&](char c) { return letter(c) || digit(c); }) && !is_keyword(id);
  }
  std::size_t i = id[0] == '+' || id[0] == '-' ? 1 : 0;
  std::size_t digits = 0;
  while (i < id.size() && digit(id[i])) ++i, ++digits;
  if (i < id.size() && id[i] == '.') {
    ++i;
    while (i < id.size() && digit(id[i])) ++i, ++digits;
  }
  if (digits == 0) return false;
  if (i < id.size() && (id[i] == 'e' || id[i] == 'E')) {
    ++i;
    if (i < id.size() && (id[i] == '+' || id[i] == '-')) ++i;
    std::size_t exponent = 0;
    while (i < id.size() && digit(id[i])) ++i, ++exponent;
    if (exponent == 0) return false;
  }
  return i == id.size();
}


// LSP SymbolKind / CompletionItemKind / semantic token type for a declaration.
int symbol_kind(const Declaration& d) {
  switch (d.kind) {
    case ir::ElementKind::Mission: return std::get<ast::Mission>(d.element->node).is_primitive() ? 12 : 3;
    case ir::ElementKind::Transition: return 24;
    case ir::ElementKind::InputArc:
    case ir::ElementKind::OutputArc: return 25;
    case ir::ElementKind::Token: return 19;
    case ir::ElementKind::Task: return 13;
  }
  return 13;
}

enum TokenType : std::uint32_t { kKeyword, kComment, kString, kNumber, kVariable, kFunction, kEvent, kOperator, kNamespace };
constexpr std::array<std::string_view, 9> kTokenTypes = {"keyword",  "comment",  "string",   "number",   "variable",
                                                         "function", "event",    "operator", "namespace"};

std::uint32_t token_type(const Declaration& d) {
  switch (d.kind) {
    case ir::ElementKind::Mission: return std::get<ast::Mission>(d.element->node).is_primitive() ? kFunction : kNamespace;
    case ir::ElementKind::Transition: return kEvent;
    case ir::ElementKind::InputArc:
    case ir::ElementKind::OutputArc: return kOperator;
    case ir::ElementKind::Token:
    case ir::ElementKind::Task: return kVariable;
  }
  return kVariable;
}

}  // namespace

json semantic_tokens_legend() {
  json types = json::array();
  for (std::string_view t : kTokenTypes) types.push_back(t);
  return {{"tokenTypes", types}, {"tokenModifiers", json::array({"declaration"})}};
}

std::string uri_to_path(const std::string& uri) {
  std::string path = uri.rfind("file://", 0) == 0 ? uri.substr(7) : uri;
  std::string out;
  for (std::size_t i = 0; i < path.size(); ++i) {
    if (path[i] == '%' && i + 2 < path.size() && std::isxdigit(static_cast<unsigned char>(path[i + 1])) != 0 &&
        std::isxdigit(static_cast<unsigned char>(path[i + 2])) != 0) {
      out += static_cast<char>(std::stoi(path.substr(i + 1, 2), nullptr, 16));
      i += 2;
    } else {
      out += path[i];
    }
  }
  return out;
}

std::string path_to_uri(const std::string& path) {
  std::string out = "file://";
  for (char c : path) {
    const auto b = static_cast<unsigned char>(c);
    if (std::isalnum(b) != 0 || c == '/' || c == '-' || c == '_' || c == '.' || c == '~') {
      out += c;
    } else {
      out += fmt::format("%{:02X}", b);
    }
  }
  return out;
}

bool apply_content_change(std::string& text, const json& change, bool utf16) {
  const std::string replacement = change.at("text").get<std::string>();
  if (!change.contains("range")) {
    text = replacement;
    return true;
  }
  auto offset = [&](const json& pos) -> std::optional<std::size_t> {
    const auto line = pos.at("line").get<std::uint32_t>();
    std::size_t start = 0;
    for (std::uint32_t l = 0; l < line; ++l) {
      start = text.find('\n', start);
      if (start == std::string::npos) return std::nullopt;
      ++start;
    }
    std::size_t end = text.find('\n', start);
    if (end == std::string::npos) end = text.size();
    const std::string_view line_text(text.data() + start, end - start);
    return start + to_byte(line_text, pos.at("character").get<std::uint32_t>(), utf16);
  };
  const std::optional<std::size_t> from = offset(change["range"].at("start"));
  const std::optional<std::size_t> to = offset(change["range"].at("end"));
  if (!from || !to || *to < *from) return false;
  text.replace(*from, *to - *from, replacement);
  return true;
}

json lsp_diagnostics(const FeatureContext& ctx) { return lsp_diagnostics(ctx, ctx.doc.diagnostics); }

json lsp_diagnostics(const FeatureContext& ctx, const std::vector<Diagnostic>& diagnostics) {
  json out = json::array();
  for (const Diagnostic& d : diagnostics) {
    if (d.location.known() && d.location.file != ctx.doc.file) continue;
    Location at = d.location;
    if (!at.known()) at = Location{ctx.doc.file, 1, 1};
    at.file = ctx.doc.file;
    const std::uint32_t length = id_extent(ctx.doc.sources.file(ctx.doc.file).line(at.line), at.column).second;
    json item = {{"range", range_of(ctx, at, std::max<std::uint32_t>(length, 1))},
                 {"severity", d.severity == Severity::Error ? 1 : d.severity == Severity::Warning ? 2 : 3},
                 {"source", "cslc"},
                 {"message", d.message}};
    if (!d.code.empty()) item["code"] = d.code;
    json related = json::array();
    for (const DiagnosticNote& note : d.notes) {
      if (!note.location.known() || (note.location.file != ctx.doc.file && note.location.file != ctx.doc.controller_file)) {
        continue;
      }
      related.push_back({{"location", {{"uri", uri_of(ctx, note.location.file)}, {"range", range_of(ctx, note.location, 1)}}},
                         {"message", note.message}});
    }
    if (!related.empty()) item["relatedInformation"] = related;
    out.push_back(std::move(item));
  }
  return out;
}

json hover(const FeatureContext& ctx, const json& params) {
  const Occurrence* o = at_position(ctx, params);
  if (o == nullptr) return nullptr;
  std::optional<std::string> text = ctx.doc.index.describe(o->space, o->id);
  if (!text) text = fmt::format("unknown {} id {}", o->space == IdSpace::Task ? "task" : "element", o->id);
  return {{"contents", {{"kind", "markdown"}, {"value", *text}}}, {"range", range_of(ctx, *o)}};
}

json definition(const FeatureContext& ctx, const json& params) {
  const Occurrence* o = at_position(ctx, params);
  if (o == nullptr) return nullptr;
  const Declaration* d = ctx.doc.index.declaration(o->space, o->id);
  if (d == nullptr) return nullptr;
  return location_of(ctx, ctx.doc.index.occurrence(d->occurrence));
}

json references(const FeatureContext& ctx, const json& params) {
  const Occurrence* o = at_position(ctx, params);
  json out = json::array();
  if (o == nullptr) return out;
  const bool declarations = params.contains("context") && params["context"].value("includeDeclaration", true);
  for (const Occurrence* each : ctx.doc.index.occurrences(o->space, o->id)) {
    if (each->declaration && !declarations) continue;
    out.push_back(location_of(ctx, *each));
  }
  return out;
}

json rename(const FeatureContext& ctx, const json& params) {
  const Occurrence* o = at_position(ctx, params);
  if (o == nullptr) throw FeatureError("there is no id here to rename");
  const std::string new_id = params.at("newName").get<std::string>();
  if (!valid_new_id(new_id)) {
    throw FeatureError(fmt::format("cannot rename {} to '{}': not a valid id (write an identifier or a number, "
                                   "not a keyword)",
                                   o->id, new_id));
  }
  if (new_id == o->id) return {{"changes", json::object()}};
  if (const Declaration* clash = ctx.doc.index.declaration(o->space, new_id)) {
    const Occurrence& at = ctx.doc.index.occurrence(clash->occurrence);
    throw FeatureError(fmt::format("cannot rename {} to {}: {} {} already exists (line {})", o->id, new_id,
                                   frontend::text_keyword(clash->kind), new_id, at.location.line));
  }
  json changes = json::object();
  for (const Occurrence* each : ctx.doc.index.occurrences(o->space, o->id)) {
    if (each->length == 0) continue;
    changes[uri_of(ctx, each->location.file)].push_back({{"range", range_of(ctx, *each)}, {"newText", new_id}});
  }
  return {{"changes", changes}};
}

json document_symbols(const FeatureContext& ctx) {
  json out = json::array();
  const SymbolIndex& index = ctx.doc.index;
  // Declarations of this document in order; children nest under their composite.
  std::map<std::string, json*> composites;
  std::vector<std::unique_ptr<json>> nodes;
  std::vector<std::pair<std::optional<std::string>, json*>> order;
  for (const Declaration& d : index.declarations()) {
    const Occurrence& o = index.occurrence(d.occurrence);
    if (o.location.file != ctx.doc.file) continue;
    std::string detail;
    if (const auto* m = std::get_if<ast::Mission>(&d.element->node)) {
      detail = m->name ? *m->name : std::string();
    }
    const Location start = d.element->location();
    json selection = range_of(ctx, o);
    json range = {{"start", position(ctx, start.file, start.line, start.column > 0 ? start.column - 1 : 0)},
                  {"end", selection["end"]}};
    if (start.line != o.location.line || start.column > o.location.column) range = selection;
    nodes.push_back(std::make_unique<json>(json{{"name", fmt::format("{} {}", frontend::text_keyword(d.kind), d.id)},
                                                {"detail", detail},
                                                {"kind", symbol_kind(d)},
                                                {"range", range},
                                                {"selectionRange", selection},
                                                {"children", json::array()}}));
    order.emplace_back(d.parent, nodes.back().get());
    if (d.kind == ir::ElementKind::Mission) composites.try_emplace(d.id, nodes.back().get());
  }
  // Build bottom-up so that each child is complete when it is copied into its parent.
  for (auto it = order.rbegin(); it != order.rend(); ++it) {
    auto parent = it->first ? composites.find(*it->first) : composites.end();
    if (parent != composites.end() && parent->second != it->second) {
      auto& children = (*parent->second)["children"];
      children.insert(children.begin(), *it->second);
      // a child's own range must stay inside its parent's: widen the parent to it
      json& prange = (*parent->second)["range"];
      const json& crange = (*it->second)["range"];
      if (crange["end"]["line"] > prange["end"]["line"]) prange["end"] = crange["end"];
    }
  }
  for (auto& [parent, node] : order) {
    if (!parent || !composites.contains(*parent)) out.push_back(*node);
  }
  return out;
}

json formatting(const FeatureContext& ctx) {
  json out = json::array();
  Diagnostics diagnostics;
  std::optional<std::string> formatted = format_source(ctx.doc.sources, ctx.doc.file, diagnostics);
  if (!formatted) return out;  // it does not parse: the diagnostics say why
  const std::string_view before = ctx.doc.sources.file(ctx.doc.file).text();
  for (const LineEdit& edit : line_edits(before, *formatted)) {
    out.push_back({{"range",
                    {{"start", {{"line", edit.first_line}, {"character", 0}}},
                     {"end", {{"line", edit.end_line}, {"character", 0}}}}},
                   {"newText", edit.text}});
  }
  return out;
}

json completion(const FeatureContext& ctx) {
  json items = json::array();
  const bool xml = frontend::detect_syntax(ctx.doc.sources.file(ctx.doc.file).path(),
                                           ctx.doc.sources.file(ctx.doc.file).text()) == frontend::Syntax::Xml;
  if (!xml) {
    for (std::string_view keyword : kKeywords) items.push_back({{"label", keyword}, {"kind", 14}});
  }
  std::set<std::pair<IdSpace, std::string>> seen;
  for (const Declaration& d : ctx.doc.index.declarations()) {
    if (!seen.insert({d.space, d.id}).second) continue;
    items.push_back({{"label", d.id},
                     {"kind", d.kind == ir::ElementKind::Mission ? 9 : d.kind == ir::ElementKind::Transition ? 23 : 6},
                     {"detail", fmt::format("{} {}", frontend::text_keyword(d.kind), d.id)}});
  }
  return {{"isIncomplete", false}, {"items", items}};
}

json semantic_tokens(const FeatureContext& ctx, std::uint32_t first_line, std::uint32_t last_line) {
  std::vector<std::uint32_t> data;  // converted once at the end: a json array per number is slow
  const SourceFile& file = ctx.doc.sources.file(ctx.doc.file);
  if (frontend::detect_syntax(file.path(), file.text()) == frontend::Syntax::Xml) return {{"data", json::array()}};
  std::uint32_t previous_line = 0, previous_start = 0;
  auto emit = [&](std::uint32_t line, std::uint32_t byte_start, std::uint32_t byte_length, std::uint32_t type,
                  std::uint32_t modifiers) {
    const std::string_view text = file.line(line + 1);
    const std::uint32_t start = to_character(text, byte_start, ctx.utf16);
    const std::uint32_t length = to_character(text, byte_start + byte_length, ctx.utf16) - start;
    if (length == 0) return;
    const std::uint32_t delta_line = line - previous_line;
    data.push_back(delta_line);
    data.push_back(delta_line == 0 ? start - previous_start : start);
    data.push_back(length);
    data.push_back(type);
    data.push_back(modifiers);
    previous_line = line;
    previous_start = start;
  };
  bool in_block = false;  // inside a /* */ comment that began on an earlier line
  bool previous_signal = false;  // the last word scanned was the keyword `signal`
  for (std::uint32_t l = 1; l <= file.line_count() && l - 1 <= last_line; ++l) {
    const std::string_view line = file.line(l);
    // Lines before the range are scanned only for the comment that may span into it.
    const bool visible = l - 1 >= first_line;
    std::size_t i = 0;
    while (i < line.size()) {
      const char c = line[i];
      if (in_block) {
        std::size_t end = line.find("*/", i);
        const std::size_t stop = end == std::string_view::npos ? line.size() : end + 2;
        if (visible) emit(l - 1, static_cast<std::uint32_t>(i), static_cast<std::uint32_t>(stop - i), kComment, 0);
        in_block = end == std::string_view::npos;
        i = stop;
      } else if (c == '/' && i + 1 < line.size() && line[i + 1] == '/') {
        if (visible) emit(l - 1, static_cast<std::uint32_t>(i), static_cast<std::uint32_t>(line.size() - i), kComment, 0);
        i = line.size();
      } else if (c == '/' && i + 1 < line.size() && line[i + 1] == '*') {
        in_block = true;
      } else if (c == '"' || std::isalnum(static_cast<unsigned char>(c)) != 0 || c == '_' || c == '-' || c == '+' ||
                 c == '.') {
        const std::uint32_t length = std::max<std::uint32_t>(id_extent(line, static_cast<std::uint32_t>(i + 1)).second, 1);
        if (!visible) {
          i += length;
          continue;
        }
        const std::string_view word = line.substr(i, length);
        const bool after_signal = std::exchange(previous_signal, word == "signal");
        const Occurrence* o = ctx.doc.index.occurrence_at(ctx.doc.file, l, static_cast<std::uint32_t>(i + 1));
        if (o != nullptr && o->location.column == i + 1) {
          const Declaration* d = ctx.doc.index.declaration(o->space, o->id);
          emit(l - 1, static_cast<std::uint32_t>(i), length, d != nullptr ? token_type(*d) : kVariable,
               o->declaration ? 1 : 0);
        } else if (c == '"') {
          emit(l - 1, static_cast<std::uint32_t>(i), length, kString, 0);
        } else if (is_keyword(word)) {
          emit(l - 1, static_cast<std::uint32_t>(i), length, kKeyword, 0);
        } else if (after_signal) {  // `when signal NAME`, `at signal NAME`: a signal's name
          emit(l - 1, static_cast<std::uint32_t>(i), length, kVariable, 0);
        } else if (std::isalpha(static_cast<unsigned char>(c)) == 0 && c != '_') {
          emit(l - 1, static_cast<std::uint32_t>(i), length, kNumber, 0);
        }
        i += length;
      } else {
        ++i;
      }
    }
  }
  return {{"data", data}};
}

}  // namespace csl::editor
