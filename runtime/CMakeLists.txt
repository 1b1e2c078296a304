# runtime: core (state, RPL application, firing; pure) <- engine (Publisher, journal).
add_subdirectory(core)
add_subdirectory(engine)
