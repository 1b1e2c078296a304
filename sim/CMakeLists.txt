# sim: geometry <- fleet, ccs. Each subfolder is one library.
foreach(part geometry fleet ccs)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${part}/CMakeLists.txt)
    add_subdirectory(${part})
  endif()
endforeach()
