cmake_minimum_required(VERSION 3.16)
project(overwatch_nodes CXX)

# The DDS deployment: thin executables over small libraries.
#   overwatch_nodes_ipc    world IPC (wire, sockets, client), RobotBackend + SimBackend; no DDS
#   overwatch_nodes_world  the world server over overwatch_sim; no DDS
#   overwatch_nodes_report the deployment's report (logs replayed into overwatch_mission)
#   overwatch_nodes_logic  DDS-free node logic (watchdog, companion monitor, behavior driver)
#   overwatch_nodes_dds    the node classes on overwatch_dds
find_package(overwatch_cmake REQUIRED)
find_package(overwatch_core REQUIRED)
find_package(overwatch_sim REQUIRED)
find_package(overwatch_mission REQUIRED)
find_package(overwatch_dds REQUIRED)
# The installed overwatch_core export names its target overwatch::overwatch_core; accept both.
if(NOT TARGET overwatch::core)
  add_library(overwatch::core INTERFACE IMPORTED)
  target_link_libraries(overwatch::core INTERFACE overwatch::overwatch_core)
endif()
find_package(CLI11 REQUIRED)
find_package(nlohmann_json REQUIRED)

set(NODES_INCLUDE $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)

add_library(overwatch_nodes_ipc
  src/world/wire.cpp
  src/world/unix_socket.cpp
  src/world/protocol.cpp
  src/world/world_client.cpp
  src/world/pacer.cpp
  src/backend/sim_backend.cpp
  src/backend/backend_factory.cpp
  src/util/shutdown_signal.cpp
  src/util/cpu_usage.cpp)
overwatch_target_defaults(overwatch_nodes_ipc)
target_include_directories(overwatch_nodes_ipc PUBLIC ${NODES_INCLUDE})
target_link_libraries(overwatch_nodes_ipc PUBLIC overwatch::core)

add_library(overwatch_nodes_world
  src/world/world_dispatch.cpp
  src/world/world_server.cpp
  src/world/world_loop.cpp
  src/report/truth_log.cpp)
overwatch_target_defaults(overwatch_nodes_world)
target_link_libraries(overwatch_nodes_world PUBLIC overwatch_nodes_ipc overwatch::sim)


# The deployment's report: truth + behavior logs replayed into overwatch_mission's metrics.
add_library(overwatch_nodes_report
  src/report/behavior_log.cpp
  src/report/deploy_report.cpp)
overwatch_target_defaults(overwatch_nodes_report)
target_link_libraries(overwatch_nodes_report PUBLIC overwatch_nodes_world overwatch::mission
                                                    nlohmann_json::nlohmann_json)

add_executable(overwatch_deploy_report apps/deploy_report_main.cpp)
overwatch_target_defaults(overwatch_deploy_report)
target_link_libraries(overwatch_deploy_report PRIVATE overwatch_nodes_report overwatch::dds CLI11::CLI11)

# The nodes' DDS-free logic: command watchdog, companion monitor, behavior driver.
add_library(overwatch_nodes_logic
  src/bridge/command_watchdog.cpp
  src/behavior/companion_monitor.cpp
  src/behavior/behavior_driver.cpp)
overwatch_target_defaults(overwatch_nodes_logic)
target_link_libraries(overwatch_nodes_logic PUBLIC overwatch_nodes_report overwatch::mission)

# The DDS side: one node class per executable.
add_library(overwatch_nodes_dds
  src/bridge/bridge_node.cpp
  src/behavior/behavior_node.cpp
  src/map/map_inputs.cpp
  src/map/map_server_node.cpp)
overwatch_target_defaults(overwatch_nodes_dds)
target_link_libraries(overwatch_nodes_dds PUBLIC overwatch_nodes_logic overwatch::dds)

foreach(_app world bridge behavior map_server)
  add_executable(overwatch_${_app} apps/${_app}_main.cpp)
  overwatch_target_defaults(overwatch_${_app})
  target_link_libraries(overwatch_${_app} PRIVATE overwatch_nodes_dds CLI11::CLI11
                                                 nlohmann_json::nlohmann_json)
endforeach()

install(TARGETS overwatch_world overwatch_bridge overwatch_behavior overwatch_map_server
                overwatch_deploy_report RUNTIME DESTINATION bin)

include(CTest)
if(BUILD_TESTING)
  overwatch_add_gtest(overwatch_nodes_ipc_test LABEL unit
    SOURCES test/wire_test.cpp test/protocol_test.cpp test/unix_socket_test.cpp
            test/pacer_test.cpp test/world_client_test.cpp
    LIBS overwatch_nodes_ipc)
  overwatch_add_gtest(overwatch_nodes_world_test LABEL integration
    SOURCES test/world_server_test.cpp
    LIBS overwatch_nodes_world)
  overwatch_add_gtest(overwatch_nodes_report_test LABEL unit
    SOURCES test/deploy_report_test.cpp
    LIBS overwatch_nodes_report)
  overwatch_add_gtest(overwatch_nodes_logic_test LABEL unit
    SOURCES test/node_logic_test.cpp
    LIBS overwatch_nodes_logic)

  # Bad command lines, environments and files for every executable and launch script: each case
  # runs the real program and expects exit 2 with one line; none starts a DDS participant.
  # Label integration (not e2e): the cases run in parallel; select them with `ctest -R CliBad`.
  find_package(GTest REQUIRED)
  include(GoogleTest)
  add_executable(overwatch_nodes_cli_test test/cli_bad_input_test.cpp)
  overwatch_target_defaults(overwatch_nodes_cli_test)
  target_link_libraries(overwatch_nodes_cli_test PRIVATE GTest::gtest GTest::gtest_main)
  target_compile_definitions(overwatch_nodes_cli_test PRIVATE
    OVERWATCH_NODES_BIN_DIR="${CMAKE_CURRENT_BINARY_DIR}"
    OVERWATCH_SOURCE_ROOT="${CMAKE_CURRENT_SOURCE_DIR}/../..")
  add_dependencies(overwatch_nodes_cli_test overwatch_world overwatch_bridge overwatch_behavior
                   overwatch_map_server overwatch_deploy_report)
  gtest_discover_tests(overwatch_nodes_cli_test DISCOVERY_TIMEOUT 60
                       PROPERTIES TIMEOUT 120 LABELS integration)

  # DDS end to end: real processes on loopback, each test on its own domain id (220-229).
  # Longer than overwatch_add_gtest's 300 s limit: a whole mission runs in each mission test.
  find_package(GTest REQUIRED)
  include(GoogleTest)
  add_executable(overwatch_nodes_e2e_test test/e2e_bridge_test.cpp test/e2e_companion_test.cpp
                                          test/e2e_mission_test.cpp
                                          test/e2e_launch_test.cpp
                                          test/e2e_map_server_test.cpp
                                          test/e2e_secure_test.cpp
                                          test/e2e_netns_test.cpp)
  overwatch_target_defaults(overwatch_nodes_e2e_test)
  target_link_libraries(overwatch_nodes_e2e_test PRIVATE overwatch_nodes_dds GTest::gtest
                                                         GTest::gtest_main)
  target_compile_definitions(overwatch_nodes_e2e_test PRIVATE
    OVERWATCH_NODES_BIN_DIR="${CMAKE_CURRENT_BINARY_DIR}"
    OVERWATCH_SOURCE_ROOT="${CMAKE_CURRENT_SOURCE_DIR}/../..")
  add_dependencies(overwatch_nodes_e2e_test overwatch_world overwatch_bridge overwatch_behavior
                   overwatch_map_server overwatch_deploy_report)
  gtest_discover_tests(overwatch_nodes_e2e_test DISCOVERY_TIMEOUT 60
                       PROPERTIES TIMEOUT 1800 RUN_SERIAL TRUE LABELS e2e)
endif()
