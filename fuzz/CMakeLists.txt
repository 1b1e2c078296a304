# Fuzz targets for each parser. With any compiler, a replayer per target runs the seed
# corpus (the examples and every test input) under ctest. With clang and
# -DCSL_BUILD_FUZZ=ON (scripts/fuzz.sh), real libFuzzer binaries are built as well.
set(csl_fuzz_targets xml_fuzzer text_fuzzer)
set(xml_fuzzer_deps csl_frontend_xml)
set(text_fuzzer_deps csl_frontend_text)

foreach(target ${csl_fuzz_targets})
  if(NOT EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${target}.cpp)
    continue()
  endif()
  add_executable(${target}_replay ${target}.cpp replay_main.cpp)
  target_link_libraries(${target}_replay PRIVATE ${${target}_deps})
  csl_target_warnings(${target}_replay)
  if(CSL_BUILD_TESTS)
    add_test(NAME fuzz_replay.${target}
             COMMAND ${target}_replay ${PROJECT_SOURCE_DIR}/examples ${PROJECT_SOURCE_DIR}/tests)
    set_tests_properties(fuzz_replay.${target} PROPERTIES TIMEOUT 300)
  endif()
  if(CSL_BUILD_FUZZ)
    if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
      message(FATAL_ERROR "CSL_BUILD_FUZZ needs clang: CXX=clang++ (see scripts/fuzz.sh)")
    endif()
    add_executable(${target} ${target}.cpp)
    target_link_libraries(${target} PRIVATE ${${target}_deps})
    target_link_options(${target} PRIVATE -fsanitize=fuzzer)
  endif()
endforeach()
