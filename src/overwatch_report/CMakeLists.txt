cmake_minimum_required(VERSION 3.16)
project(overwatch_report CXX)

# overwatch_deploy_report: the DDS deployment's logs (overwatch_nodes' formats) replayed into
# overwatch_mission's metrics, so a deployment run is reported exactly as `overwatch mission`.
# Its own package so that overwatch_nodes does not depend on overwatch_mission.
find_package(overwatch_cmake REQUIRED)
find_package(overwatch_log REQUIRED)
find_package(overwatch_sim REQUIRED)
find_package(overwatch_mission REQUIRED)
find_package(overwatch_nodes REQUIRED)
find_package(overwatch_dds REQUIRED)  # the report's deployment.qos (QosFile, NamedProfiles)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json REQUIRED)

add_library(overwatch_report src/deploy_report.cpp)
overwatch_target_defaults(overwatch_report)
target_include_directories(overwatch_report PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(overwatch_report PUBLIC overwatch::nodes_logs overwatch::mission
                                              overwatch::sim nlohmann_json::nlohmann_json)

add_executable(overwatch_deploy_report apps/deploy_report_main.cpp)
overwatch_target_defaults(overwatch_deploy_report)
target_link_libraries(overwatch_deploy_report PRIVATE overwatch_report overwatch::log overwatch::dds CLI11::CLI11)
install(TARGETS overwatch_deploy_report RUNTIME DESTINATION bin)

include(CTest)
if(BUILD_TESTING)
  overwatch_add_gtest(overwatch_report_test LABEL unit SOURCES test/deploy_report_test.cpp
    LIBS overwatch_report)
  # Bad command lines and files (one line naming the input, exit 2), as the nodes' CLI suite
  # (overwatch_nodes/test/cli_bad_input_test.cpp) for the other executables. `ctest -R CliBad`.
  overwatch_add_gtest(overwatch_report_cli_test LABEL integration
    SOURCES test/deploy_report_cli_test.cpp)
  target_compile_definitions(overwatch_report_cli_test PRIVATE
    OVERWATCH_DEPLOY_REPORT="$<TARGET_FILE:overwatch_deploy_report>"
    OVERWATCH_SOURCE_ROOT="${CMAKE_CURRENT_SOURCE_DIR}/../..")
  add_dependencies(overwatch_report_cli_test overwatch_deploy_report)
endif()
