add_subdirectory(core)
add_subdirectory(commands)
add_subdirectory(node)
add_subdirectory(monitor)
