# csl_dds: the CSL state documents and the distributed CCS over DDS (docs/DDS.md):
# the message types (csl_msgs.idl, ROS 2 names, C code by idlc), RAII over the CycloneDDS
# C API, the codecs, the engine's CCS port over DDS and one vehicle's process loop.
# Above sim (a vehicle flies sim/fleet and bids with sim/ccs), below driver.
idlc_generate(TARGET csl_dds_idl FILES ${CMAKE_CURRENT_SOURCE_DIR}/csl_msgs.idl
  DEFAULT_EXTENSIBILITY final)
# The generated C, compiled once, without the project's C++ warning set.
# (idlc_generate's target carries the .c as an INTERFACE source: linked PRIVATE here so
# that it is compiled in this library only, not again in every library above.)
add_library(csl_dds_msgs STATIC)
target_link_libraries(csl_dds_msgs PRIVATE csl_dds_idl PUBLIC CycloneDDS::ddsc)
target_include_directories(csl_dds_msgs PUBLIC ${CMAKE_CURRENT_BINARY_DIR})

# The one-machine configuration, embedded so that a program needs no file to find.
file(READ ${CMAKE_CURRENT_SOURCE_DIR}/cyclonedds-localhost.xml CSL_DDS_LOCALHOST_XML)
configure_file(localhost_config.h.in ${CMAKE_CURRENT_BINARY_DIR}/generated/dds/localhost_config.h @ONLY)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS cyclonedds-localhost.xml)

csl_library(csl_dds
  SOURCES entity.cpp topics.cpp config.cpp codec.cpp engine_port.cpp vehicle_node.cpp
    signal_message.cpp signal_reader.cpp epoch_watch.cpp duplicate_watch.cpp
  PUBLIC_DEPS csl_dds_msgs csl_runtime_engine csl_sim_runner csl_sim_fleet csl_sim_ccs
  PRIVATE_DEPS fmt::fmt)
target_include_directories(csl_dds PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
