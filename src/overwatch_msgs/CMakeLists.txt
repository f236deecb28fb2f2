cmake_minimum_required(VERSION 3.21)
project(overwatch_msgs C CXX)

# The topic types. idl/ (repository root) is the single source of truth; everything per type is
# generated from it into this build tree only (nothing generated is checked in; docs/codegen.md):
#   overwatch_msgs::fastdds   fastddsgen -typeros2 output (C++ classes + TopicDataTypes)
#   overwatch_msgs::cyclone   idlc output (C structs + topic descriptors)
#   overwatch_msgs::types     the vendor-neutral structs overwatch::msgs::* with their equality
#                             and constants, the topic-type list, ROS 2 .msg definitions
#                             (overwatch_idlgen, part "mirrors")
# The two vendor trees use the same header names ("std_msgs/msg/Header.h"), so a translation
# unit may see only one of them: link each privately, from one vendor backend only.
# overwatch_dds generates the per-vendor conversions from the same IDL (share/overwatch_msgs/idl).
find_package(overwatch_cmake REQUIRED)
find_package(overwatch_idlgen REQUIRED)
find_package(fastcdr REQUIRED)
find_package(fastrtps REQUIRED)
find_package(CycloneDDS REQUIRED)

set(OVERWATCH_IDL_ROOT "${CMAKE_CURRENT_SOURCE_DIR}/../../idl" CACHE PATH "The IDL tree")
get_filename_component(IDL_ROOT "${OVERWATCH_IDL_ROOT}" ABSOLUTE)
set(GEN_DIR "${CMAKE_CURRENT_BINARY_DIR}/gen")

overwatch_idl_vendor_libraries(overwatch_msgs IDL_ROOT "${IDL_ROOT}" OUT_DIR "${GEN_DIR}")
overwatch_idl_generate(overwatch_msgs_gen IDL_ROOT "${IDL_ROOT}" OUT_DIR "${GEN_DIR}"
                       NAMESPACE overwatch::msgs PARTS mirrors)

add_library(overwatch_msgs::fastdds ALIAS overwatch_msgs_fastdds)
add_library(overwatch_msgs::cyclone ALIAS overwatch_msgs_cyclone)
target_include_directories(overwatch_msgs_fastdds PUBLIC
  $<INSTALL_INTERFACE:include/overwatch_msgs/fastdds>)
target_include_directories(overwatch_msgs_cyclone PUBLIC
  $<INSTALL_INTERFACE:include/overwatch_msgs/cyclone>)

# The generated headers are its sources, so building it generates them.
add_library(overwatch_msgs_types INTERFACE ${overwatch_msgs_gen_MIRROR_HEADERS})
add_library(overwatch_msgs::types ALIAS overwatch_msgs_types)
target_compile_features(overwatch_msgs_types INTERFACE cxx_std_17)
target_include_directories(overwatch_msgs_types INTERFACE
  $<BUILD_INTERFACE:${overwatch_msgs_gen_INCLUDE_DIR}> $<INSTALL_INTERFACE:include>)

foreach(_t fastdds cyclone types)
  set_target_properties(overwatch_msgs_${_t} PROPERTIES EXPORT_NAME ${_t})
endforeach()
install(TARGETS overwatch_msgs_fastdds overwatch_msgs_cyclone overwatch_msgs_types
  EXPORT overwatch_msgsTargets ARCHIVE DESTINATION lib LIBRARY DESTINATION lib)
install(DIRECTORY "${GEN_DIR}/fastdds/" DESTINATION include/overwatch_msgs/fastdds
  FILES_MATCHING PATTERN "*.h")
install(DIRECTORY "${GEN_DIR}/cyclone/" DESTINATION include/overwatch_msgs/cyclone
  FILES_MATCHING PATTERN "*.h")
install(DIRECTORY "${overwatch_msgs_gen_INCLUDE_DIR}/" DESTINATION include)
install(DIRECTORY "${IDL_ROOT}/" DESTINATION share/overwatch_msgs/idl)
install(EXPORT overwatch_msgsTargets NAMESPACE overwatch_msgs:: DESTINATION share/overwatch_msgs/cmake)
file(WRITE "${CMAKE_CURRENT_BINARY_DIR}/overwatch_msgsConfig.cmake"
"include(CMakeFindDependencyMacro)
find_dependency(fastcdr)
find_dependency(fastrtps)
find_dependency(CycloneDDS)
include(\${CMAKE_CURRENT_LIST_DIR}/overwatch_msgsTargets.cmake)
# The IDL the types were generated from (overwatch_idl_generate in a consumer).
get_filename_component(overwatch_msgs_IDL_DIR \"\${CMAKE_CURRENT_LIST_DIR}/../idl\" ABSOLUTE)
")
install(FILES "${CMAKE_CURRENT_BINARY_DIR}/overwatch_msgsConfig.cmake"
  DESTINATION share/overwatch_msgs/cmake)

include(CTest)
if(BUILD_TESTING)
  # Generated code lives in the build tree only: no generator output next to the sources.
  overwatch_add_check(overwatch_msgs_nothing_generated_in_the_source_tree LABEL unit
    COMMAND sh -c "test -z \"$(find '${IDL_ROOT}' '${CMAKE_CURRENT_SOURCE_DIR}' -name '*.cxx' -o -name '*.c' -o -name '*PubSubTypes.h' -o -name '*.hpp' | head -1)\"")
endif()
