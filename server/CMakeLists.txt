# csl_server: the operator server (docs/SERVER.md): HTTP with cpp-httplib, the engine's
# state read from snapshots (state_observer.h), patches submitted into the RPL folder,
# users and roles (OpenSSL's SHA-256), the live KML for Google Earth, and the operator
# page (docs/PAGE.md) embedded at build time.

# The page's files and its vendored libraries (server/page/node_modules, from `npm ci`
# in scripts/setup.sh). A library that is missing is replaced by a script that says how
# to install it, so the build works without npm and the page tells why it cannot draw.
set(page_dir ${CMAKE_CURRENT_SOURCE_DIR}/page)
set(page_manifest ${CMAKE_CURRENT_BINARY_DIR}/page_manifest.txt)
set(page_inputs "")
set(page_lines "/|${page_dir}/index.html\n")
list(APPEND page_inputs ${page_dir}/index.html)
file(GLOB page_files CONFIGURE_DEPENDS RELATIVE ${page_dir} ${page_dir}/*.css ${page_dir}/js/*.js)
foreach(f IN LISTS page_files)
  string(APPEND page_lines "/page/${f}|${page_dir}/${f}\n")
  list(APPEND page_inputs ${page_dir}/${f})
endforeach()
foreach(lib d3/dist/d3.min.js @viz-js/viz/dist/viz-global.js)
  get_filename_component(name ${lib} NAME)
  set(file ${page_dir}/node_modules/${lib})
  if(NOT EXISTS ${file})
    message(WARNING "server/page/node_modules/${lib} is missing: the operator page cannot draw. "
                    "Run scripts/setup.sh (or `npm ci` in server/page) and configure again.")
    set(file ${page_dir}/missing-library.js)
  endif()
  string(APPEND page_lines "/page/lib/${name}|${file}\n")
  list(APPEND page_inputs ${file})
endforeach()
file(WRITE ${page_manifest}.tmp "${page_lines}")
file(COPY_FILE ${page_manifest}.tmp ${page_manifest} ONLY_IF_DIFFERENT)
set(page_cpp ${CMAKE_CURRENT_BINARY_DIR}/page_assets_data.cpp)
add_custom_command(
  OUTPUT ${page_cpp}
  COMMAND ${CMAKE_COMMAND} -DMANIFEST=${page_manifest} -DOUTPUT=${page_cpp}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_page.cmake
  DEPENDS ${page_manifest} ${page_inputs} ${CMAKE_CURRENT_SOURCE_DIR}/embed_page.cmake
  COMMENT "Embedding the operator page"
  VERBATIM)
# The libraries are one string literal each, longer than the standard's minimum limit.
set_source_files_properties(${page_cpp} PROPERTIES COMPILE_OPTIONS -Wno-overlength-strings)

csl_library(csl_server
  SOURCES snapshot_store.cpp change_signal.cpp event_id.cpp users.cpp patch_scope.cpp state_json.cpp kml_feed.cpp history.cpp signal_route.cpp convert_route.cpp
          page_assets.cpp ${page_cpp} server.cpp
  PUBLIC_DEPS csl_runtime_engine csl_runtime_core csl_ir csl_support
  PRIVATE_DEPS csl_analysis csl_frontend csl_frontend_xml csl_frontend_text csl_sim_fleet PkgConfig::HTTPLIB
               OpenSSL::Crypto nlohmann_json::nlohmann_json fmt::fmt)
# cpp-httplib includes <resolv.h>, whose `_res` macro breaks Eigen's headers (parameters
# named _res) in any file compiled after it: under CSL_UNITY this file stays on its own.
set_source_files_properties(server.cpp PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
