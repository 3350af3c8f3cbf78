add_subdirectory(core)
add_subdirectory(lockstep)
add_subdirectory(tools)
add_subdirectory(node)
