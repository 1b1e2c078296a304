# csl_frontend_xml: the XML syntax of CSL (libxml2 stays private to this library).
# The DTDs are embedded at build time: each becomes a generated .cpp holding its text.
function(csl_embed_text input function)
  set(output ${CMAKE_CURRENT_BINARY_DIR}/${function}.cpp)
  add_custom_command(
    OUTPUT ${output}
    COMMAND ${CMAKE_COMMAND} -DINPUT=${CMAKE_CURRENT_SOURCE_DIR}/${input}
            -DOUTPUT=${output} -DFUNCTION=${function}
            -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_text.cmake
    DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${input} ${CMAKE_CURRENT_SOURCE_DIR}/embed_text.cmake
    COMMENT "Embedding ${input}"
    VERBATIM)
  set(csl_embedded_sources ${csl_embedded_sources} ${output} PARENT_SCOPE)
endfunction()

csl_embed_text(csl.dtd csl_dtd)
csl_embed_text(csl-state.dtd csl_state_dtd)

csl_library(csl_frontend_xml
  SOURCES
    xml_document.cpp
    source_positions.cpp
    dtd_precheck.cpp
    fast_mcl_reader.cpp
    node_reader.cpp
    primitive_xml.cpp
    mcl_reader.cpp
    rpl_reader.cpp
    signal_xml.cpp
    xml_reader.cpp
    xml_emitter.cpp
    xml_writer.cpp
    xml_layout.cpp
    state_reader.cpp
    state_writer.cpp
    ${csl_embedded_sources}
  PUBLIC_DEPS csl_ir csl_support
  PRIVATE_DEPS LibXml2::LibXml2)
