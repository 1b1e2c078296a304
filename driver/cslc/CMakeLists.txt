# csl_driver_cslc: the cslc subcommands (check, to-xml, to-text, dot, analyze, to-promela,
# fmt, lsp; and submit, state, watch, history: the clients of a running engine's server).
csl_library(csl_driver_cslc
  SOURCES cslc.cpp session.cpp check_command.cpp convert_commands.cpp
          analyze_command.cpp promela_command.cpp fmt_command.cpp lsp_command.cpp
          server_connection.cpp submit_command.cpp state_command.cpp watch_command.cpp
  PUBLIC_DEPS csl_driver csl_frontend csl_ir csl_analysis csl_editor csl_client
  # the timing estimate of `analyze --fleet` comes from the simulator's allocator
  PRIVATE_DEPS csl_sim_runner CLI11::CLI11 fmt::fmt nlohmann_json::nlohmann_json)
