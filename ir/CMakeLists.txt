csl_library(csl_ir
  SOURCES vocabulary.cpp ast.cpp ast_dump.cpp canonical_order.cpp
          net.cpp net_remove.cpp net_document.cpp net_builder.cpp
          checker.cpp checker_messages.cpp primitive_check.cpp signal_names.cpp
          state_vocabulary.cpp
  PUBLIC_DEPS csl_support)
