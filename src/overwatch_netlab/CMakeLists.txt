cmake_minimum_required(VERSION 3.16)
project(overwatch_netlab CXX)

# The network lab (docs/network.md):
#   overwatch_netlab           link plans, lab layout, release schedule, probe statistics: pure
#   overwatch_netlab_plan      checks link options, prints the lab for deploy/lib_netns.sh
#   overwatch_netlab_delayer   one link direction's delay and jitter, on NFQUEUE
#   overwatch_netlab_probe     UDP probes: one-way delay, loss, order, rate
#   overwatch_netlab_ddsping   DDS round trips to overwatch_dds_peer echo
find_package(overwatch_cmake REQUIRED)
find_package(overwatch_dds REQUIRED)
find_package(overwatch_log REQUIRED)  # the apps' logger and --log-level
find_package(CLI11 REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(NFQUEUE REQUIRED IMPORTED_TARGET libnetfilter_queue libnfnetlink)

add_library(overwatch_netlab STATIC
  src/link_params.cpp src/link_plan.cpp src/lab_layout.cpp src/release_schedule.cpp
  src/probe_stats.cpp)
overwatch_target_defaults(overwatch_netlab)
target_include_directories(overwatch_netlab PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(overwatch_netlab PUBLIC nlohmann_json::nlohmann_json)

add_library(overwatch_netlab_nfqueue STATIC src/nfqueue.cpp)
overwatch_target_defaults(overwatch_netlab_nfqueue)
target_include_directories(overwatch_netlab_nfqueue PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(overwatch_netlab_nfqueue PUBLIC PkgConfig::NFQUEUE)

foreach(_app plan delayer probe ddsping)
  add_executable(overwatch_netlab_${_app} apps/${_app}_main.cpp)
  overwatch_target_defaults(overwatch_netlab_${_app})
  target_link_libraries(overwatch_netlab_${_app} PRIVATE overwatch_netlab overwatch::log CLI11::CLI11)
endforeach()
target_link_libraries(overwatch_netlab_delayer PRIVATE overwatch_netlab_nfqueue)
target_link_libraries(overwatch_netlab_ddsping PRIVATE overwatch::dds)
install(TARGETS overwatch_netlab_plan overwatch_netlab_delayer overwatch_netlab_probe
                overwatch_netlab_ddsping RUNTIME DESTINATION bin)

include(CTest)
if(BUILD_TESTING)
  overwatch_add_gtest(overwatch_netlab_test LABEL unit
    SOURCES test/link_plan_test.cpp test/release_schedule_test.cpp test/probe_stats_test.cpp
            test/lab_layout_test.cpp
    LIBS overwatch_netlab)
  # Real namespaces, veths, queues and rules, made and removed by each test (root; skipped
  # otherwise). Serial: the delay figures are checked to 1 ms.
  set(_lab_defs
    OVERWATCH_SOURCE_ROOT="${CMAKE_CURRENT_SOURCE_DIR}/../.."
    OVERWATCH_NETLAB_BIN_DIR="${CMAKE_CURRENT_BINARY_DIR}"
    OVERWATCH_DDS_PEER="${overwatch_dds_DIR}/../../../lib/overwatch_dds/overwatch_dds_peer")
  overwatch_add_gtest(overwatch_netlab_lab_test LABEL integration RUN_SERIAL
    SOURCES test/lab_test.cpp test/lab_measure_test.cpp LIBS overwatch_netlab)
  target_compile_definitions(overwatch_netlab_lab_test PRIVATE ${_lab_defs})
  overwatch_add_gtest(overwatch_netlab_dds_test LABEL dds RUN_SERIAL
    SOURCES test/dds_rtt_test.cpp LIBS overwatch_netlab)
  target_compile_definitions(overwatch_netlab_dds_test PRIVATE ${_lab_defs})
  foreach(_t overwatch_netlab_lab_test overwatch_netlab_dds_test)
    add_dependencies(${_t} overwatch_netlab_plan overwatch_netlab_delayer overwatch_netlab_probe
                     overwatch_netlab_ddsping)
  endforeach()
endif()
