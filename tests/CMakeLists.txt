# Unit tests: one folder (and one executable) per library area; golden file tests in
# tests/golden. Each area's folder has its own CMakeLists.txt.

# The tests' precompiled header (CSL_PCH, top-level CMakeLists.txt): built once, in
# csl_test_pch, and reused by every test executable. GCC takes a PCH only where the macros
# it was built with are defined the same way, so csl_test_pch has the definitions every
# test has and no more (an executable may add its own, e.g. CSLRUN_PATH), and the same
# warning flags; CMake compiles with -Winvalid-pch, so under CSL_WERROR a PCH that does
# not fit fails the build instead of silently being parsed again.
if(CSL_PCH STREQUAL "AUTO")
  if(CMAKE_CXX_COMPILER_LAUNCHER)
    set(csl_test_use_pch OFF)
  else()
    set(csl_test_use_pch ON)
  endif()
else()
  set(csl_test_use_pch ${CSL_PCH})
endif()
if(csl_test_use_pch)
  message(STATUS "Tests: precompiled headers on (CSL_PCH=${CSL_PCH})")
  add_library(csl_test_pch STATIC pch.cpp)
  target_link_libraries(csl_test_pch PRIVATE GTest::gtest GTest::gmock)
  target_compile_definitions(csl_test_pch PRIVATE CSL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  csl_target_warnings(csl_test_pch)
  target_precompile_headers(csl_test_pch PRIVATE
    <gmock/gmock.h> <gtest/gtest.h>
    <algorithm> <array> <atomic> <chrono> <cmath> <cstdint> <cstdio> <cstdlib> <cstring>
    <filesystem> <fstream> <functional> <iostream> <map> <memory> <optional> <set>
    <sstream> <string> <string_view> <thread> <unordered_map> <utility> <variant> <vector>)
else()
  message(STATUS "Tests: precompiled headers off (CSL_PCH=${CSL_PCH})")
endif()

# csl_test(NAME SOURCES ... DEPS ... [NO_PCH]): NO_PCH for an executable compiled with
# flags of its own (the PCH would not fit).
function(csl_test name)
  cmake_parse_arguments(ARG "NO_PCH" "" "SOURCES;DEPS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_DEPS} GTest::gtest_main GTest::gmock)
  # Tests include their helpers by path from the source root (tests/common/temp_dir.h).
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
  target_compile_definitions(${name} PRIVATE CSL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  csl_target_warnings(${name})
  if(csl_test_use_pch AND NOT ARG_NO_PCH)
    target_precompile_headers(${name} REUSE_FROM csl_test_pch)
    # GCC 12 loses the system-header mark of libstdc++'s code that comes from a PCH, and
    # so reports its -O2 false positives inside std::string's operator+ and copies (the
    # family of GCC bug 105329, cmake/CslWarnings.cmake), which it hides without a PCH.
    # A build without the PCH (CSL_PCH=OFF, or with ccache) keeps these warnings on.
    if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
      target_compile_options(${name} PRIVATE
        -Wno-array-bounds -Wno-stringop-overflow -Wno-stringop-overread)
    endif()
  endif()
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)
endfunction()

file(GLOB csl_test_areas LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(area ${csl_test_areas})
  if(IS_DIRECTORY ${area} AND EXISTS ${area}/CMakeLists.txt)
    add_subdirectory(${area})
  endif()
endforeach()
