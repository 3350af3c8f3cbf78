# swarm_console_core: the console's logic without DDS or HTTP (parameters,
# access rule and token check, command request validation, the page's JSON
# state, the hand-over between the DDS and HTTP threads, the mission editor
# that plans with the ground station's route making, the explored-map layer
# over the ground station's live map).
add_library(swarm_console_core STATIC
  src/params.cpp
  src/access.cpp
  src/command_request.cpp
  src/console_model.cpp
  src/explored_layer.cpp
  src/link_quality.cpp
  src/prize_book.cpp
  src/state_channel.cpp
  src/mission_editor.cpp
)
target_include_directories(swarm_console_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(swarm_console_core PUBLIC swarm_monitor_core groundstation_mission groundstation_core swarm_world swarm_common Eigen3::Eigen
                      nlohmann_json::nlohmann_json)
swarm_target_settings(swarm_console_core)

# swarm-console: the monitor's DDS readers feeding the core, civetweb serving
# the page, commands through the ground station's command path, dispatch
# through its dispatch node.
add_executable(swarm-console node/main.cpp node/http_server.cpp node/dispatcher.cpp)
target_link_libraries(swarm-console PRIVATE swarm_console_core swarm_monitor_node
                      groundstation_command_sender groundstation_dispatch civetweb::civetweb CLI11::CLI11)
swarm_target_settings(swarm-console)

# The page's files next to the executables (main.cpp finds them there).
file(GLOB SWARM_CONSOLE_WEB_FILES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/web/*)
set(SWARM_CONSOLE_WEB_DIR ${CMAKE_BINARY_DIR}/share/swarm-console/web)
set(web_outputs "")
foreach(f ${SWARM_CONSOLE_WEB_FILES})
  get_filename_component(name ${f} NAME)
  add_custom_command(OUTPUT ${SWARM_CONSOLE_WEB_DIR}/${name}
    COMMAND ${CMAKE_COMMAND} -E copy_if_different ${f} ${SWARM_CONSOLE_WEB_DIR}/${name}
    DEPENDS ${f})
  list(APPEND web_outputs ${SWARM_CONSOLE_WEB_DIR}/${name})
endforeach()
add_custom_target(swarm_console_web ALL DEPENDS ${web_outputs})
add_dependencies(swarm-console swarm_console_web)
