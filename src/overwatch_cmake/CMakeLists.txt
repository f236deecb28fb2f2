cmake_minimum_required(VERSION 3.16)
project(overwatch_cmake NONE)
# Installs overwatch_cmakeConfig.cmake, which every other overwatch package
# loads with find_package(overwatch_cmake REQUIRED).
install(FILES cmake/overwatch_cmakeConfig.cmake DESTINATION share/overwatch_cmake/cmake)
