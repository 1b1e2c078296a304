# The operator page in a real browser (docs/PAGE.md): tests/page/page.test.mjs drives
# Debian's chromium with playwright-core (tests/page/node_modules, from `npm ci` in
# scripts/setup.sh). Not skipped when either is missing: the test fails and says how to
# install them. Each wait in a test is bounded (30 s), the suite by its own timeout and
# ctest's (node's --test-timeout would bound the whole file as one test).
find_program(CSL_NODE node)
if(CSL_NODE)
  add_test(NAME page_browser_test
           COMMAND ${CMAKE_COMMAND} -E env CSLRUN=$<TARGET_FILE:cslrun> CSLC=$<TARGET_FILE:cslc>
                   ${CSL_NODE} --test ${CMAKE_CURRENT_SOURCE_DIR}/page.test.mjs
           WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
else()
  add_test(NAME page_browser_test
           COMMAND ${CMAKE_COMMAND} -E echo "node is missing: run scripts/setup.sh (Debian: apt-get install nodejs npm)"
           COMMAND ${CMAKE_COMMAND} -E false)
endif()
set_tests_properties(page_browser_test PROPERTIES TIMEOUT 180 LABELS browser)

# The page's text syntax writer and reader against cslc's (no browser, a second or two).
if(CSL_NODE)
  add_test(NAME page_rpl_text_test
           COMMAND ${CMAKE_COMMAND} -E env CSLC=$<TARGET_FILE:cslc>
                   ${CSL_NODE} --no-warnings --test ${CMAKE_CURRENT_SOURCE_DIR}/rpl-text.test.mjs
           WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
  set_tests_properties(page_rpl_text_test PROPERTIES TIMEOUT 60)
endif()

# The page's model fed a state answer and the event stream in the orders a busy server
# delivers them (no browser, no server, well under a second).
if(CSL_NODE)
  add_test(NAME page_model_test
           COMMAND ${CSL_NODE} --no-warnings --test ${CMAKE_CURRENT_SOURCE_DIR}/model.test.mjs
           WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
  set_tests_properties(page_model_test PROPERTIES TIMEOUT 60)
endif()
