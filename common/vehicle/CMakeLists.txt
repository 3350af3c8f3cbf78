# swarm_vehicle: multirotor model parameters shared by the simulator (plant)
# and the agent's controller (allocation), loaded from config/vehicles/*.yaml.
add_library(swarm_vehicle STATIC
  src/vehicle_params.cpp
)
target_include_directories(swarm_vehicle PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(swarm_vehicle PUBLIC swarm_common Eigen3::Eigen)
swarm_target_settings(swarm_vehicle)
