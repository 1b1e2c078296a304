# csl_driver: the cslc subcommands, as a library so tests can run them in-process.
csl_library(csl_driver
  SOURCES cslc.cpp session.cpp check_command.cpp convert_commands.cpp
          analyze_command.cpp promela_command.cpp
  PUBLIC_DEPS csl_frontend csl_ir csl_analysis
  PRIVATE_DEPS CLI11::CLI11 fmt::fmt)
