# swarm_monitor_core: the monitor's logic without DDS (aggregation, rates,
# formation error, progress, QoS comparison, alerts, JSON and table output).
add_library(swarm_monitor_core STATIC
  src/params.cpp
  src/sliding_rate.cpp
  src/qos_compat.cpp
  src/formation_error.cpp
  src/mission_progress.cpp
  src/swarm_view.cpp
  src/render_json.cpp
  src/render_table.cpp
)
target_include_directories(swarm_monitor_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(swarm_monitor_core PUBLIC swarm_common swarm_formation swarm_metrics swarm_mapshare Eigen3::Eigen
                      nlohmann_json::nlohmann_json)
swarm_target_settings(swarm_monitor_core)

# swarm_monitor_node: the thin DDS part (readers on the swarm topics, the
# built-in discovery topics, the status listener) feeding the core.
add_library(swarm_monitor_node STATIC
  node/monitor_node.cpp
  node/builtin_topics.cpp
)
target_include_directories(swarm_monitor_node PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/node)
target_link_libraries(swarm_monitor_node PUBLIC swarm_monitor_core swarm_dds)
swarm_target_settings(swarm_monitor_node)

# swarm-monitor: passive DDS observer of the swarm.
add_executable(swarm-monitor node/main.cpp)
target_link_libraries(swarm-monitor PRIVATE swarm_monitor_node CLI11::CLI11)
swarm_target_settings(swarm-monitor)
