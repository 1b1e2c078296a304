# frontend: xml/ and text/ are one library each (libxml2 and ANTLR stay private to them);
# csl_frontend picks the syntax of a file and draws nets for Graphviz.
add_subdirectory(xml)
add_subdirectory(text)
csl_library(csl_frontend
  SOURCES load.cpp dot/dot_writer.cpp
  PUBLIC_DEPS csl_ir csl_frontend_xml csl_frontend_text)
