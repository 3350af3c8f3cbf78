# simworld executable: the thin DDS node around simworld_core.
add_executable(simworld main.cpp simworld_node.cpp simworld_liveness.cpp)
target_link_libraries(simworld PRIVATE simworld_core simworld_lockstep swarm_formation swarm_truthlog swarm_dds CLI11::CLI11)
swarm_target_settings(simworld)
