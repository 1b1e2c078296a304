# The client commands (cslc submit, state, watch, history; docs/CLIENT.md) against real
# cslrun --serve processes on ephemeral 127.0.0.1 ports, and the client library's units.
add_test(NAME ClientBlackBox.SubmitStateWatchHistoryAgainstARunningEngine
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/client_blackbox.sh $<TARGET_FILE:cslc> $<TARGET_FILE:cslrun>
          ${PROJECT_SOURCE_DIR})
set_tests_properties(ClientBlackBox.SubmitStateWatchHistoryAgainstARunningEngine PROPERTIES TIMEOUT 180)
csl_test(csl_client_tests
  SOURCES client_test.cpp
  DEPS csl_client csl_analysis csl_support nlohmann_json::nlohmann_json)
