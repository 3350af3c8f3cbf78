# agent executable: the thin DDS node around the agent's core libraries.
add_executable(agent main.cpp agent_node.cpp agent_membership.cpp agent_rejoin.cpp)
target_link_libraries(agent PRIVATE agent_flight agent_mission swarm_membership agent_core agent_perception agent_planner swarm_bspline swarm_exploredmap swarm_vehicle swarm_dds CLI11::CLI11)
swarm_target_settings(agent)
