# sim: geometry <- fleet, ccs <- runner (the simulated fleet as a cslrun plugin). Each subfolder is one library.
foreach(part geometry fleet ccs runner)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${part}/CMakeLists.txt)
    add_subdirectory(${part})
  endif()
endforeach()
