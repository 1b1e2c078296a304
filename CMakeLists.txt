cmake_minimum_required(VERSION 3.25)
project(csl VERSION 0.1.0 LANGUAGES C CXX)  # C: the DDS types idlc generates

# The CSL toolchain: one library per phase, dependencies one way only:
#   support <- ir <- frontend <- runtime (core <- engine) <- analysis <- sim <- dds
#   <- experiment <- server <- driver <- tools
# The engine defines the interfaces the layers above plug into (the CCS port, the patch
# reviewer); driver/ holds all command-line code, tools/ only the mains
# (docs/ARCHITECTURE.md).

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
# -O2 rather than CMake's -O3: the figures in docs/PERFORMANCE.md are measured with it,
# and it builds faster on CI's two cores.
set(CMAKE_CXX_FLAGS_RELEASE "-O2 -DNDEBUG" CACHE STRING "Release flags" FORCE)

option(CSL_BUILD_TESTS "Build the unit and golden tests" ON)
option(CSL_BUILD_BENCH "Build the benchmarks" ON)
option(CSL_BUILD_FUZZ "Build the libFuzzer targets (needs clang)" OFF)
# Precompiled headers for the tests (GoogleTest, GoogleMock and the standard library,
# parsed once instead of in each of the ~110 test files): AUTO uses them unless a compiler
# launcher (ccache) is set, because ccache does not cache a compile that uses a PCH unless
# its own configuration has sloppiness=pch_defines,time_macros, which a project cannot set.
set(CSL_PCH AUTO CACHE STRING "Precompiled headers for the tests: AUTO (on without a compiler launcher), ON or OFF")
set_property(CACHE CSL_PCH PROPERTY STRINGS AUTO ON OFF)
# Unity builds of the libraries (CMake's UNITY_BUILD): each library's files compiled in
# batches of 8 as one translation unit, the command-line libraries (driver/) whole, so the
# headers they share (Eigen, nlohmann/json, libxml2, CLI11's header-only code) are parsed
# and compiled once per batch instead of once per file: about a third of the CPU time
# (docs/PERFORMANCE.md). OFF by default, so that a developer's build compiles every file
# on its own (which checks that each includes what it uses, and rebuilds only the file
# edited); scripts/test.sh turns it on in the build folders it creates (CI's). Files of
# one library therefore share no name in their anonymous namespaces.
option(CSL_UNITY "Compile the libraries as unity builds (batches of 8 files)" OFF)

include(cmake/CslWarnings.cmake)
include(cmake/CslDependencies.cmake)

add_subdirectory(support)
add_subdirectory(ir)
add_subdirectory(grammar)
add_subdirectory(frontend)
add_subdirectory(runtime)
add_subdirectory(analysis)
add_subdirectory(editor)
add_subdirectory(sim)
add_subdirectory(dds)
add_subdirectory(experiment)
add_subdirectory(server)
add_subdirectory(client)
add_subdirectory(driver)
add_subdirectory(tools)

if(CSL_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(CSL_BUILD_BENCH)
  add_subdirectory(bench)
endif()
add_subdirectory(fuzz)
