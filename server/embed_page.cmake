# cmake -DMANIFEST=FILE -DOUTPUT=FILE.cpp -P embed_page.cmake
# Writes a C++ file defining csl::server::page_assets() (server/page_assets.h): each line
# of MANIFEST is "URL|FILE"; each FILE becomes a raw string literal, its content type
# following from its extension.
file(STRINGS "${MANIFEST}" lines)
set(bodies "")
set(table "")
set(n 0)
foreach(line IN LISTS lines)
  string(REPLACE "|" ";" fields "${line}")
  list(GET fields 0 url)
  list(GET fields 1 input)
  if(input MATCHES "\\.html$")
    set(type "text/html; charset=utf-8")
  elseif(input MATCHES "\\.css$")
    set(type "text/css; charset=utf-8")
  elseif(input MATCHES "\\.js$")
    set(type "text/javascript; charset=utf-8")
  else()
    message(FATAL_ERROR "${input}: no content type for its extension")
  endif()
  file(READ "${input}" content)
  string(FIND "${content}" ")csl_page\"" clash)
  if(NOT clash EQUAL -1)
    message(FATAL_ERROR "${input} contains the raw-string delimiter )csl_page\"")
  endif()
  # An array, not a string_view: its length is known without a constexpr strlen over
  # megabytes (GCC's constexpr loop limit).
  string(APPEND bodies "constexpr char k${n}[] = R\"csl_page(${content})csl_page\";\n")
  string(APPEND table "      {\"${url}\", \"${type}\", {k${n}, sizeof k${n} - 1}},\n")
  math(EXPR n "${n} + 1")
endforeach()
file(WRITE "${OUTPUT}.tmp"
  "// Generated from ${MANIFEST} by embed_page.cmake: do not edit.\n"
  "#include \"server/page_assets.h\"\n\n"
  "namespace csl::server {\n"
  "namespace {\n"
  "${bodies}"
  "}  // namespace\n\n"
  "std::span<const PageAsset> page_assets() {\n"
  "  static constexpr PageAsset assets[] = {\n"
  "${table}"
  "  };\n"
  "  return assets;\n"
  "}\n\n"
  "}  // namespace csl::server\n")
file(COPY_FILE "${OUTPUT}.tmp" "${OUTPUT}" ONLY_IF_DIFFERENT)
file(REMOVE "${OUTPUT}.tmp")
