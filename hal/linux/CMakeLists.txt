# The programs of the robot's computer and of the operator's side: teleop_onboard (the core
# behind the authenticated link, with the simulated robot) and teleop_send (tools/send).
add_library(teleop_onboard_lib STATIC
  onboard/onboard_options.cpp
  onboard/realtime.cpp
  onboard/sim_robot.cpp
  onboard/bus_robot.cpp
  onboard/ros2_bus.cpp
  onboard/unitree_bus.cpp
  onboard/onboard_app.cpp
  send/send_options.cpp
  send/send_app.cpp
)
target_link_libraries(teleop_onboard_lib PUBLIC teleop_host_sim_world teleop_hal)
# The operator page's HTTPS + WebSocket server (libwebsockets). Debian's arm64 package cannot
# be installed beside the amd64 one (their lws_config.h differ), so the aarch64 cross build
# has no page server; built natively on the robot's computer it has one.
if(NOT CMAKE_CROSSCOMPILING)
  find_path(LWS_INCLUDE_DIR libwebsockets.h REQUIRED)
  find_library(LWS_LIBRARY websockets REQUIRED)
  find_package(OpenSSL REQUIRED)  # libwebsockets' TLS; the page server checks the certificate
  target_sources(teleop_onboard_lib PRIVATE onboard/operator_page_server.cpp)
  target_include_directories(teleop_onboard_lib SYSTEM PRIVATE ${LWS_INCLUDE_DIR})
  target_link_libraries(teleop_onboard_lib PRIVATE ${LWS_LIBRARY} OpenSSL::SSL)
  target_compile_definitions(teleop_onboard_lib PUBLIC TELEOP_ONBOARD_PAGE=1
    TELEOP_OPERATOR_PAGE_DIR="${PROJECT_SOURCE_DIR}/tools/operator")
endif()
if(TARGET teleop_host_sim)
  # The pictures of a host_sim run, where cairo is there (not in the aarch64 build).
  target_link_libraries(teleop_onboard_lib PUBLIC teleop_host_sim)
  target_compile_definitions(teleop_onboard_lib PRIVATE TELEOP_ONBOARD_PICTURES=1)
endif()

add_executable(teleop_onboard onboard/main.cpp)
target_link_libraries(teleop_onboard PRIVATE teleop_onboard_lib)
add_executable(teleop_send send/main.cpp)
target_link_libraries(teleop_send PRIVATE teleop_onboard_lib)
