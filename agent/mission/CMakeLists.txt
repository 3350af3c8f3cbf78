# The agent's mission state machine (no DDS).
add_library(agent_mission STATIC src/mission_state.cpp)
target_include_directories(agent_mission PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(agent_mission PUBLIC swarm_common)
swarm_target_settings(agent_mission)
