// Generated documents (fixed seeds): canonical output validates against the DTD with
// xmllint, reads back, and is a fixed point of write(read(.)).
#include <gtest/gtest.h>

#include <random>

#include "frontend/xml/xml_writer.h"
#include "xml_test_support.h"

namespace csl::frontend::testing {
namespace {

class Generator {
 public:
  explicit Generator(unsigned seed) : random_(seed) {}

  ast::Document document() {
    if (chance(0.3)) return ast::Document{rpl()};
    ast::MclDocument mcl;
    int n = below(8);
    for (int i = 0; i < n; ++i) mcl.elements.push_back(element(0, true));
    return ast::Document{mcl};
  }

 private:
  int below(int n) { return std::uniform_int_distribution<int>(0, n - 1)(random_); }
  bool chance(double p) { return std::bernoulli_distribution(p)(random_); }
  double number() {
    static constexpr double values[] = {0, 1, -1, 0.1, 35.7163, -120.7679, 1e-7, 12345.678, 1e21, 90};
    return values[below(10)];
  }
  ast::Ref ref() {
    static constexpr const char* texts[] = {"7", "m1", "a & b", "<t>", "x\"y", "caf\xc3\xa9", "t-2", "id 3"};
    return ast::Ref{texts[below(8)], {}};
  }

  ast::Primitive primitive() {
    ast::Primitive p;
    p.behavior = chance(0.5) ? ir::Behavior::Travel : ir::Behavior::Track;
    p.dimension = below(3);
    if (chance(0.3)) p.radius = number();
    if (chance(0.3)) p.width = number();
    if (chance(0.1)) {  // `at signal`: no points
      p.at_signal = ref();
      return p;
    }
    int n = 1 + below(4);
    for (int i = 0; i < n; ++i) {
      ast::Point point{number(), number(), std::nullopt, {}};
      if (chance(0.4)) point.alt = number();
      p.points.push_back(point);
    }
    return p;
  }

  ast::Mission mission(int depth) {
    ast::Mission m;
    m.mid = ref();
    if (chance(0.3)) m.name = "mission " + std::to_string(below(100));
    if (depth > 3 || chance(0.6)) {
      m.primitive = primitive();
    } else {
      int n = below(6);
      for (int i = 0; i < n; ++i) m.children.push_back(element(depth + 1, false));
    }
    return m;
  }

  ast::InputArc input_arc() {
    ast::InputArc arc{ref(), ref(), ref(), {}, {}, false, false, {}};
    if (chance(0.5)) {
      arc.condition.test = ast::StatusCondition{static_cast<ir::TaskStatus>(below(4)),
                                                static_cast<ir::Scope>(below(2))};
    } else if (chance(0.6)) {
      arc.condition.test = ast::TimerCondition{number()};
    } else {
      arc.condition.test = ast::SignalCondition{ref()};
      arc.clear_signal = chance(0.5);
    }
    arc.action = static_cast<ir::RemoveAction>(below(2));
    arc.action_written = true;
    return arc;
  }

  ast::Element element(int depth, bool top) {
    switch (below(top ? 6 : 4)) {
      case 0: return ast::Element{mission(depth)};
      case 1: return ast::Element{ast::Transition{ref(), {}}};
      case 2: return ast::Element{input_arc()};
      case 3: return ast::Element{ast::OutputArc{ref(), ref(), ref(), {}}};
      case 4: return ast::Element{ast::Token{ref(), ref(), {}}};
      default: return ast::Element{ast::Task{ref(), ref(), {}}};
    }
  }

  ast::RplProgram rpl() {
    ast::RplProgram program;
    int n = below(6);
    for (int i = 0; i < n; ++i) {
      switch (below(3)) {
        case 0: {
          ast::AddCommand add{std::nullopt, element(0, true), {}};
          if (chance(0.5)) add.parent = ref();
          program.commands.push_back(ast::Command{add});
          break;
        }
        case 1: {
          ast::DeleteCommand remove{ref(), std::nullopt, {}};
          if (chance(0.5)) remove.kind = static_cast<ir::ElementKind>(below(6));
          program.commands.push_back(ast::Command{remove});
          break;
        }
        default: {
          ast::UpdateCommand update;
          if (chance(0.5)) {
            ast::InputArc arc = input_arc();
            update.target = arc.id;
            update.replacement = arc;
          } else {
            ast::Mission m;
            m.mid = ref();
            m.primitive = primitive();
            update.target = m.mid;
            update.replacement = m;
          }
          program.commands.push_back(ast::Command{update});
        }
      }
    }
    return program;
  }

  std::mt19937 random_;
};

TEST(GeneratedXml, CanonicalOutputIsValidAndAFixedPoint) {
  for (unsigned seed = 1; seed <= 60; ++seed) {
    ast::Document document = Generator(seed).document();
    std::string once = write_xml(document);
    EXPECT_EQ(xmllint_errors(once), std::string{}) << "seed " << seed << "\n" << once;
    ReadResult r = read_text(once);
    ASSERT_TRUE(r.document) << "seed " << seed << "\n" << once << r.all_messages();
    EXPECT_EQ(write_xml(*r.document), once) << "seed " << seed;
  }
}

TEST(GeneratedXml, DeepAstIsWrittenWithoutRecursion) {
  // Deeper than XML can read back (libxml2 stops at 256): the writer is iterative. (Not
  // much deeper: each line is indented, so the output grows with the square of the depth.)
  ast::Mission innermost;
  innermost.mid.text = "leaf";
  ast::Mission current = innermost;
  for (int i = 0; i < 2000; ++i) {
    ast::Mission outer;
    outer.mid.text = "m";
    outer.children.push_back(ast::Element{std::move(current)});
    current = std::move(outer);
  }
  ast::MclDocument mcl;
  mcl.elements.push_back(ast::Element{std::move(current)});
  ast::Document document{std::move(mcl)};
  std::string out = write_xml(document);
  EXPECT_NE(out.find("<MISSION mid=\"leaf\"/>"), std::string::npos);
  // Dismantle iteratively: the AST's own destructor is recursive.
  auto& top = std::get<ast::MclDocument>(document.body).elements;
  std::vector<ast::Element> pending = std::move(top);
  while (!pending.empty()) {
    ast::Element e = std::move(pending.back());
    pending.pop_back();
    if (auto* m = std::get_if<ast::Mission>(&e.node)) {
      for (auto& child : m->children) pending.push_back(std::move(child));
      m->children.clear();
    }
  }
}

}  // namespace
}  // namespace csl::frontend::testing
