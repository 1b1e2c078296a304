# csl_grammar: the ANTLR4 lexer and parser generated from CSL.g4 (the text syntax).
# The generated code is not ours: it is built with relaxed warnings and as C++17 (it is
# not C++20-clean), and its headers and the ANTLR runtime's are SYSTEM includes, so the
# project's warnings stay strict for everything else. Only frontend/text/*.cpp include
# the generated headers (ANTLR types never appear in a public header).
set(csl_grammar_out ${CMAKE_CURRENT_BINARY_DIR}/generated)
set(csl_grammar_sources
  ${csl_grammar_out}/CSLLexer.cpp ${csl_grammar_out}/CSLParser.cpp)
set(csl_grammar_headers
  ${csl_grammar_out}/CSLLexer.h ${csl_grammar_out}/CSLParser.h)

# Debian's antlr4_generate() helper is broken (NoClassDefFoundError): run the tool here.
add_custom_command(
  OUTPUT ${csl_grammar_sources} ${csl_grammar_headers}
  COMMAND ${ANTLR4_TOOL} -Dlanguage=Cpp -no-visitor -no-listener -package csl::grammar
          -Xexact-output-dir -o ${csl_grammar_out} ${CMAKE_CURRENT_SOURCE_DIR}/CSL.g4
  DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/CSL.g4
  COMMENT "Generating the CSL lexer and parser with ANTLR"
  VERBATIM)

# The runtime's umbrella header includes misc/InterpreterDataReader.h, which clang (the
# fuzzing compiler) rejects (a deleted default constructor of dfa::Vocabulary); nothing
# here uses it. A copy of the umbrella without that line comes first on the include path.
set(csl_antlr_shim ${CMAKE_CURRENT_BINARY_DIR}/antlr_shim)
file(READ ${ANTLR4_INCLUDE_DIR}/antlr4-runtime.h csl_antlr_umbrella)
string(REPLACE "#include \"misc/InterpreterDataReader.h\"" "" csl_antlr_umbrella "${csl_antlr_umbrella}")
file(WRITE ${csl_antlr_shim}/antlr4-runtime.h.tmp "${csl_antlr_umbrella}")
configure_file(${csl_antlr_shim}/antlr4-runtime.h.tmp ${csl_antlr_shim}/antlr4-runtime.h COPYONLY)

add_library(csl_grammar STATIC ${csl_grammar_sources} ${csl_grammar_headers})
set_target_properties(csl_grammar PROPERTIES CXX_STANDARD 17 POSITION_INDEPENDENT_CODE ON)
target_compile_options(csl_grammar PRIVATE -w)
target_include_directories(csl_grammar SYSTEM BEFORE PUBLIC
  ${csl_antlr_shim} ${csl_grammar_out} ${ANTLR4_INCLUDE_DIR})
target_link_libraries(csl_grammar PUBLIC antlr4_shared)
