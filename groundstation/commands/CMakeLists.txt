# groundstation_commands: CLI11 subcommands without DDS (plan, fleet), called
# from the groundstation main.
add_library(groundstation_commands STATIC
  src/fleet_command.cpp
  src/plan_command.cpp
)
target_include_directories(groundstation_commands PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(groundstation_commands PUBLIC groundstation_core CLI11::CLI11)
swarm_target_settings(groundstation_commands)
