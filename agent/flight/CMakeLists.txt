# agent_flight: what the UAV flies in each mission state (no DDS).
add_library(agent_flight STATIC src/flight_manager.cpp src/late_takeoff.cpp src/yaw_steering.cpp)
target_include_directories(agent_flight PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(agent_flight PUBLIC agent_core agent_mission swarm_membership agent_planner swarm_bspline swarm_vehicle)
swarm_target_settings(agent_flight)
