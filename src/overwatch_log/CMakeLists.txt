cmake_minimum_required(VERSION 3.16)
project(overwatch_log CXX)

# overwatch_log: Init(node, level) for every executable's spdlog default logger (log.hpp).
find_package(overwatch_cmake REQUIRED)
find_package(spdlog REQUIRED)
find_package(CLI11 REQUIRED)

add_library(overwatch_log src/log.cpp)
add_library(overwatch::log ALIAS overwatch_log)
set_target_properties(overwatch_log PROPERTIES EXPORT_NAME log)
overwatch_target_defaults(overwatch_log)
target_include_directories(overwatch_log PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>)
target_link_libraries(overwatch_log PUBLIC spdlog::spdlog PRIVATE CLI11::CLI11)

install(TARGETS overwatch_log EXPORT overwatch_logTargets ARCHIVE DESTINATION lib LIBRARY DESTINATION lib)
install(DIRECTORY include/ DESTINATION include)
install(EXPORT overwatch_logTargets NAMESPACE overwatch:: DESTINATION share/overwatch_log/cmake)
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/overwatch_logConfig.cmake
"include(CMakeFindDependencyMacro)
find_dependency(spdlog)
find_dependency(CLI11)  # linked privately, but a static library's consumers link it too
include(\${CMAKE_CURRENT_LIST_DIR}/overwatch_logTargets.cmake)
")
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/overwatch_logConfig.cmake DESTINATION share/overwatch_log/cmake)

include(CTest)
if(BUILD_TESTING)
  overwatch_add_gtest(overwatch_log_test LABEL unit SOURCES test/log_test.cpp
    LIBS overwatch_log CLI11::CLI11)
endif()
