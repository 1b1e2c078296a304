// csl_generate_controller MISSIONS FILE: writes the benchmarks' generated controller of
// MISSIONS missions to FILE, in XML when FILE ends in .xml, else in the text syntax
// (docs/PERFORMANCE.md: the 100,000-mission files checked by cslc and loaded by cslrun).
#include <charconv>
#include <cstdio>
#include <fstream>
#include <string>
#include <string_view>

#include "bench/frontend/generated_controller.h"

int main(int argc, char** argv) {
  int missions = 0;
  const std::string_view count = argc == 3 ? argv[1] : "";
  const auto [end, error] = std::from_chars(count.data(), count.data() + count.size(), missions);
  if (argc != 3 || error != std::errc() || end != count.data() + count.size() || missions < 1) {
    std::fputs("usage: csl_generate_controller MISSIONS FILE(.xml|.csl)\n", stderr);
    return 2;
  }
  const std::string path = argv[2];
  const bool xml = path.size() >= 4 && path.substr(path.size() - 4) == ".xml";
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out << csl::bench::generated_text(missions, xml ? csl::frontend::Syntax::Xml
                                                  : csl::frontend::Syntax::Text);
  out.flush();
  if (!out) {
    std::fprintf(stderr, "csl_generate_controller: cannot write '%s'\n", path.c_str());
    return 1;
  }
  return 0;
}
