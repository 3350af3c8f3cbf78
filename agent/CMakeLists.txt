add_subdirectory(core)
add_subdirectory(mission)
add_subdirectory(perception)
add_subdirectory(node)
