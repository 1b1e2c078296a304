# csl_driver_cslc: the cslc subcommands (check, to-xml, to-text, dot, analyze, to-promela,
# fmt, lsp).
csl_library(csl_driver_cslc
  SOURCES cslc.cpp session.cpp check_command.cpp convert_commands.cpp
          analyze_command.cpp promela_command.cpp fmt_command.cpp lsp_command.cpp
  PUBLIC_DEPS csl_driver csl_frontend csl_ir csl_analysis csl_editor
  # the timing estimate of `analyze --fleet` comes from the simulator's allocator
  PRIVATE_DEPS csl_sim_runner CLI11::CLI11 fmt::fmt)
