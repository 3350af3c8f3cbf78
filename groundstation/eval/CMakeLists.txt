# swarm-eval: seeded repeated missions, DESIGN.md's measured outcomes, the
# paper's tables and figures. swarm_eval_core is the testable part (no DDS,
# no processes); the executable only starts the launcher and waits.
add_library(swarm_eval_core STATIC
  src/evaluation_params.cpp
  src/figures.cpp
  src/mission_report.cpp
  src/results_io.cpp
  src/run_coverage.cpp
  src/run_data.cpp
  src/run_evaluation.cpp
  src/run_scenario.cpp
  src/summary.cpp
)
target_include_directories(swarm_eval_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(swarm_eval_core
  PUBLIC swarm_metrics swarm_common swarm_truthlog swarm_world swarm_formation nlohmann_json::nlohmann_json
  PRIVATE groundstation_core swarm_vehicle yaml-cpp opencv::core opencv::imgproc opencv::imgcodecs)
swarm_target_settings(swarm_eval_core)

add_executable(swarm-eval app/eval_main.cpp app/child_process.cpp)
target_link_libraries(swarm-eval PRIVATE swarm_eval_core swarm_common CLI11::CLI11)
target_compile_definitions(swarm-eval PRIVATE SWARM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
swarm_target_settings(swarm-eval)
