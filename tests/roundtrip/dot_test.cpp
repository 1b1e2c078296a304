// The Graphviz drawing: the paper's marks and labels are there, and dot accepts it.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "frontend/dot/dot_writer.h"
#include "frontend/load.h"
#include "tests/common/temp_dir.h"

namespace csl {
namespace {

std::string dot_of(const std::string& example) {
  SourceManager sources;
  Diagnostics diagnostics;
  auto document = frontend::load(sources, std::string(CSL_SOURCE_DIR) + "/examples/" + example,
                                 diagnostics);
  EXPECT_TRUE(document);
  return frontend::write_dot(std::get<ast::MclDocument>(document->body));
}

TEST(Dot, MissionBoxesListTasksWithTokenMarks) {
  std::string dot = dot_of("fig3-sequencing.xml");
  EXPECT_NE(dot.find("&#9679; Task 33"), std::string::npos);  // filled: holds a token
  EXPECT_NE(dot.find("&#9675; Task 1<"), std::string::npos);  // empty: no token
  EXPECT_NE(dot.find("visit point"), std::string::npos);
  EXPECT_NE(dot.find("xlabel=\"Transition 4\""), std::string::npos);
}

TEST(Dot, ArcsAreLabelledWithConditionAndAction) {
  std::string dot = dot_of("fig5-constrained-concurrency.xml");
  EXPECT_NE(dot.find("\"m:1\" -> \"t:T1\" [label=\"onStatus=done (mission)\\nremove(all)\"]"),
            std::string::npos);
  EXPECT_NE(dot.find("\"t:T1\" -> \"m:2\""), std::string::npos);
  dot = dot_of("fig6-repeated-script.xml");
  EXPECT_NE(dot.find("timer 300 s\\nremove(all)"), std::string::npos);
}

TEST(Dot, GraphvizAcceptsEveryExample) {
  if (std::system("command -v dot >/dev/null 2>&1") != 0) GTEST_SKIP() << "graphviz not installed";
  const test::TempDir dir("csl-dot-test");
  for (const char* example : {"fig2-concurrent.xml", "fig3-sequencing.xml",
                              "fig5-constrained-concurrency.xml", "fig6-repeated-script.xml"}) {
    const std::string file = dir.write("graph.dot", dot_of(example));
    std::string command = "dot -Tsvg " + file + " -o /dev/null 2>&1";
    EXPECT_EQ(std::system(command.c_str()), 0) << example;
  }
}

}  // namespace
}  // namespace csl
