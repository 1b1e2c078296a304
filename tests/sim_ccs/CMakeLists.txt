set(sim_ccs_tests greedy_test.cpp replan_test.cpp distributed_test.cpp exact_test.cpp
    plan_consensus_views_test.cpp greedy_consensus_views_test.cpp protocol_agent_start_test.cpp
    protocol_agent_timeout_test.cpp protocol_agent_views_test.cpp protocol_agent_restart_test.cpp
    protocol_agent_links_test.cpp
    protocol_agent_claims_test.cpp plan_consensus_stalls_test.cpp)
if(TARGET csl_sim_geometry)
  list(APPEND sim_ccs_tests dubins_test.cpp ccs_test.cpp local_search_test.cpp scale_test.cpp
       construction_test.cpp giant_route_test.cpp local_search_kicks_test.cpp local_search_tie_break_test.cpp lower_bound_turns_test.cpp
       lower_bound_route_cover_test.cpp
       pinned_search_test.cpp
       fleet_arrival_test.cpp)
endif()
csl_test(sim_ccs_tests SOURCES ${sim_ccs_tests} DEPS csl_sim_ccs rapidcheck rapidcheck_gtest)
