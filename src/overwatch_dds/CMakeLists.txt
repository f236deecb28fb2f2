cmake_minimum_required(VERSION 3.21)
project(overwatch_dds C CXX)

# overwatch_dds: typed writers/readers over overwatch_msgs' plain structs, named QoS profiles,
# status events and message conversions, on Fast DDS or Cyclone DDS chosen at run time.
#   src/*.cpp          vendor-neutral (no vendor header)
#   src/fastdds/*.cpp  the Fast DDS backend: sees only the fastddsgen tree
#   src/cyclone/*.cpp  the Cyclone backend: sees only the idlc tree
# The two generated trees share header names, so each backend is its own object library.
find_package(overwatch_cmake REQUIRED)
find_package(overwatch_idlgen REQUIRED)
find_package(overwatch_msgs REQUIRED)
find_package(overwatch_core REQUIRED)
find_package(fastrtps REQUIRED)
find_package(CycloneDDS REQUIRED)
find_package(spdlog REQUIRED)
find_package(yaml-cpp REQUIRED)  # qos_file.cpp: QoS without recompiling
find_package(OpenSSL REQUIRED)  # security_files.cpp: the DDS-Security files checked before use
find_package(OpenCV REQUIRED COMPONENTS core imgproc)
find_package(Eigen3 REQUIRED NO_MODULE)
if(NOT TARGET overwatch::core)  # the installed export names it overwatch::overwatch_core
  add_library(overwatch::core INTERFACE IMPORTED)
  target_link_libraries(overwatch::core INTERFACE overwatch::overwatch_core)
endif()

set(OVERWATCH_CONFIG_SOURCE_DIR "${CMAKE_CURRENT_SOURCE_DIR}/../../config/dds")
get_filename_component(OVERWATCH_CONFIG_SOURCE_DIR "${OVERWATCH_CONFIG_SOURCE_DIR}" ABSOLUTE)
set(OVERWATCH_CONFIG_INSTALL_DIR "${CMAKE_INSTALL_PREFIX}/share/overwatch_dds/config")
set(DDS_INCLUDE $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)

# Cyclone's DDS-Security plugins (Debian ships them beside libddsc, not on the linker path).
find_library(CYCLONE_SECURITY_AUTH NAMES dds_security_auth REQUIRED
  HINTS /usr/lib/${CMAKE_LIBRARY_ARCHITECTURE}/libddsc0debian PATH_SUFFIXES libddsc0debian)
get_filename_component(CYCLONE_SECURITY_DIR "${CYCLONE_SECURITY_AUTH}" DIRECTORY)

# The per-type glue of each backend (conversions, Binding<T>), generated from the IDL the
# overwatch_msgs types come from (docs/codegen.md); the samples part serves the tests.
overwatch_idl_generate(overwatch_dds_glue IDL_ROOT "${overwatch_msgs_IDL_DIR}"
  OUT_DIR "${CMAKE_CURRENT_BINARY_DIR}/glue" NAMESPACE overwatch::msgs
  PARTS fastdds cyclone samples)

foreach(_vendor fastdds cyclone)
  string(TOUPPER ${_vendor} _VENDOR)
  file(GLOB _sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/${_vendor}/*.cpp)
  add_library(overwatch_dds_${_vendor} OBJECT ${_sources} ${overwatch_dds_glue_${_VENDOR}_SOURCES})
  overwatch_target_defaults(overwatch_dds_${_vendor})
  target_include_directories(overwatch_dds_${_vendor} PRIVATE ${DDS_INCLUDE}
    ${CMAKE_CURRENT_SOURCE_DIR}/src/${_vendor} ${overwatch_dds_glue_${_VENDOR}_DIR})
  target_link_libraries(overwatch_dds_${_vendor} PRIVATE overwatch_msgs::${_vendor}
                        overwatch_msgs::types spdlog::spdlog)
endforeach()
target_compile_definitions(overwatch_dds_cyclone PRIVATE
  OVERWATCH_CYCLONE_SECURITY_DIR="${CYCLONE_SECURITY_DIR}")

file(GLOB DDS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(overwatch_dds STATIC ${DDS_SOURCES}
  $<TARGET_OBJECTS:overwatch_dds_fastdds> $<TARGET_OBJECTS:overwatch_dds_cyclone>)
add_library(overwatch::dds ALIAS overwatch_dds)
overwatch_target_defaults(overwatch_dds)
set_target_properties(overwatch_dds PROPERTIES EXPORT_NAME dds)
target_include_directories(overwatch_dds PUBLIC ${DDS_INCLUDE} $<INSTALL_INTERFACE:include>)
target_compile_definitions(overwatch_dds PRIVATE
  OVERWATCH_DDS_CONFIG_DIR="${OVERWATCH_CONFIG_INSTALL_DIR}")
target_link_libraries(overwatch_dds
  PUBLIC overwatch_msgs::types overwatch::core opencv_core opencv_imgproc Eigen3::Eigen
  PRIVATE overwatch_msgs::fastdds overwatch_msgs::cyclone spdlog::spdlog OpenSSL::Crypto yaml-cpp)

# A small peer process for the tests (the other side of a cross-process exchange, bad-config
# exit codes) and the bench.
find_package(CLI11 REQUIRED)
find_package(overwatch_log REQUIRED)  # the tools' logger and --log-level
add_executable(overwatch_dds_peer tools/overwatch_dds_peer.cpp)
overwatch_target_defaults(overwatch_dds_peer)
target_link_libraries(overwatch_dds_peer PRIVATE overwatch_dds overwatch::log CLI11::CLI11 spdlog::spdlog)

# overwatch_qos: checks a QoS file, prints the effective profiles (the experiment command uses it).
find_package(nlohmann_json REQUIRED)
add_executable(overwatch_qos tools/overwatch_qos.cpp)
overwatch_target_defaults(overwatch_qos)
target_link_libraries(overwatch_qos PRIVATE overwatch_dds overwatch::log CLI11::CLI11 nlohmann_json::nlohmann_json)

# The bench (not a test). Its raw-API baselines see one vendor's generated tree each.
foreach(_vendor fastdds cyclone)
  add_library(overwatch_dds_bench_raw_${_vendor} OBJECT bench/raw_${_vendor}.cpp)
  overwatch_target_defaults(overwatch_dds_bench_raw_${_vendor})
  target_link_libraries(overwatch_dds_bench_raw_${_vendor} PRIVATE overwatch_msgs::${_vendor})
endforeach()
add_executable(overwatch_dds_bench bench/dds_bench.cpp bench/dds_roles.cpp bench/child.cpp
  $<TARGET_OBJECTS:overwatch_dds_bench_raw_fastdds> $<TARGET_OBJECTS:overwatch_dds_bench_raw_cyclone>)
overwatch_target_defaults(overwatch_dds_bench)
target_link_libraries(overwatch_dds_bench PRIVATE overwatch_dds overwatch::log CLI11::CLI11)

install(TARGETS overwatch_dds EXPORT overwatch_ddsTargets ARCHIVE DESTINATION lib)
install(TARGETS overwatch_dds_peer overwatch_dds_bench RUNTIME DESTINATION lib/overwatch_dds)
install(TARGETS overwatch_qos RUNTIME DESTINATION bin)
install(DIRECTORY include/ DESTINATION include)
install(DIRECTORY "${OVERWATCH_CONFIG_SOURCE_DIR}/" DESTINATION share/overwatch_dds/config)
# config/qos/: the QoS files (qos_file.hpp); default.yaml is the built-in values.
set(OVERWATCH_QOS_SOURCE_DIR "${OVERWATCH_CONFIG_SOURCE_DIR}/../qos")
get_filename_component(OVERWATCH_QOS_SOURCE_DIR "${OVERWATCH_QOS_SOURCE_DIR}" ABSOLUTE)
install(DIRECTORY "${OVERWATCH_QOS_SOURCE_DIR}/" DESTINATION share/overwatch_dds/qos)
install(EXPORT overwatch_ddsTargets NAMESPACE overwatch:: DESTINATION share/overwatch_dds/cmake)
file(WRITE "${CMAKE_CURRENT_BINARY_DIR}/overwatch_ddsConfig.cmake"
"include(CMakeFindDependencyMacro)
find_dependency(overwatch_msgs)
find_dependency(overwatch_core)
find_dependency(spdlog)
find_dependency(yaml-cpp)
find_dependency(OpenSSL)
find_dependency(OpenCV COMPONENTS core imgproc)
find_dependency(Eigen3 NO_MODULE)
if(NOT TARGET overwatch::core)
  add_library(overwatch::core INTERFACE IMPORTED)
  target_link_libraries(overwatch::core INTERFACE overwatch::overwatch_core)
endif()
include(\${CMAKE_CURRENT_LIST_DIR}/overwatch_ddsTargets.cmake)
")
install(FILES "${CMAKE_CURRENT_BINARY_DIR}/overwatch_ddsConfig.cmake"
  DESTINATION share/overwatch_dds/cmake)

include(CTest)
if(BUILD_TESTING)
  include(test/tests.cmake)
endif()
