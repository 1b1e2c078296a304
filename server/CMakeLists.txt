# csl_server: the operator server (docs/SERVER.md): HTTP with cpp-httplib, the engine's
# state read from snapshots (state_observer.h), patches submitted into the RPL folder,
# users and roles (OpenSSL's SHA-256), the live KML for Google Earth.
csl_library(csl_server
  SOURCES snapshot_store.cpp users.cpp patch_scope.cpp state_json.cpp kml_feed.cpp history.cpp signal_route.cpp server.cpp
  PUBLIC_DEPS csl_runtime_engine csl_runtime_core csl_ir csl_support
  PRIVATE_DEPS csl_analysis csl_frontend csl_frontend_xml csl_sim_fleet PkgConfig::HTTPLIB
               OpenSSL::Crypto nlohmann_json::nlohmann_json fmt::fmt)
