add_subdirectory(simworld)
add_subdirectory(agent)
add_subdirectory(perception)
add_subdirectory(groundstation)
