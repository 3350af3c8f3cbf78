# groundstation executable: the thin DDS node around groundstation_core.
add_executable(groundstation main.cpp dispatch_node.cpp mission_config.cpp command_cli.cpp)
target_link_libraries(groundstation PRIVATE groundstation_commands groundstation_core swarm_formation swarm_exploredmap swarm_metrics swarm_dds CLI11::CLI11)
swarm_target_settings(groundstation)
