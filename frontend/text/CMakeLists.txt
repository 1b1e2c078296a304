# csl_frontend_text: the `.csl` text syntax (docs/SYNTAX.md). The reader uses the
# ANTLR-generated parser of grammar/ (private: no ANTLR type in a public header); the
# printer needs no ANTLR. Headers under detail/ are internal to this library.
csl_library(csl_frontend_text
  SOURCES
    text_reader.cpp
    text_printer.cpp
    detail/lexical.cpp
    detail/byte_stream.cpp
    detail/error_sink.cpp
    detail/token_scan.cpp
    detail/syntax_errors.cpp
    detail/ast_builder.cpp
    detail/fast_reader.cpp
  PUBLIC_DEPS csl_ir csl_support
  PRIVATE_DEPS csl_grammar fmt::fmt)
