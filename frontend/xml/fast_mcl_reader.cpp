#include "frontend/xml/fast_mcl_reader.h"

#include <libxml/parserInternals.h>

#include <array>
#include <initializer_list>
#include <string_view>
#include <utility>
#include <vector>

#include "frontend/xml/libxml_ptr.h"
#include "frontend/xml/limits.h"
#include "frontend/xml/source_positions.h"
#include "support/numbers.h"

namespace csl::frontend::xml_detail {
namespace {

enum class Kind : std::uint8_t { Mcl, Mission, Primitive, Point, Transition, Iarc, Condition, Action, Oarc, Token, Task };

bool is_empty(Kind k) { return k != Kind::Mcl && k != Kind::Mission && k != Kind::Primitive && k != Kind::Iarc; }

std::string_view view(const xmlChar* s) { return s != nullptr ? reinterpret_cast<const char*>(s) : ""; }

struct Spec {
  std::string_view name;
  bool required = false;
};

struct GiveUp {};  // thrown by the element handlers, caught in the SAX callbacks

class Reader {
 public:
  Reader(const SourceFile& source, SourceId file, const XmlLimits& limits)
      : source_(source), file_(file), limits_(limits) {}

  std::optional<ast::Document> run() {
    std::string_view text = source_.text();
    // Entity and character references, comments, CDATA and the DOCTYPE: the full path.
    if (text.size() > limits_.max_bytes || text.find('&') != std::string_view::npos ||
        text.find("<!") != std::string_view::npos) {
      return std::nullopt;
    }
    std::size_t root_children = 0;
    scan_start_tags(text, tags_, attributes_, &root_children);
    ParserCtxtPtr ctxt(xmlNewParserCtxt());
    if (!ctxt) return std::nullopt;
    ctxt_ = ctxt.get();
    xmlSAXHandler handler{};
    handler.initialized = XML_SAX2_MAGIC;
    handler.startElementNs = on_start;
    handler.endElementNs = on_end;
    handler.characters = on_text;
    handler.ignorableWhitespace = on_text;
    handler.cdataBlock = on_text_give_up;
    handler.comment = on_comment;
    handler.processingInstruction = on_pi;
    handler.reference = on_reference;
    handler.internalSubset = on_subset;
    handler.externalSubset = on_subset;
    handler.serror = on_parser_error;
    *ctxt->sax = handler;
    ctxt->_private = this;
    ErrorHandlerGuard guard(this, on_error);
    doc_.elements.reserve(root_children);
    // Deeper than libxml2's own limit: HUGE, and on_start stops at the limit (limits.h).
    const int huge = limits_.max_depth > static_cast<std::size_t>(kMaxXmlNesting) ? XML_PARSE_HUGE : 0;
    DocPtr doc(xmlCtxtReadMemory(ctxt.get(), text.data(), static_cast<int>(text.size()),
                                 source_.path().c_str(), nullptr,
                                 XML_PARSE_NONET | XML_PARSE_BIG_LINES | huge));
    if (failed_ || doc || !ctxt->wellFormed || ctxt->standalone == 1 || !stack_.empty() || !seen_root_ ||
        next_tag_ != tags_.size()) {
      return std::nullopt;
    }
    return ast::Document{std::move(doc_)};
  }

 private:
  static Reader& of(void* ctx) { return *static_cast<Reader*>(static_cast<xmlParserCtxtPtr>(ctx)->_private); }

  void give_up() {
    if (!failed_) xmlStopParser(ctxt_);
    failed_ = true;
  }

  // ---- SAX callbacks ----------------------------------------------------------------

  static void on_start(void* ctx, const xmlChar* localname, const xmlChar* prefix, const xmlChar* uri,
                       int nb_namespaces, const xmlChar**, int nb_attributes, int nb_defaulted,
                       const xmlChar** attributes) {
    Reader& r = of(ctx);
    if (r.failed_) return;
    try {
      if (prefix != nullptr || uri != nullptr || nb_namespaces > 0 || nb_defaulted > 0) throw GiveUp{};
      // Too deep: the full path says so (nameNr: the open ancestors).
      if (static_cast<std::size_t>(static_cast<xmlParserCtxtPtr>(ctx)->nameNr) + 1 > r.limits_.max_depth) {
        throw GiveUp{};
      }
      r.start(view(localname), nb_attributes, attributes);
    } catch (const GiveUp&) {
      r.give_up();
    }
  }
  static void on_end(void* ctx, const xmlChar*, const xmlChar*, const xmlChar*) {
    Reader& r = of(ctx);
    if (r.failed_) return;
    try {
      r.end();
    } catch (const GiveUp&) {
      r.give_up();
    }
  }
  static void on_text(void* ctx, const xmlChar* ch, int len) {
    Reader& r = of(ctx);
    if (r.failed_) return;
    // White space only, and only where the DTD allows element content.
    if (r.stack_.empty() || is_empty(r.stack_.back())) return r.give_up();
    for (int i = 0; i < len; ++i) {
      if (ch[i] != ' ' && ch[i] != '\t' && ch[i] != '\r' && ch[i] != '\n') return r.give_up();
    }
  }
  static void on_text_give_up(void* ctx, const xmlChar*, int) { of(ctx).give_up(); }
  static void on_comment(void* ctx, const xmlChar*) { of(ctx).give_up(); }
  static void on_pi(void* ctx, const xmlChar*, const xmlChar*) { of(ctx).give_up(); }
  static void on_reference(void* ctx, const xmlChar*) { of(ctx).give_up(); }
  static void on_subset(void* ctx, const xmlChar*, const xmlChar*, const xmlChar*) { of(ctx).give_up(); }
  // Any error or warning: the full path reports it. The parser's channel gets the
  // context, the thread's structured handler (ErrorHandlerGuard) gets the reader.
  static void on_parser_error(void* ctx, xmlErrorPtr) { of(ctx).give_up(); }
  static void on_error(void* data, xmlErrorPtr) {
    auto* r = static_cast<Reader*>(data);
    if (r != nullptr && r->ctxt_ != nullptr) r->give_up();
  }

  // ---- positions ----------------------------------------------------------------------

  // Tags and attributes come in document order: each is searched for from the last.
  Location at(std::size_t offset) {
    last_ = source_.locate_after(file_, offset, last_);
    return last_;
  }
  Location attribute_at(std::string_view name) {
    for (std::uint32_t i = tag_->first; i < tag_->first + tag_->count; ++i) {
      if (attributes_[i].name(source_.text()) == name) return at(attributes_[i].offset);
    }
    return here_;
  }

  // ---- attributes ---------------------------------------------------------------------

  void read_attributes(int count, const xmlChar** attributes, std::initializer_list<Spec> spec) {
    if (count < 0 || static_cast<std::size_t>(count) > values_.size()) throw GiveUp{};
    count_ = static_cast<std::size_t>(count);
    for (std::size_t i = 0; i < count_; ++i) {
      const xmlChar** a = attributes + 5 * i;
      if (a[1] != nullptr) throw GiveUp{};  // prefixed
      std::string_view name = view(a[0]);
      bool known = false;
      for (const Spec& s : spec) known = known || s.name == name;
      if (!known) throw GiveUp{};
      values_[i] = {name, std::string_view(reinterpret_cast<const char*>(a[3]), static_cast<std::size_t>(a[4] - a[3]))};
    }
    for (const Spec& s : spec) {
      if (s.required && !value(s.name)) throw GiveUp{};
    }
  }
  std::optional<std::string_view> value(std::string_view name) const {
    for (std::size_t i = 0; i < count_; ++i) {
      if (values_[i].first == name) return values_[i].second;
    }
    return std::nullopt;
  }
  ast::Ref ref(std::string_view name) { return ast::Ref{std::string(*value(name)), attribute_at(name)}; }
  std::optional<double> number(std::string_view name) const {
    std::optional<std::string_view> text = value(name);
    if (!text) return std::nullopt;
    std::optional<double> parsed = parse_number(*text);
    if (!parsed) throw GiveUp{};
    return parsed;
  }
  template <typename T>
  std::optional<T> choice(std::string_view name, std::optional<T> (*parse)(std::string_view)) const {
    std::optional<std::string_view> text = value(name);
    if (!text) return std::nullopt;
    std::optional<T> parsed = parse(*text);
    if (!parsed) throw GiveUp{};
    return parsed;
  }
  static std::optional<int> parse_dimension(std::string_view text) {
    if (text == "0") return 0;
    if (text == "1") return 1;
    if (text == "2") return 2;
    return std::nullopt;
  }

  // ---- elements (what mcl_reader.cpp and primitive_xml.cpp build) --------------------

  std::vector<ast::Element>& container() { return missions_.empty() ? doc_.elements : missions_.back().children; }

  void start(std::string_view name, int count, const xmlChar** attributes) {
    if (++elements_ > limits_.max_elements) throw GiveUp{};
    if (next_tag_ >= tags_.size() || tags_[next_tag_].name(source_.text()) != name) throw GiveUp{};
    tag_ = &tags_[next_tag_++];
    here_ = at(tag_->offset);
    if (stack_.empty()) {
      if (name != "MCL" || seen_root_) throw GiveUp{};
      read_attributes(count, attributes, {});
      seen_root_ = true;
      doc_.location = here_;
      stack_.push_back(Kind::Mcl);
      return;
    }
    Kind parent = stack_.back();
    bool member = name == "TRANSITION" || name == "IARC" || name == "OARC" || name == "MISSION";
    bool primitive = name == "TRAVEL" || name == "TRACK";
    switch (parent) {
      case Kind::Mcl:
        if (!member && name != "TOKEN" && name != "TASK") throw GiveUp{};
        break;
      case Kind::Mission: {
        auto& [has_primitive, has_members] = shape_.back();
        if (has_primitive || (!member && !primitive) || (primitive && has_members)) throw GiveUp{};
        (primitive ? has_primitive : has_members) = true;
        break;
      }
      case Kind::Primitive:
        if (name != "POINT") throw GiveUp{};
        break;
      case Kind::Iarc:
        if (name == "CONDITION" ? (has_condition_ || has_action_) : (name != "ACTION" || !has_condition_ || has_action_)) {
          throw GiveUp{};
        }
        break;
      default:
        throw GiveUp{};  // EMPTY elements have no children
    }
    if (name == "MISSION") return mission(count, attributes);
    if (primitive) return travel_or_track(name, count, attributes);
    if (name == "POINT") return point(count, attributes);
    if (name == "IARC") return iarc(count, attributes);
    if (name == "CONDITION") return condition(count, attributes);
    if (name == "ACTION") return action(count, attributes);
    if (name == "TRANSITION") {
      read_attributes(count, attributes, {{"id", true}});
      container().push_back(ast::Element{ast::Transition{ref("id"), here_}});
      stack_.push_back(Kind::Transition);
    } else if (name == "OARC") {
      read_attributes(count, attributes, {{"id", true}, {"transition", true}, {"mission", true}});
      container().push_back(ast::Element{ast::OutputArc{ref("id"), ref("transition"), ref("mission"), here_}});
      stack_.push_back(Kind::Oarc);
    } else {  // TOKEN or TASK, at the top level
      read_attributes(count, attributes, {{"mid", true}, {"id", true}});
      if (name == "TOKEN") {
        doc_.elements.push_back(ast::Element{ast::Token{ref("mid"), ref("id"), here_}});
        stack_.push_back(Kind::Token);
      } else {
        doc_.elements.push_back(ast::Element{ast::Task{ref("mid"), ref("id"), here_}});
        stack_.push_back(Kind::Task);
      }
    }
  }

  void mission(int count, const xmlChar** attributes) {
    if (missions_.size() + 1 > limits_.max_depth) throw GiveUp{};
    read_attributes(count, attributes, {{"mid", true}, {"name", false}});
    ast::Mission m;
    m.location = here_;
    m.mid = ref("mid");
    if (std::optional<std::string_view> name = value("name")) m.name = std::string(*name);
    missions_.push_back(std::move(m));
    shape_.emplace_back(false, false);
    stack_.push_back(Kind::Mission);
  }

  void travel_or_track(std::string_view name, int count, const xmlChar** attributes) {
    read_attributes(count, attributes, {{"DIMENSION", true}, {"REFERENCE", true}, {"RADIUS", false}, {"WIDTH", false}});
    primitive_ = ast::Primitive{};
    primitive_.location = here_;
    primitive_.behavior = name == "TRACK" ? ir::Behavior::Track : ir::Behavior::Travel;
    primitive_.dimension = *choice<int>("DIMENSION", parse_dimension);
    if (*value("REFERENCE") != "INERTIAL") throw GiveUp{};
    primitive_.radius = number("RADIUS");
    primitive_.width = number("WIDTH");
    stack_.push_back(Kind::Primitive);
  }

  void point(int count, const xmlChar** attributes) {
    read_attributes(count, attributes, {{"LAT", true}, {"LON", true}, {"ALT", false}});
    primitive_.points.push_back(ast::Point{*number("LAT"), *number("LON"), number("ALT"), here_});
    stack_.push_back(Kind::Point);
  }

  void iarc(int count, const xmlChar** attributes) {
    read_attributes(count, attributes, {{"id", true}, {"mission", true}, {"transition", true}});
    arc_ = ast::InputArc{};
    arc_.location = here_;
    arc_.id = ref("id");
    arc_.mission = ref("mission");
    arc_.transition = ref("transition");
    has_condition_ = false;
    has_action_ = false;
    stack_.push_back(Kind::Iarc);
  }

  void condition(int count, const xmlChar** attributes) {
    read_attributes(count, attributes, {{"onStatus", false}, {"scope", false}, {"timer", false}});
    bool on_status = value("onStatus").has_value();
    bool timer = value("timer").has_value();
    if (on_status == timer || (timer && value("scope"))) throw GiveUp{};
    arc_.condition.location = here_;
    if (timer) {
      arc_.condition.test = ast::TimerCondition{*number("timer")};
    } else {
      arc_.condition.test = ast::StatusCondition{*choice<ir::TaskStatus>("onStatus", ir::parse_task_status),
                                                 choice<ir::Scope>("scope", ir::parse_scope).value_or(ir::Scope::Task)};
    }
    has_condition_ = true;
    stack_.push_back(Kind::Condition);
  }

  void action(int count, const xmlChar** attributes) {
    read_attributes(count, attributes, {{"remove", false}});
    arc_.action = choice<ir::RemoveAction>("remove", ir::parse_remove_action).value_or(ir::RemoveAction::One);
    arc_.action_written = true;
    has_action_ = true;
    stack_.push_back(Kind::Action);
  }

  void end() {
    if (stack_.empty()) throw GiveUp{};
    Kind kind = stack_.back();
    stack_.pop_back();
    switch (kind) {
      case Kind::Mission: {
        ast::Mission m = std::move(missions_.back());
        missions_.pop_back();
        shape_.pop_back();
        container().push_back(ast::Element{std::move(m)});
        break;
      }
      case Kind::Primitive:
        if (primitive_.points.empty()) throw GiveUp{};
        missions_.back().primitive = std::move(primitive_);
        break;
      case Kind::Iarc:
        if (!has_condition_) throw GiveUp{};
        container().push_back(ast::Element{std::move(arc_)});
        break;
      default:
        break;
    }
  }

  const SourceFile& source_;
  SourceId file_;
  XmlLimits limits_;
  std::vector<SourcePositions::Tag> tags_;
  std::vector<SourcePositions::Attribute> attributes_;
  xmlParserCtxtPtr ctxt_ = nullptr;
  bool failed_ = false;
  bool seen_root_ = false;
  std::size_t elements_ = 0;
  std::size_t next_tag_ = 0;
  const SourcePositions::Tag* tag_ = nullptr;
  Location here_;
  Location last_;  // the last location found (at())
  std::array<std::pair<std::string_view, std::string_view>, 8> values_{};
  std::size_t count_ = 0;

  std::vector<Kind> stack_;
  ast::MclDocument doc_;
  std::vector<ast::Mission> missions_;              // the open MISSIONs, innermost last
  std::vector<std::pair<bool, bool>> shape_;        // for each: (primitive seen, members seen)
  ast::Primitive primitive_;                        // the open TRAVEL/TRACK
  ast::InputArc arc_;                               // the open IARC
  bool has_condition_ = false;
  bool has_action_ = false;
};

}  // namespace

std::optional<ast::Document> fast_read_mcl(const SourceManager& sources, SourceId file,
                                           const XmlLimits& limits) {
  Reader reader(sources.file(file), file, limits);
  return reader.run();
}

}  // namespace csl::frontend::xml_detail
