# The language server driven by a real LSP client (vscode-jsonrpc, Node.js) over stdio:
# tests/lsp/lsp.test.mjs. Needs node and tests/lsp/node_modules (scripts/setup.sh runs
# `npm ci` here); skipped with a message when either is missing.
find_program(CSL_NODE node)
if(CSL_NODE AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/node_modules/vscode-jsonrpc)
  add_test(NAME lsp_client_test
           COMMAND ${CMAKE_COMMAND} -E env CSLC=$<TARGET_FILE:cslc>
                   ${CSL_NODE} --test --test-timeout=20000 ${CMAKE_CURRENT_SOURCE_DIR}/lsp.test.mjs
           WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
  set_tests_properties(lsp_client_test PROPERTIES TIMEOUT 60)
else()
  message(STATUS "tests/lsp: node or tests/lsp/node_modules missing (run scripts/setup.sh); the LSP client test is skipped")
endif()
