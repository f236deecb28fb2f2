cmake_minimum_required(VERSION 3.16)
project(overwatch_util CXX)

find_package(overwatch_cmake REQUIRED)
find_package(yaml-cpp REQUIRED)

file(GLOB UTIL_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(overwatch_util ${UTIL_SOURCES})
add_library(overwatch::util ALIAS overwatch_util)
set_target_properties(overwatch_util PROPERTIES EXPORT_NAME util)  # overwatch::util
overwatch_target_defaults(overwatch_util)
target_include_directories(overwatch_util PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:include>)
# yaml_field.hpp is public and includes yaml-cpp: users of YamlField get it through this target.
target_link_libraries(overwatch_util PUBLIC yaml-cpp)

install(TARGETS overwatch_util EXPORT overwatch_utilTargets
  ARCHIVE DESTINATION lib LIBRARY DESTINATION lib RUNTIME DESTINATION bin)
install(DIRECTORY include/ DESTINATION include)
install(EXPORT overwatch_utilTargets NAMESPACE overwatch:: DESTINATION share/overwatch_util/cmake)
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/overwatch_utilConfig.cmake
"include(CMakeFindDependencyMacro)
find_dependency(yaml-cpp)
include(\${CMAKE_CURRENT_LIST_DIR}/overwatch_utilTargets.cmake)
")
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/overwatch_utilConfig.cmake DESTINATION share/overwatch_util/cmake)

include(CTest)
if(BUILD_TESTING)
  file(GLOB UTIL_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test/*_test.cpp)
  overwatch_add_gtest(overwatch_util_test LABEL unit SOURCES ${UTIL_TESTS} LIBS overwatch_util)
endif()
