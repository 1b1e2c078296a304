# Under CSL_UNITY (top-level CMakeLists.txt) each of this folder's libraries is one
# translation unit (batch size 0: all its files): every file defines CLI11 options, and
# CLI11 is header-only, so each compiled its own copy of CLI11's code.
set(CMAKE_UNITY_BUILD_BATCH_SIZE 0)
# The command-line code of every program, as libraries so tests run it in-process;
# tools/ holds only the mains. csl_driver is what the programs share (exit codes, parse
# errors, the last line of defence of a main); one library per program below it.
csl_library(csl_driver SOURCES command_line.cpp child_process.cpp PUBLIC_DEPS CLI11::CLI11 csl_support
  PRIVATE_DEPS fmt::fmt)
add_subdirectory(cslc)
add_subdirectory(cslrun)
add_subdirectory(cslexp)
add_subdirectory(cslvehicle)
add_subdirectory(cslfleet)
