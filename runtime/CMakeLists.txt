# runtime: core (state, RPL application, firing; pure) <- engine (Publisher, journal).
foreach(part core engine)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${part}/CMakeLists.txt)
    add_subdirectory(${part})
  endif()
endforeach()
