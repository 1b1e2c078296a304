#pragma once
// cslc, the CSL compiler driver: check, convert and draw MCL/RPL files. The program in
// tools/cslc is a main that calls run_cslc; tests call it in-process.
#include <iosfwd>

#include "driver/cslc/session.h"

namespace csl::driver {

// Exit status (driver/command_line.h): 0 clean or warnings only, 1 errors in the input,
// 2 usage errors.
// `interrupt`: how `cslc watch` is stopped (the main's SIGINT handler); none in-process.
int run_cslc(int argc, const char* const* argv, std::ostream& out, std::ostream& err,
             Interrupt interrupt = {});

}  // namespace csl::driver
