cmake_minimum_required(VERSION 3.16)
project(overwatch_sim CXX)

find_package(overwatch_cmake REQUIRED)
find_package(overwatch_util REQUIRED)
find_package(overwatch_robot REQUIRED)
find_package(OpenCV REQUIRED COMPONENTS core imgproc)
find_package(Eigen3 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)

file(GLOB_RECURSE SIM_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(overwatch_sim ${SIM_SOURCES})
add_library(overwatch::sim ALIAS overwatch_sim)
# Installed as overwatch::sim too (overwatch::overwatch_sim is kept as an alias for symmetry with
# overwatch::overwatch_core).
set_target_properties(overwatch_sim PROPERTIES EXPORT_NAME sim)
overwatch_target_defaults(overwatch_sim)
target_include_directories(overwatch_sim PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:include>)
target_include_directories(overwatch_sim PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(overwatch_sim PUBLIC overwatch::robot overwatch::util opencv_core Eigen3::Eigen
                                    PRIVATE yaml-cpp)

install(TARGETS overwatch_sim EXPORT overwatch_simTargets
  ARCHIVE DESTINATION lib LIBRARY DESTINATION lib RUNTIME DESTINATION bin)
install(DIRECTORY include/ DESTINATION include)
install(EXPORT overwatch_simTargets NAMESPACE overwatch:: DESTINATION share/overwatch_sim/cmake)
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/overwatch_simConfig.cmake
"include(CMakeFindDependencyMacro)
find_dependency(overwatch_util)
find_dependency(overwatch_robot)
find_dependency(OpenCV COMPONENTS core imgproc)
find_dependency(Eigen3 NO_MODULE)
find_dependency(yaml-cpp)
include(\${CMAKE_CURRENT_LIST_DIR}/overwatch_simTargets.cmake)
if(NOT TARGET overwatch::overwatch_sim)
  add_library(overwatch::overwatch_sim ALIAS overwatch::sim)
endif()
")
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/overwatch_simConfig.cmake DESTINATION share/overwatch_sim/cmake)

include(CTest)
if(BUILD_TESTING)
  file(GLOB_RECURSE SIM_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test/*.cpp)
  overwatch_add_gtest(overwatch_sim_test LABEL unit SOURCES ${SIM_TESTS} LIBS overwatch_sim yaml-cpp)
  target_include_directories(overwatch_sim_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
  # The simulator knows robots (overwatch_robot), never the behavior: no overwatch_core header.
  overwatch_add_check(overwatch_sim_has_no_core_includes LABEL unit
    COMMAND sh -c "! grep -rEn '#include *[<\"]overwatch/(core|mission|nodes)/' include src bench test"
    WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(overwatch_sim_test PRIVATE
    OVERWATCH_SIM_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/test/data"
    OVERWATCH_ARENAS_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../../config/arenas"
    OVERWATCH_ROBOT_CONFIG="${CMAKE_CURRENT_SOURCE_DIR}/../../config/robots/atrv_jr.yaml")
endif()

option(OVERWATCH_BUILD_BENCHMARKS "Build the Google Benchmark executables" ON)
if(OVERWATCH_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  find_package(overwatch_log REQUIRED)  # the benches' logger (the library logs nothing)
  file(GLOB SIM_BENCHES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench/*_bench.cpp)
  foreach(_bench_src IN LISTS SIM_BENCHES)
    get_filename_component(_bench ${_bench_src} NAME_WE)
    add_executable(${_bench} ${_bench_src})
    overwatch_target_defaults(${_bench})
    target_link_libraries(${_bench} PRIVATE overwatch_sim overwatch::log benchmark::benchmark)
    target_compile_definitions(${_bench} PRIVATE
      OVERWATCH_ARENAS_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../../config/arenas"
      OVERWATCH_ROBOT_CONFIG="${CMAKE_CURRENT_SOURCE_DIR}/../../config/robots/atrv_jr.yaml")
    install(TARGETS ${_bench} RUNTIME DESTINATION lib/overwatch_sim)
  endforeach()
endif()
