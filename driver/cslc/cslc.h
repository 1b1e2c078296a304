#pragma once
// cslc, the CSL compiler driver: check, convert and draw MCL/RPL files. The program in
// tools/cslc is a main that calls run_cslc; tests call it in-process.
#include <iosfwd>

namespace csl::driver {

// Exit status (driver/command_line.h): 0 clean or warnings only, 1 errors in the input,
// 2 usage errors.
int run_cslc(int argc, const char* const* argv, std::ostream& out, std::ostream& err);

}  // namespace csl::driver
