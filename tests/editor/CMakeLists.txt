# Tests of the editor library: comments kept by the formatter, idempotence on every
# example, XML layout, line edits, the symbol index and the language server in-process.
csl_test(editor_tests
  SOURCES format_test.cpp text_edits_test.cpp symbol_index_test.cpp lsp_server_test.cpp controller_test.cpp
  DEPS csl_editor csl_frontend)
