// cslc: check, convert and draw CSL files. All the work is in the driver library.
#include <iostream>

#include "driver/cslc.h"

int main(int argc, char** argv) { return csl::driver::run_cslc(argc, argv, std::cout, std::cerr); }
