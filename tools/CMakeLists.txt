# The command-line programs: thin mains over the libraries.
foreach(tool cslc cslrun cslexp)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${tool}/CMakeLists.txt)
    add_subdirectory(${tool})
  endif()
endforeach()
