# sim: geometry <- fleet, ccs <- runner (the simulated fleet as the engine's CCS port).
# Each subfolder is one library.
add_subdirectory(geometry)
add_subdirectory(fleet)
add_subdirectory(ccs)
add_subdirectory(runner)
