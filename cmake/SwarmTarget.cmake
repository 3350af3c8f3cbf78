# Per-target compile settings shared by every library, executable and test.
# Warnings are on everywhere; fast-math is deliberately never enabled (the
# planner and the simulator rely on IEEE semantics for NaN checks).
function(swarm_target_settings target)
  target_compile_features(${target} PUBLIC cxx_std_20)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wnon-virtual-dtor -Wvla)
endfunction()

# The loopback-only Cyclone DDS configuration every local run and test uses.
set(SWARM_LOCAL_DDS_URI "file://${CMAKE_SOURCE_DIR}/deploy/cyclonedds/local.xml")

# swarm_add_test(NAME name SOURCES a.cpp ... LIBS lib ... LABELS unit ... [DDS])
# Builds a GoogleTest executable into build/bin/tests and registers each of its
# tests with CTest under the given labels. DDS tests run with the loopback
# configuration (DESIGN.md) and must each use their own domain id.
function(swarm_add_test)
  cmake_parse_arguments(T "DDS" "NAME;TIMEOUT" "SOURCES;LIBS;LABELS" ${ARGN})
  add_executable(${T_NAME} ${T_SOURCES})
  swarm_target_settings(${T_NAME})
  target_link_libraries(${T_NAME} PRIVATE ${T_LIBS} GTest::gtest GTest::gtest_main)
  set_target_properties(${T_NAME} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin/tests)
  if(NOT T_TIMEOUT)
    set(T_TIMEOUT 120)
  endif()
  # Tests find the source tree (configs, worlds) and the executables here.
  target_compile_definitions(${T_NAME} PRIVATE
    SWARM_SOURCE_DIR="${CMAKE_SOURCE_DIR}" SWARM_BIN_DIR="${CMAKE_BINARY_DIR}/bin")
  set(env "")
  if(T_DDS)
    set(env "CYCLONEDDS_URI=${SWARM_LOCAL_DDS_URI}")
  endif()
  gtest_discover_tests(${T_NAME}
    PROPERTIES LABELS "${T_LABELS}" TIMEOUT ${T_TIMEOUT} ENVIRONMENT "${env}"
    DISCOVERY_TIMEOUT 30)
endfunction()

# swarm_add_benchmark(NAME name SOURCES a.cpp ... LIBS lib ...)
# Google Benchmark executables live in build/bin/bench; they are not tests.
function(swarm_add_benchmark)
  cmake_parse_arguments(B "" "NAME" "SOURCES;LIBS" ${ARGN})
  add_executable(${B_NAME} ${B_SOURCES})
  swarm_target_settings(${B_NAME})
  target_link_libraries(${B_NAME} PRIVATE ${B_LIBS} benchmark::benchmark benchmark::benchmark_main)
  set_target_properties(${B_NAME} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin/bench)
endfunction()
