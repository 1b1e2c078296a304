#include "bench/frontend/generated_controller.h"

#include "frontend/text/text_printer.h"
#include "frontend/xml/xml_writer.h"

namespace csl::bench {

ast::Document generate(int missions) {
  ast::MclDocument mcl;
  auto ref = [](std::string s) { return ast::Ref{std::move(s), {}}; };
  for (int i = 0; i < missions; ++i) {
    ast::Mission m;
    m.mid = ref("m" + std::to_string(i));
    ast::Primitive p;
    p.points.push_back(ast::Point{35.0 + (i % 1000) * 1e-3, -120.0 - (i / 1000) * 1e-3, {}, {}});
    m.primitive = p;
    mcl.elements.push_back({m});
    if (i + 1 < missions) {
      std::string t = "t" + std::to_string(i);
      mcl.elements.push_back({ast::Transition{ref(t), {}}});
      ast::InputArc in;
      in.id = ref("i" + std::to_string(i));
      in.mission = m.mid;
      in.transition = ref(t);
      in.condition.test = ast::StatusCondition{ir::TaskStatus::Done, ir::Scope::Task};
      mcl.elements.push_back({in});
      mcl.elements.push_back({ast::OutputArc{ref("o" + std::to_string(i)), ref(t),
                                             ref("m" + std::to_string(i + 1)), {}}});
    }
    mcl.elements.push_back({ast::Token{m.mid, ref("k" + std::to_string(i)), {}}});
  }
  return ast::Document{mcl};
}

std::string generated_text(int missions, frontend::Syntax syntax) {
  ast::Document document = generate(missions);
  return syntax == frontend::Syntax::Xml ? frontend::write_xml(document)
                                         : frontend::write_text(document);
}

}  // namespace csl::bench
