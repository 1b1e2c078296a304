find_package(Threads REQUIRED)
# csl_editor: what editors need (docs/EDITOR.md): the formatter that keeps comments
# (`cslc fmt`), the symbol index, and the language server (`cslc lsp`) over an abstract
# input/output stream.
csl_library(csl_editor
  SOURCES
    comments.cpp
    format.cpp
    text_edits.cpp
    symbol_index.cpp
    document_analysis.cpp
    lsp_transport.cpp
    lsp_features.cpp
    lsp_server.cpp
  PUBLIC_DEPS csl_frontend csl_ir csl_support nlohmann_json::nlohmann_json
  PRIVATE_DEPS csl_analysis fmt::fmt Threads::Threads)
