# The operator server: a black-box script against a real cslrun --serve on an ephemeral
# 127.0.0.1 port (curl, xmllint against tests/data/kml-2.2), and the library's unit tests.
add_test(NAME ServerBlackBox.AuthPatchesKmlEventsAndBadInput
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/server_blackbox.sh $<TARGET_FILE:cslrun> ${PROJECT_SOURCE_DIR})
set_tests_properties(ServerBlackBox.AuthPatchesKmlEventsAndBadInput PROPERTIES TIMEOUT 120)
csl_test(csl_server_tests
  SOURCES server_test.cpp server_threads_test.cpp signal_route_test.cpp convert_route_test.cpp event_id_test.cpp ${PROJECT_SOURCE_DIR}/tests/runtime_engine/engine_fixture.cpp
  DEPS csl_server csl_runtime_engine csl_frontend PkgConfig::HTTPLIB nlohmann_json::nlohmann_json fmt::fmt)
add_test(NAME ServerManyConnections.FiveHundredAtOnceAreServedOrRefusedWithoutDelayingTheCycle
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/many_connections.sh $<TARGET_FILE:cslrun>)
set_tests_properties(ServerManyConnections.FiveHundredAtOnceAreServedOrRefusedWithoutDelayingTheCycle
  PROPERTIES TIMEOUT 120)
