# csl_target_warnings(TARGET): the project's warning set, as errors in CI builds.
option(CSL_WERROR "Treat warnings as errors" OFF)
function(csl_target_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow
    -Wnon-virtual-dtor -Wold-style-cast -Wcast-align -Wunused -Woverloaded-virtual
    -Wconversion -Wno-sign-conversion -Wimplicit-fallthrough)
  # GCC 12 reports -Wrestrict inside libstdc++'s std::string at -O2/-O3 where there is
  # no overlap (GCC bug 105329): a false positive in the standard library, not in CSL.
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
    target_compile_options(${target} PRIVATE -Wno-restrict)
  endif()
  if(CSL_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
endfunction()

# csl_library(NAME SOURCES... DEPS ...): one phase library with the project's settings.
function(csl_library name)
  cmake_parse_arguments(ARG "" "" "SOURCES;PUBLIC_DEPS;PRIVATE_DEPS" ${ARGN})
  add_library(${name} STATIC ${ARG_SOURCES})
  if(CSL_UNITY)
    set_target_properties(${name} PROPERTIES UNITY_BUILD ON)
  endif()
  target_include_directories(${name} PUBLIC ${PROJECT_SOURCE_DIR})
  target_link_libraries(${name} PUBLIC ${ARG_PUBLIC_DEPS} PRIVATE ${ARG_PRIVATE_DEPS})
  csl_target_warnings(${name})
endfunction()
