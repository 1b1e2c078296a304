csl_library(csl_support
  SOURCES source.cpp diagnostics.cpp diagnostic_printer.cpp file_reader.cpp numbers.cpp
    xml_text.cpp
  PUBLIC_DEPS fmt::fmt)
