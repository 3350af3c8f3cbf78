# Unit tests of the agent's libraries, one folder each.
add_subdirectory(core)
add_subdirectory(flight)
add_subdirectory(mission)
add_subdirectory(perception)
add_subdirectory(planner)
add_subdirectory(runtime)
