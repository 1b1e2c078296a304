// cslexp: a thin main over csl_experiment (experiment/cli.h).
#include <iostream>

#include "experiment/cli.h"

int main(int argc, char** argv) {
  return csl::experiment::run_cslexp(argc, argv, std::cout, std::cerr);
}
