# csl_sim_ccs: the Collaborative Control System's allocation (docs/CCS.md). The core
# (cost model interface, plans, greedy, re-planning, distributed protocol, exact
# point-mass solver) needs only the geometry headers; the Dubins cost model, the exact
# Dubins solver and the Ccs facade need csl_sim_geometry and are
# built when that library exists.
set(ccs_sources
  problem.cpp cost_model.cpp plan.cpp greedy.cpp local_search.cpp replan.cpp route_dp.cpp
  exact.cpp
  network.cpp protocol_agent.cpp distributed.cpp task_updates.cpp)
set(ccs_deps csl_ir Eigen3::Eigen)
if(TARGET csl_sim_geometry)
  list(APPEND ccs_sources dubins_cost_model.cpp exact_dubins.cpp ccs.cpp)
  list(APPEND ccs_deps csl_sim_geometry)
endif()
csl_library(csl_sim_ccs SOURCES ${ccs_sources} PUBLIC_DEPS ${ccs_deps})
if(TARGET csl_sim_geometry)
  target_compile_definitions(csl_sim_ccs PUBLIC CSL_CCS_HAVE_GEOMETRY=1)
endif()
