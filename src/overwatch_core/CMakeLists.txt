cmake_minimum_required(VERSION 3.16)
project(overwatch_core CXX)

find_package(overwatch_cmake REQUIRED)
find_package(overwatch_util REQUIRED)
find_package(overwatch_robot REQUIRED)
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs)
find_package(Eigen3 REQUIRED NO_MODULE)

# Sources are collected per layer directory; each file is one unit (foo.hpp/foo.cpp/foo_test.cpp).
file(GLOB_RECURSE CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(overwatch_core ${CORE_SOURCES})
add_library(overwatch::core ALIAS overwatch_core)
overwatch_target_defaults(overwatch_core)
target_include_directories(overwatch_core PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:include>)
target_link_libraries(overwatch_core PUBLIC overwatch::robot overwatch::util opencv_core opencv_imgproc opencv_imgcodecs
                                            Eigen3::Eigen)

# Contract: overwatch_core never links a DDS implementation. Fail the configure step if a
# DDS library is ever added to its link interface.
get_target_property(_core_libs overwatch_core LINK_LIBRARIES)
foreach(_lib IN LISTS _core_libs)
  if(_lib MATCHES "fastrtps|fastdds|fastcdr|ddsc|cyclone")
    message(FATAL_ERROR "overwatch_core must not link DDS, but links ${_lib}")
  endif()
endforeach()

install(TARGETS overwatch_core EXPORT overwatch_coreTargets
  ARCHIVE DESTINATION lib LIBRARY DESTINATION lib RUNTIME DESTINATION bin)
install(DIRECTORY include/ DESTINATION include)
install(EXPORT overwatch_coreTargets NAMESPACE overwatch:: DESTINATION share/overwatch_core/cmake)
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/overwatch_coreConfig.cmake
"include(CMakeFindDependencyMacro)
find_dependency(overwatch_util)
find_dependency(overwatch_robot)
find_dependency(OpenCV COMPONENTS core imgproc imgcodecs)
find_dependency(Eigen3 NO_MODULE)
include(\${CMAKE_CURRENT_LIST_DIR}/overwatch_coreTargets.cmake)
")
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/overwatch_coreConfig.cmake DESTINATION share/overwatch_core/cmake)

include(CTest)
if(BUILD_TESTING)
  file(GLOB_RECURSE CORE_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test/*.cpp)
  overwatch_add_gtest(overwatch_core_test LABEL unit SOURCES ${CORE_TESTS} LIBS overwatch_core)
  # The shipped robot config the tests calibrate their robots with (test/robot_fixture.hpp).
  target_include_directories(overwatch_core_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/test)
  target_compile_definitions(overwatch_core_test PRIVATE
    OVERWATCH_ROBOT_CONFIG="${CMAKE_CURRENT_SOURCE_DIR}/../../config/robots/atrv_jr.yaml")
  # The include contract, checked on the sources themselves.
  overwatch_add_check(overwatch_core_has_no_dds_includes LABEL unit
    COMMAND sh -c "! grep -rEn '#include *[<\"](fastdds|fastrtps|fastcdr|dds/|ddsc)' include src"
    WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
endif()

option(OVERWATCH_BUILD_BENCHMARKS "Build the Google Benchmark executables" ON)
if(OVERWATCH_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  find_package(overwatch_log REQUIRED)  # the benches' logger (the library logs nothing)
  file(GLOB CORE_BENCHES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench/*_bench.cpp)
  foreach(_bench_src IN LISTS CORE_BENCHES)
    get_filename_component(_bench ${_bench_src} NAME_WE)
    add_executable(${_bench} ${_bench_src})
    overwatch_target_defaults(${_bench})
    target_link_libraries(${_bench} PRIVATE overwatch_core overwatch::log benchmark::benchmark)
    install(TARGETS ${_bench} RUNTIME DESTINATION lib/overwatch_core)
  endforeach()
endif()
