# The fuzz build (SWARM_FUZZ_BUILD, clang): only the sources the harnesses
# exercise, in one library, so the instrumented build stays small. A parser
# that moves to another file shows up here as a link error of the fuzz
# build, which the `fuzz` label runs.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "SWARM_FUZZ_BUILD needs clang (libFuzzer); configure with "
                      "-DCMAKE_CXX_COMPILER=clang++ -DCMAKE_C_COMPILER=clang")
endif()
set(_src ${CMAKE_SOURCE_DIR})
add_library(fuzz_parsers STATIC
  ${_src}/common/src/config.cpp
  ${_src}/common/src/scenario.cpp
  ${_src}/common/world/src/world_spec.cpp
  ${_src}/common/vehicle/src/vehicle_params.cpp
  ${_src}/common/bspline/src/segment_basis.cpp
  ${_src}/common/bspline/src/uniform_bspline.cpp
  ${_src}/common/bspline/src/trajectory_message.cpp
  ${_src}/common/dds/src/validate.cpp
  ${_src}/common/mapshare/src/map_update.cpp
  ${_src}/common/mapshare/src/run_codec.cpp
  ${_src}/common/exploredmap/src/explored_map.cpp
  ${_src}/common/exploredmap/src/merge.cpp
  ${_src}/common/dds/src/convert/trajectory.cpp
  ${_src}/common/dds/src/convert/mission.cpp
  ${_src}/agent/planner/src/planner_params.cpp
  ${_src}/agent/planner/src/guide_path.cpp
  ${_src}/groundstation/core/src/benchmark_io.cpp
  ${_src}/groundstation/core/src/fleet.cpp
  ${_src}/groundstation/core/src/live_explored_map.cpp
  ${_src}/groundstation/core/src/planning_problem.cpp
  ${_src}/groundstation/core/src/poi_csv.cpp
  ${_src}/groundstation/core/src/poi_yaml.cpp
  ${_src}/groundstation/core/src/text_file.cpp
)
target_include_directories(fuzz_parsers PUBLIC
  ${_src}/common/include ${_src}/common/world/include ${_src}/common/vehicle/include
  ${_src}/common/bspline/include ${_src}/common/dds/include ${_src}/common/mapshare/include
  ${_src}/common/exploredmap/include
  ${_src}/agent/planner/include
  ${_src}/agent/perception/include ${_src}/agent/core/include ${_src}/common/formation/include
  ${_src}/common/trajectory/include
  ${_src}/groundstation/core/include
  PRIVATE ${_src}/groundstation/core/src ${_src}/common/dds/src)
target_link_libraries(fuzz_parsers PUBLIC swarm_idl yaml-cpp Eigen3::Eigen spdlog::spdlog octomap::octomap)
swarm_target_settings(fuzz_parsers)
