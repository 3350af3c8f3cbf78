# The lockstep clock protocol's bookkeeping (no DDS): who is live, who has
# answered the current tick, who timed out.
add_library(simworld_lockstep STATIC src/lockstep.cpp src/writer_liveliness.cpp)
target_include_directories(simworld_lockstep PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(simworld_lockstep PUBLIC swarm_common)
swarm_target_settings(simworld_lockstep)
