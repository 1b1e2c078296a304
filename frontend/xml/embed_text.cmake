# cmake -DINPUT=FILE -DOUTPUT=FILE.cpp -DFUNCTION=NAME -P embed_text.cmake
# Writes a C++ file defining `std::string_view csl::frontend::NAME()` that returns the
# text of INPUT, so that the DTDs are part of the binary (no file lookup at run time).
file(READ "${INPUT}" content)
string(FIND "${content}" ")csl_embed\"" clash)
if(NOT clash EQUAL -1)
  message(FATAL_ERROR "${INPUT} contains the raw-string delimiter )csl_embed\"")
endif()
file(WRITE "${OUTPUT}.tmp"
  "// Generated from ${INPUT} by embed_text.cmake: do not edit.\n"
  "#include <string_view>\n\n"
  "namespace csl::frontend {\n\n"
  "std::string_view ${FUNCTION}() {\n"
  "  static constexpr std::string_view text = R\"csl_embed(${content})csl_embed\";\n"
  "  return text;\n"
  "}\n\n"
  "}  // namespace csl::frontend\n")
file(COPY_FILE "${OUTPUT}.tmp" "${OUTPUT}" ONLY_IF_DIFFERENT)
file(REMOVE "${OUTPUT}.tmp")
