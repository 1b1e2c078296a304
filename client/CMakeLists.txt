# csl_client: the client of a running engine's operator server (docs/CLIENT.md): the
# connection (cpp-httplib's client, token, timeouts), the server's located diagnostics
# as csl::Diagnostics of the local file, the event stream's parser and lines, the state
# and history as text tables. `cslc submit|state|watch|history` (driver/cslc) use it.
csl_library(csl_client
  SOURCES connection.cpp token.cpp server_diagnostics.cpp event_stream.cpp state_text.cpp
  PUBLIC_DEPS csl_support
  PRIVATE_DEPS csl_sim_runner csl_ir PkgConfig::HTTPLIB nlohmann_json::nlohmann_json fmt::fmt)
# cpp-httplib includes <resolv.h>, whose `_res` macro breaks Eigen's headers (parameters
# named _res) in any file compiled after it: under CSL_UNITY this file stays on its own.
set_source_files_properties(connection.cpp PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
