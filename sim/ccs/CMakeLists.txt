# csl_sim_ccs: the Collaborative Control System's allocation (docs/CCS.md): the cost model
# interface, plans, greedy, re-planning, the distributed protocol, the exact point-mass
# solver, and over csl_sim_geometry the Dubins cost model, the exact Dubins solver and the
# Ccs facade.
csl_library(csl_sim_ccs
  SOURCES
    problem.cpp cost_model.cpp plan.cpp greedy.cpp local_search.cpp replan.cpp route_dp.cpp
    exact.cpp network.cpp plan_consensus.cpp protocol_agent.cpp distributed.cpp task_updates.cpp
    dubins_cost_model.cpp exact_dubins.cpp fleet_optimum.cpp turn_excess.cpp
    lower_bound.cpp lower_bound_nodes.cpp lower_bound_tree.cpp lower_bound_path_forest.cpp
    lower_bound_turning.cpp lower_bound_arrivals.cpp fleet_arrival.cpp travel_cost_lower_bound.cpp
    lower_bound_route_cover.cpp lower_bound_cover_master.cpp lower_bound_cover_straight.cpp lower_bound_cover_turning.cpp
    construction.cpp giant_route.cpp ccs.cpp
    local_search_prepared_model.cpp local_search_state.cpp local_search_moves.cpp
    local_search_kicks.cpp local_search_ruin.cpp
  PUBLIC_DEPS csl_ir Eigen3::Eigen csl_sim_geometry)
