csl_library(csl_support
  SOURCES source.cpp diagnostics.cpp diagnostic_printer.cpp numbers.cpp xml_text.cpp
  PUBLIC_DEPS fmt::fmt)
