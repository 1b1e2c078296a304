// cslexp: the main over driver/cslexp; table2 --transport dds starts the cslfleet built
// beside it (or in the build tree's tools/cslfleet, else the one on PATH).
#include <filesystem>
#include <iostream>

#include "driver/command_line.h"
#include "driver/cslexp/cslexp.h"

int main(int argc, char** argv) {
  std::error_code ec;
  const std::filesystem::path self = std::filesystem::read_symlink("/proc/self/exe", ec);
  std::string fleet = "cslfleet";
  for (const char* relative : {"cslfleet", "../cslfleet/cslfleet"}) {
    const std::filesystem::path candidate = self.parent_path() / relative;
    if (!ec && std::filesystem::exists(candidate, ec)) {
      fleet = candidate.lexically_normal().string();
      break;
    }
  }
  return csl::driver::run_main("cslexp", std::cerr, [&] {
    return csl::driver::run_cslexp(argc, argv, std::cout, std::cerr, fleet);
  });
}
