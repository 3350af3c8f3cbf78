cmake_minimum_required(VERSION 3.22)
project(uav_swarm VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
# The default build (RelWithDebInfo) keeps line tables only (-g1): file and
# line in crash, sanitizer and profiler backtraces, without the variable
# and type information of -g, which made the objects 4-8 times larger and
# cost 10-30 % more compile time. A Debug build has everything; flags given
# on the command line are kept. Debug information never changes the code.
foreach(_lang C CXX)
  if(CMAKE_${_lang}_FLAGS_RELWITHDEBINFO STREQUAL "-O2 -g -DNDEBUG")
    set(CMAKE_${_lang}_FLAGS_RELWITHDEBINFO "-O2 -g1 -DNDEBUG" CACHE STRING
        "Flags of the RelWithDebInfo build (line tables only)" FORCE)
  endif()
endforeach()
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

list(APPEND CMAKE_MODULE_PATH ${CMAKE_SOURCE_DIR}/cmake)
# -DSWARM_SANITIZE=address,undefined or =thread instruments every target.
include(Sanitize)
include(Linker)
include(Dependencies)
include(SwarmTarget)
include(GoogleTest)
enable_testing()

# The libFuzzer build of tests/fuzz only (clang; tests/fuzz/run_fuzz.sh).
option(SWARM_FUZZ_BUILD "Build only the libFuzzer targets of tests/fuzz (clang)" OFF)
if(SWARM_FUZZ_BUILD)
  set(_swarm_fuzz_flags -fsanitize=fuzzer-no-link,address,undefined
                        -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  add_compile_options(${_swarm_fuzz_flags})
  add_link_options(-fsanitize=address,undefined)
  add_subdirectory(idl)
  add_subdirectory(tests/fuzz)
  return()
endif()

add_subdirectory(idl)
add_subdirectory(common)
add_subdirectory(simworld)
add_subdirectory(agent)
add_subdirectory(groundstation)
add_subdirectory(tests)

# Each process is its own core plus a thin node; types two processes share
# live in common/. No process links another process's core.
include(LinkCheck)
set(_swarm_boundary_why "Move the shared type into common/ instead.")
swarm_forbid_links(TARGET simworld FORBID "^agent_" "^groundstation_" "^swarm_eval" "^swarm_monitor"
                   WHY "${_swarm_boundary_why}")
swarm_forbid_links(TARGET groundstation FORBID "^agent_" "^simworld_" WHY "${_swarm_boundary_why}")
swarm_forbid_links(TARGET swarm-eval FORBID "^agent_" "^simworld_" WHY "${_swarm_boundary_why}")
swarm_forbid_links(TARGET swarm-monitor FORBID "^agent_" "^simworld_" WHY "${_swarm_boundary_why}")
swarm_forbid_links(TARGET agent FORBID "^simworld_" "^groundstation_" "^swarm_eval" "^swarm_monitor"
                   WHY "${_swarm_boundary_why}")
