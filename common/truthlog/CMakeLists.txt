# swarm_truthlog: ground-truth log (UAV states and simulation events) written
# by simworld and read by the evaluation tool. Format: README.md here.
add_library(swarm_truthlog STATIC
  src/csv_fields.cpp
  src/truth_log_writer.cpp
  src/truth_log_reader.cpp
)
target_include_directories(swarm_truthlog PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(swarm_truthlog PUBLIC Eigen3::Eigen)
swarm_target_settings(swarm_truthlog)
