csl_library(csl_ir
  SOURCES vocabulary.cpp ast.cpp ast_dump.cpp
  PUBLIC_DEPS csl_support)
