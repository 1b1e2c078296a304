# csl_runtime_core: the pure runtime (no I/O, no clocks): the CSL state, RPL
# application (all or nothing), firing, CCS report intake, state exports.
csl_library(csl_runtime_core
  SOURCES csl_state.cpp state_editor.cpp patch.cpp patch_add.cpp patch_delete.cpp patch_update.cpp
          firing.cpp signals.cpp ccs.cpp export.cpp debug_serialize.cpp
  PUBLIC_DEPS csl_ir)
