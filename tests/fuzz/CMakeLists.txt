# Fuzz targets for every parser and validator that takes outside input
# (README.md here). One harness source per target, built two ways:
#
# - In the ordinary build (any compiler) each harness links a small replay
#   main and the project's libraries; `fuzz_replay.<target>` (label unit)
#   runs the seed and regression corpus, so every input that once crashed
#   stays a test without clang.
# - With -DSWARM_FUZZ_BUILD=ON (clang only; tests/fuzz/run_fuzz.sh
#   configures it in its own build directory) only the parser sources are
#   compiled, instrumented for libFuzzer, ASan and UBSan, and each harness
#   is a libFuzzer binary. The `fuzz` label runs a short bounded fuzz run of
#   every target through that script.

# name | harness | libraries of the ordinary build
set(SWARM_FUZZ_TARGETS
    "scenario|fuzz_scenario.cpp|swarm_common"
    "world|fuzz_world.cpp|swarm_world"
    "vehicle|fuzz_vehicle.cpp|swarm_vehicle"
    "planner|fuzz_planner.cpp|agent_planner"
    "poi_csv|fuzz_poi_csv.cpp|groundstation_core"
    "poi_yaml|fuzz_poi_yaml.cpp|groundstation_core"
    "toptw|fuzz_toptw.cpp|groundstation_core"
    "tsptw|fuzz_tsptw.cpp|groundstation_core"
    "fleet_csv|fuzz_fleet_csv.cpp|groundstation_core"
    "dds_validate|fuzz_dds_validate.cpp|swarm_dds"
    "dds_convert|fuzz_dds_convert.cpp|swarm_dds"
    "map_update|fuzz_map_update.cpp|swarm_mapshare"
    "live_map|fuzz_live_map.cpp|groundstation_core")

set(SWARM_FUZZ_SCRIPT ${CMAKE_CURRENT_SOURCE_DIR}/run_fuzz.sh)

if(SWARM_FUZZ_BUILD)
  include(${CMAKE_CURRENT_SOURCE_DIR}/FuzzLibraries.cmake)
endif()

foreach(entry IN LISTS SWARM_FUZZ_TARGETS)
  string(REPLACE "|" ";" fields "${entry}")
  list(GET fields 0 name)
  list(GET fields 1 harness)
  list(GET fields 2 libs)
  set(target fuzz_${name})
  if(SWARM_FUZZ_BUILD)
    add_executable(${target} ${harness})
    target_link_libraries(${target} PRIVATE fuzz_parsers)
    target_link_options(${target} PRIVATE -fsanitize=fuzzer)
  else()
    add_executable(${target} ${harness} replay_main.cpp)
    target_link_libraries(${target} PRIVATE ${libs})
    add_test(NAME fuzz_replay.${name}
             COMMAND ${target} ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name})
    set_tests_properties(fuzz_replay.${name} PROPERTIES LABELS unit TIMEOUT 60)
    # The short fuzz run: libFuzzer in the clang build directory the
    # fuzz.build test makes (skipped, exit 77, without clang); 1000 inputs
    # from a fixed seed, at most 15 s on a slow machine.
    add_test(NAME fuzz.${name}
             COMMAND bash ${SWARM_FUZZ_SCRIPT} --build-dir ${CMAKE_BINARY_DIR}/fuzz
                     --target ${name} --runs 1000 --seconds 15 --no-build)
    set_tests_properties(fuzz.${name} PROPERTIES LABELS fuzz TIMEOUT 60 SKIP_RETURN_CODE 77
                         FIXTURES_REQUIRED swarm_fuzz_build)
  endif()
  swarm_target_settings(${target})
  target_include_directories(${target} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(${target} PRIVATE SWARM_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
  set_target_properties(${target} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin/fuzz)
endforeach()

if(NOT SWARM_FUZZ_BUILD)
  add_test(NAME fuzz.build COMMAND bash ${SWARM_FUZZ_SCRIPT} --build-dir ${CMAKE_BINARY_DIR}/fuzz
                                   --build-only)
  set_tests_properties(fuzz.build PROPERTIES LABELS fuzz TIMEOUT 600 SKIP_RETURN_CODE 77
                       FIXTURES_SETUP swarm_fuzz_build)
endif()
