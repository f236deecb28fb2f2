cmake_minimum_required(VERSION 3.16)
project(overwatch_nodes CXX)

# The DDS deployment: thin executables over small libraries.
#   overwatch_nodes_ipc    world IPC (wire, sockets, client), WorldRobot (robot::Robot over it);
#                          no DDS
#   overwatch_nodes_logs   the deployment's log formats (truth log, behavior log); no DDS
#   overwatch_nodes_world  the world server over overwatch_sim; no DDS
#   overwatch_nodes_logic  DDS-free node logic (watchdog, companion monitor, behavior driver)
#   overwatch_nodes_dds    the node classes on overwatch_dds
# The robot's executables (overwatch_behavior, overwatch_bridge) link neither overwatch_sim nor
# overwatch_mission (checked below); only overwatch_world links the simulator. The deployment's
# report, which replays the logs into overwatch_mission's metrics, is package overwatch_report.
find_package(overwatch_cmake REQUIRED)
find_package(overwatch_util REQUIRED)
find_package(overwatch_log REQUIRED)
find_package(overwatch_robot REQUIRED)
find_package(overwatch_core REQUIRED)
find_package(overwatch_sim REQUIRED)
find_package(overwatch_dds REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(spdlog REQUIRED)  # the libraries log through spdlog's default logger

set(NODES_INCLUDE $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                  $<INSTALL_INTERFACE:include>)

add_library(overwatch_nodes_ipc
  src/world/wire.cpp
  src/world/unix_socket.cpp
  src/world/protocol.cpp
  src/world/world_client.cpp
  src/world/pacer.cpp
  src/backend/world_robot.cpp
  src/backend/backend_factory.cpp
  src/util/shutdown_signal.cpp
  src/util/cpu_usage.cpp
  src/util/wake_set.cpp)
overwatch_target_defaults(overwatch_nodes_ipc)
set_target_properties(overwatch_nodes_ipc PROPERTIES EXPORT_NAME nodes_ipc)
target_include_directories(overwatch_nodes_ipc PUBLIC ${NODES_INCLUDE})
target_link_libraries(overwatch_nodes_ipc PUBLIC overwatch::robot overwatch::overwatch_core
                                                 overwatch::util spdlog::spdlog)

# The log formats the world and the behavior nodes write and overwatch_report reads.
add_library(overwatch_nodes_logs
  src/report/behavior_log.cpp
  src/report/truth_log.cpp)
overwatch_target_defaults(overwatch_nodes_logs)
set_target_properties(overwatch_nodes_logs PROPERTIES EXPORT_NAME nodes_logs)
target_link_libraries(overwatch_nodes_logs PUBLIC overwatch_nodes_ipc
                                           PRIVATE nlohmann_json::nlohmann_json)

add_library(overwatch_nodes_world
  src/world/world_dispatch.cpp
  src/world/world_server.cpp
  src/world/world_loop.cpp)
overwatch_target_defaults(overwatch_nodes_world)
target_link_libraries(overwatch_nodes_world PUBLIC overwatch_nodes_logs overwatch::sim)

# The nodes' DDS-free logic: command watchdog, companion and team monitors, resume guard, command
# heartbeat, behavior driver.
add_library(overwatch_nodes_logic
  src/bridge/command_watchdog.cpp
  src/behavior/companion_monitor.cpp
  src/behavior/team_monitor.cpp
  src/behavior/command_heartbeat.cpp
  src/behavior/resume_guard.cpp
  src/behavior/behavior_driver.cpp)
overwatch_target_defaults(overwatch_nodes_logic)
target_link_libraries(overwatch_nodes_logic PUBLIC overwatch_nodes_logs)

# The DDS side: one node class per executable.
add_library(overwatch_nodes_dds
  src/bridge/bridge_node.cpp
  src/behavior/behavior_node.cpp
  src/behavior/cover_link.cpp
  src/map/cover_wire.cpp
  src/map/map_inputs.cpp
  src/map/map_server_node.cpp)
overwatch_target_defaults(overwatch_nodes_dds)
target_link_libraries(overwatch_nodes_dds PUBLIC overwatch_nodes_logic overwatch::dds)

foreach(_app world bridge behavior map_server)
  add_executable(overwatch_${_app} apps/${_app}_main.cpp)
  overwatch_target_defaults(overwatch_${_app})
  target_link_libraries(overwatch_${_app} PRIVATE overwatch_nodes_dds overwatch::log CLI11::CLI11
                                                 nlohmann_json::nlohmann_json)
endforeach()
target_link_libraries(overwatch_world PRIVATE overwatch_nodes_world)

install(TARGETS overwatch_world overwatch_bridge overwatch_behavior overwatch_map_server
        RUNTIME DESTINATION bin)
# The IPC and the log formats, for overwatch_report (and tools that read the logs).
install(TARGETS overwatch_nodes_ipc overwatch_nodes_logs EXPORT overwatch_nodesTargets
  ARCHIVE DESTINATION lib LIBRARY DESTINATION lib RUNTIME DESTINATION bin)
install(DIRECTORY include/ DESTINATION include)
install(EXPORT overwatch_nodesTargets NAMESPACE overwatch:: DESTINATION share/overwatch_nodes/cmake)
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/overwatch_nodesConfig.cmake
"include(CMakeFindDependencyMacro)
find_dependency(overwatch_util)
find_dependency(overwatch_robot)
find_dependency(overwatch_core)
find_dependency(nlohmann_json)
find_dependency(spdlog)
include(\${CMAKE_CURRENT_LIST_DIR}/overwatch_nodesTargets.cmake)
")
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/overwatch_nodesConfig.cmake
  DESTINATION share/overwatch_nodes/cmake)

include(CTest)
if(BUILD_TESTING)
  overwatch_add_gtest(overwatch_nodes_ipc_test LABEL unit
    SOURCES test/wire_test.cpp test/protocol_test.cpp test/unix_socket_test.cpp
            test/pacer_test.cpp test/world_client_test.cpp test/wake_set_test.cpp
    LIBS overwatch_nodes_ipc)
  overwatch_add_gtest(overwatch_nodes_world_test LABEL integration
    SOURCES test/world_server_test.cpp
    LIBS overwatch_nodes_world)
  overwatch_add_gtest(overwatch_nodes_logs_test LABEL unit
    SOURCES test/behavior_log_test.cpp
    LIBS overwatch_nodes_logs)
  # CoverLink and the cover wire conversions with real participants of both vendors, domains 70-71.
  overwatch_add_gtest(overwatch_nodes_cover_link_test LABEL dds
    SOURCES test/cover_link_test.cpp
    LIBS overwatch_nodes_dds)
  overwatch_add_gtest(overwatch_nodes_logic_test LABEL unit
    SOURCES test/node_logic_test.cpp test/resume_guard_test.cpp
    LIBS overwatch_nodes_logic)
  foreach(_t overwatch_nodes_world_test overwatch_nodes_logic_test)
    target_compile_definitions(${_t} PRIVATE
      OVERWATCH_ROBOT_CONFIG="${CMAKE_CURRENT_SOURCE_DIR}/../../config/robots/atrv_jr.yaml")
  endforeach()

  # Issue 9 section 3: the robot's executables link neither the simulator nor the in-process
  # runner. Checked on what was really linked: the link command line CMake generated, the
  # executable's symbols and its shared libraries (test/check_robot_links.sh). The check is
  # also run on overwatch_world, which does link the simulator, and must find it there.
  foreach(_app behavior bridge)
    overwatch_add_check(overwatch_${_app}_links_no_sim_or_mission LABEL unit
      COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/test/check_robot_links.sh $<TARGET_FILE:overwatch_${_app}>
              ${CMAKE_CURRENT_BINARY_DIR}/CMakeFiles/overwatch_${_app}.dir/link.txt)
  endforeach()
  overwatch_add_check(overwatch_links_check_finds_the_sim_in_the_world LABEL unit
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/test/check_robot_links.sh --expect-sim
            $<TARGET_FILE:overwatch_world>
            ${CMAKE_CURRENT_BINARY_DIR}/CMakeFiles/overwatch_world.dir/link.txt)

  # Bad command lines, environments and files for every executable and launch script: each case
  # runs the real program and expects exit 2 with one line; none starts a DDS participant.
  # Label integration (not e2e): the cases run in parallel; select them with `ctest -R CliBad`.
  find_package(GTest REQUIRED)
  include(GoogleTest)
  add_executable(overwatch_nodes_cli_test test/cli_bad_input_test.cpp)
  overwatch_target_defaults(overwatch_nodes_cli_test)
  target_link_libraries(overwatch_nodes_cli_test PRIVATE overwatch_nodes_world GTest::gtest
    GTest::gtest_main)
  target_compile_definitions(overwatch_nodes_cli_test PRIVATE
    OVERWATCH_NODES_BIN_DIR="${CMAKE_CURRENT_BINARY_DIR}"
    OVERWATCH_SOURCE_ROOT="${CMAKE_CURRENT_SOURCE_DIR}/../..")
  add_dependencies(overwatch_nodes_cli_test overwatch_world overwatch_bridge overwatch_behavior
                   overwatch_map_server)
  gtest_discover_tests(overwatch_nodes_cli_test DISCOVERY_TIMEOUT 60
                       PROPERTIES TIMEOUT 120 LABELS integration)

  # DDS end to end: real processes on loopback, each test on its own domain id (220-229; the
  # fault tests of e2e_faults_test.cpp 50-54; the team tests of e2e_team_test.cpp 40-42; shared
  # cover: e2e_map_cover_test.cpp 72-73, e2e_cover_mission_test.cpp 74, opt-in) and its
  # own temporary directory. Two executables:
  # - overwatch_nodes_e2e_test: whole missions whose processes all end cleanly, or whose killed
  #   processes are all on Cyclone DDS (no shared memory left behind: e2e_team_test's kill
  #   cases); they run side by side under ctest -j2 (a mission at rtf 2 needs under half a core);
  # - overwatch_nodes_e2e_host_test: tests that kill processes or check Fast DDS shared-memory
  #   leftovers: one at a time among themselves (RESOURCE_LOCK e2e_host), since one test's killed
  #   process leaves shared memory that another's leftover check would see; they may overlap a
  #   test of the other groups;
  # - overwatch_nodes_e2e_netns_test: missions in network namespaces (root only). Every node
  #   there runs UDP only (config/dds/*_netns.xml: the namespaces share /dev/shm), so they make
  #   no shared memory, and each lab has its own names and subnet: they may overlap the host
  #   tests, but run one at a time among themselves (RESOURCE_LOCK e2e_netns), since two lossy
  #   missions at once would take more than the 2 cores these tests are sized for.
  # Longer than overwatch_add_gtest's 300 s limit: a whole mission runs in each mission test.
  find_package(GTest REQUIRED)
  include(GoogleTest)
  # overwatch_nodes_e2e(NAME LABEL LOCK SOURCES...): a test executable of real processes (the
  # nodes are built first), its tests under LABEL, one at a time among those sharing LOCK
  # ("" for none).
  function(overwatch_nodes_e2e name label lock)
    add_executable(${name} ${ARGN})
    overwatch_target_defaults(${name})
    target_link_libraries(${name} PRIVATE overwatch_nodes_dds GTest::gtest GTest::gtest_main)
    target_compile_definitions(${name} PRIVATE
      OVERWATCH_NODES_BIN_DIR="${CMAKE_CURRENT_BINARY_DIR}"
      OVERWATCH_SOURCE_ROOT="${CMAKE_CURRENT_SOURCE_DIR}/../..")
    add_dependencies(${name} overwatch_world overwatch_bridge overwatch_behavior
                     overwatch_map_server)
    if(lock)
      gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60
                           PROPERTIES TIMEOUT 1800 LABELS ${label} RESOURCE_LOCK ${lock})
    else()
      gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 1800 LABELS ${label})
    endif()
  endfunction()
  overwatch_nodes_e2e(overwatch_nodes_e2e_test e2e "" test/e2e_mission_test.cpp
                      test/e2e_map_server_test.cpp test/e2e_map_cover_test.cpp
                      test/e2e_secure_test.cpp test/e2e_team_test.cpp
                      test/e2e_cover_mission_test.cpp)
  # The opt-in shared-cover mission checks map.png against the arena file (sim::LoadArena).
  target_link_libraries(overwatch_nodes_e2e_test PRIVATE overwatch::sim)
  overwatch_nodes_e2e(overwatch_nodes_e2e_host_test e2e e2e_host test/e2e_bridge_test.cpp
                      test/e2e_companion_test.cpp test/e2e_launch_test.cpp
                      test/e2e_faults_test.cpp)
  overwatch_nodes_e2e(overwatch_nodes_e2e_netns_test e2e e2e_netns test/e2e_netns_test.cpp)
  # ROS 2 interop with real processes (world + bridges), parallel-safe: domain ids 60-69.
  overwatch_nodes_e2e(overwatch_nodes_ros2_test integration "" test/ros2_teleop_test.cpp)
endif()
