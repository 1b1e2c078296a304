# The programs: each a main over its command-line library in driver/.
add_subdirectory(cslc)
add_subdirectory(cslrun)
add_subdirectory(cslexp)
add_subdirectory(cslvehicle)
add_subdirectory(cslfleet)
