# CSL_UNITY_DRIVER (top-level CMakeLists.txt): this folder's libraries, each as one
# translation unit (batch size 0: all of a library's files in one).
set(CMAKE_UNITY_BUILD ${CSL_UNITY_DRIVER})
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
