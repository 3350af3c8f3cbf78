# Unit tests of the ground station's libraries, one folder each, and the
# monitor's and swarm-eval's process-level tests.
add_subdirectory(core)
add_subdirectory(commands)
add_subdirectory(monitor)
add_subdirectory(node)
add_subdirectory(console)
add_subdirectory(eval)
