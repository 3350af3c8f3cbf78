# swarm_bspline: uniform B-splines of degree 1..5 (evaluation, derivatives,
# state <-> control points, least-squares fitting) and the plain-data form of
# the swarm/trajectory message. Pure math, no DDS.
add_library(swarm_bspline STATIC
  src/segment_basis.cpp
  src/uniform_bspline.cpp
  src/fitting.cpp
  src/trajectory_message.cpp
)
target_include_directories(swarm_bspline PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(swarm_bspline PUBLIC Eigen3::Eigen)
swarm_target_settings(swarm_bspline)
