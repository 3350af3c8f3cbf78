# swarm-monitor: passive DDS observer of the swarm.
add_executable(swarm-monitor monitor.cpp)
target_link_libraries(swarm-monitor PRIVATE swarm_dds CLI11::CLI11 nlohmann_json::nlohmann_json)
swarm_target_settings(swarm-monitor)
