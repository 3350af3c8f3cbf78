# swarm-worldgen: seeded forest world generator writing world YAML.
add_executable(swarm-worldgen worldgen_main.cpp)
target_link_libraries(swarm-worldgen PRIVATE simworld_core CLI11::CLI11)
swarm_target_settings(swarm-worldgen)
