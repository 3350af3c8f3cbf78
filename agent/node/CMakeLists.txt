# agent executable: the thin DDS node around the agent's core (agent_runtime).
add_executable(agent main.cpp agent_node.cpp)
target_link_libraries(agent PRIVATE agent_runtime swarm_dds CLI11::CLI11)
swarm_target_settings(agent)
