// cslexp: the main over driver/cslexp.
#include <iostream>

#include "driver/command_line.h"
#include "driver/cslexp/cslexp.h"

int main(int argc, char** argv) {
  return csl::driver::run_main("cslexp", std::cerr, [&] {
    return csl::driver::run_cslexp(argc, argv, std::cout, std::cerr);
  });
}
