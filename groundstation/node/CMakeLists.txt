# groundstation_command_sender: the mission command path over DDS, shared by
# `groundstation command` and swarm-console.
add_library(groundstation_command_sender STATIC command_sender.cpp)
target_include_directories(groundstation_command_sender PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(groundstation_command_sender PUBLIC swarm_dds swarm_common)
swarm_target_settings(groundstation_command_sender)

# groundstation_mission: the scenario's mission and the route the ground
# station flies (planned from POIs and timed with the central reference),
# without DDS; shared by the groundstation executable and swarm-console.
add_library(groundstation_mission STATIC mission_config.cpp)
target_include_directories(groundstation_mission PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(groundstation_mission PUBLIC groundstation_core swarm_formation swarm_common)
swarm_target_settings(groundstation_mission)

# groundstation_dispatch: the DDS node that publishes a mission, sends
# EXECUTE once every agent holds it and follows it to the end; the
# groundstation executable and swarm-console's dispatch run it.
add_library(groundstation_dispatch STATIC dispatch_node.cpp)
target_include_directories(groundstation_dispatch PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(groundstation_dispatch PUBLIC groundstation_mission groundstation_core swarm_formation swarm_dds swarm_common)
swarm_target_settings(groundstation_dispatch)

# groundstation executable: the thin DDS node around groundstation_core.
add_executable(groundstation main.cpp command_cli.cpp live_map_node.cpp)
target_link_libraries(groundstation PRIVATE groundstation_dispatch groundstation_command_sender groundstation_mission groundstation_commands groundstation_core swarm_formation swarm_exploredmap swarm_metrics swarm_dds CLI11::CLI11 nlohmann_json::nlohmann_json)
swarm_target_settings(groundstation)
