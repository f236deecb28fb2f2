cmake_minimum_required(VERSION 3.16)
project(overwatch_robot CXX)

find_package(overwatch_cmake REQUIRED)
find_package(overwatch_util REQUIRED)
find_package(OpenCV REQUIRED COMPONENTS core)
find_package(Eigen3 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)

# The robot interface (header-only), its value types and the robot config with its loader.
set(ROBOT_CONFIG_SOURCE_DIR "${CMAKE_CURRENT_SOURCE_DIR}/../../config/robots")
get_filename_component(ROBOT_CONFIG_SOURCE_DIR "${ROBOT_CONFIG_SOURCE_DIR}" ABSOLUTE)
set(ROBOT_CONFIG_INSTALL_DIR "${CMAKE_INSTALL_PREFIX}/share/overwatch_robot/config/robots")

file(GLOB ROBOT_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(overwatch_robot ${ROBOT_SOURCES})
add_library(overwatch::robot ALIAS overwatch_robot)
set_target_properties(overwatch_robot PROPERTIES EXPORT_NAME robot)  # overwatch::robot
overwatch_target_defaults(overwatch_robot)
target_include_directories(overwatch_robot PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:include>)
target_link_libraries(overwatch_robot PUBLIC overwatch::util opencv_core Eigen3::Eigen
                                      PRIVATE yaml-cpp)
target_compile_definitions(overwatch_robot PRIVATE
  OVERWATCH_ROBOT_CONFIG_DIR="${ROBOT_CONFIG_INSTALL_DIR}")

install(TARGETS overwatch_robot EXPORT overwatch_robotTargets
  ARCHIVE DESTINATION lib LIBRARY DESTINATION lib RUNTIME DESTINATION bin)
install(DIRECTORY include/ DESTINATION include)
install(DIRECTORY "${ROBOT_CONFIG_SOURCE_DIR}/" DESTINATION share/overwatch_robot/config/robots)
install(EXPORT overwatch_robotTargets NAMESPACE overwatch:: DESTINATION share/overwatch_robot/cmake)
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/overwatch_robotConfig.cmake
"include(CMakeFindDependencyMacro)
find_dependency(overwatch_util)
find_dependency(OpenCV COMPONENTS core)
find_dependency(Eigen3 NO_MODULE)
find_dependency(yaml-cpp)
include(\${CMAKE_CURRENT_LIST_DIR}/overwatch_robotTargets.cmake)
")
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/overwatch_robotConfig.cmake
  DESTINATION share/overwatch_robot/cmake)

include(CTest)
if(BUILD_TESTING)
  file(GLOB ROBOT_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test/*_test.cpp)
  overwatch_add_gtest(overwatch_robot_test LABEL unit SOURCES ${ROBOT_TESTS} LIBS overwatch_robot)
  target_compile_definitions(overwatch_robot_test PRIVATE
    OVERWATCH_ROBOTS_DIR="${ROBOT_CONFIG_SOURCE_DIR}")
endif()
