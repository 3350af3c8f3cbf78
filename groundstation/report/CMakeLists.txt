# swarm-report: the paper's tables for one run.
add_executable(swarm-report report_main.cpp)
target_link_libraries(swarm-report PRIVATE swarm_metrics swarm_truthlog swarm_common CLI11::CLI11 nlohmann_json::nlohmann_json)
swarm_target_settings(swarm-report)
