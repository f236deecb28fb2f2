cmake_minimum_required(VERSION 3.21)
project(overwatch_msgs C CXX)

# The topic types. idl/ (repository root) is the single source of truth; code for both vendors
# is generated from it into this build tree only (nothing generated is checked in):
#   overwatch_msgs::fastdds   fastddsgen -typeros2 output (C++ classes + TopicDataTypes)
#   overwatch_msgs::cyclone   idlc output (C structs + topic descriptors)
#   overwatch_msgs::types     vendor-neutral C++ structs with the same layout (include/)
# The two generated trees use the same header names ("std_msgs/msg/Header.h"), so a translation
# unit may see only one of them: link each privately, from one vendor backend only.
find_package(overwatch_cmake REQUIRED)
find_package(fastcdr REQUIRED)
find_package(fastrtps REQUIRED)
find_package(CycloneDDS REQUIRED)
find_program(FASTDDSGEN_EXECUTABLE fastddsgen REQUIRED)
if(TARGET CycloneDDS::idlc)
  set(IDLC_EXECUTABLE CycloneDDS::idlc)
else()
  find_program(IDLC_EXECUTABLE idlc REQUIRED)  # Debian ships it in cyclonedds-tools
endif()

set(OVERWATCH_IDL_ROOT "${CMAKE_CURRENT_SOURCE_DIR}/../../idl" CACHE PATH "The IDL tree")
get_filename_component(IDL_ROOT "${OVERWATCH_IDL_ROOT}" ABSOLUTE)
file(GLOB_RECURSE IDL_RELS CONFIGURE_DEPENDS RELATIVE "${IDL_ROOT}" "${IDL_ROOT}/*.idl")
list(SORT IDL_RELS)
set(IDL_FILES "")
foreach(rel IN LISTS IDL_RELS)
  list(APPEND IDL_FILES "${IDL_ROOT}/${rel}")
endforeach()

set(GEN_DIR "${CMAKE_CURRENT_BINARY_DIR}/gen")
set(FAST_FLAT_DIR "${GEN_DIR}/fastdds_flat")
set(FAST_DIR "${GEN_DIR}/fastdds")
set(CYCLONE_DIR "${GEN_DIR}/cyclone")

# Expected outputs, per IDL file: a file declaring a struct also gets a TopicDataType.
set(FAST_SOURCES "")
set(FAST_OUTPUTS "")
set(CYCLONE_SOURCES "")
foreach(rel IN LISTS IDL_RELS)
  get_filename_component(dir "${rel}" DIRECTORY)
  get_filename_component(name "${rel}" NAME_WE)
  file(READ "${IDL_ROOT}/${rel}" idl_text)
  set(stems "${name}")
  if(idl_text MATCHES "struct [A-Za-z_]+")
    list(APPEND stems "${name}PubSubTypes")
  endif()
  foreach(stem IN LISTS stems)
    list(APPEND FAST_SOURCES "${FAST_DIR}/${dir}/${stem}.cxx")
    list(APPEND FAST_OUTPUTS "${FAST_DIR}/${dir}/${stem}.cxx" "${FAST_DIR}/${dir}/${stem}.h")
  endforeach()
  # idlc: one C file and header per IDL file, in the same <pkg>/msg/ layout.
  add_custom_command(
    OUTPUT "${CYCLONE_DIR}/${dir}/${name}.c" "${CYCLONE_DIR}/${dir}/${name}.h"
    COMMAND ${IDLC_EXECUTABLE} -f case-sensitive -x final -I "${IDL_ROOT}" -b "${IDL_ROOT}"
            -o "${CYCLONE_DIR}" "${IDL_ROOT}/${rel}"
    DEPENDS "${IDL_ROOT}/${rel}" ${IDL_FILES}
    COMMENT "idlc ${rel}"
    VERBATIM)
  list(APPEND CYCLONE_SOURCES "${CYCLONE_DIR}/${dir}/${name}.c")
endforeach()

# fastddsgen is a JVM start per call (~10 s on a busy machine): one call for all files.
add_custom_command(
  OUTPUT ${FAST_OUTPUTS}
  COMMAND ${CMAKE_COMMAND} -E make_directory "${FAST_FLAT_DIR}"
  COMMAND ${FASTDDSGEN_EXECUTABLE} -typeros2 -cs -replace -I "${IDL_ROOT}" -d "${FAST_FLAT_DIR}"
          ${IDL_FILES}
  COMMAND ${CMAKE_COMMAND} -DFLAT_DIR=${FAST_FLAT_DIR} -DOUT_DIR=${FAST_DIR}
          "-DIDL_RELS=${IDL_RELS}" -P "${CMAKE_CURRENT_SOURCE_DIR}/cmake/fastddsgen_layout.cmake"
  DEPENDS ${IDL_FILES} "${CMAKE_CURRENT_SOURCE_DIR}/cmake/fastddsgen_layout.cmake"
  COMMENT "fastddsgen -typeros2 (all IDL files)"
  VERBATIM)

# Generated code is not ours: no overwatch_target_defaults (-Werror) on it.
add_library(overwatch_msgs_fastdds STATIC ${FAST_SOURCES})
add_library(overwatch_msgs::fastdds ALIAS overwatch_msgs_fastdds)
set_target_properties(overwatch_msgs_fastdds PROPERTIES POSITION_INDEPENDENT_CODE ON
                      CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON)
target_include_directories(overwatch_msgs_fastdds PUBLIC
  $<BUILD_INTERFACE:${FAST_DIR}> $<INSTALL_INTERFACE:include/overwatch_msgs/fastdds>)
target_link_libraries(overwatch_msgs_fastdds PUBLIC fastrtps fastcdr)

add_library(overwatch_msgs_cyclone STATIC ${CYCLONE_SOURCES})
add_library(overwatch_msgs::cyclone ALIAS overwatch_msgs_cyclone)
set_target_properties(overwatch_msgs_cyclone PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_include_directories(overwatch_msgs_cyclone PUBLIC
  $<BUILD_INTERFACE:${CYCLONE_DIR}> $<INSTALL_INTERFACE:include/overwatch_msgs/cyclone>)
target_link_libraries(overwatch_msgs_cyclone PUBLIC CycloneDDS::ddsc)

add_library(overwatch_msgs_types INTERFACE)
add_library(overwatch_msgs::types ALIAS overwatch_msgs_types)
target_compile_features(overwatch_msgs_types INTERFACE cxx_std_17)
target_include_directories(overwatch_msgs_types INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>)

foreach(_t fastdds cyclone types)
  set_target_properties(overwatch_msgs_${_t} PROPERTIES EXPORT_NAME ${_t})
endforeach()
install(TARGETS overwatch_msgs_fastdds overwatch_msgs_cyclone overwatch_msgs_types
  EXPORT overwatch_msgsTargets ARCHIVE DESTINATION lib LIBRARY DESTINATION lib)
install(DIRECTORY "${FAST_DIR}/" DESTINATION include/overwatch_msgs/fastdds
  FILES_MATCHING PATTERN "*.h")
install(DIRECTORY "${CYCLONE_DIR}/" DESTINATION include/overwatch_msgs/cyclone
  FILES_MATCHING PATTERN "*.h")
install(DIRECTORY include/ DESTINATION include)
install(DIRECTORY "${IDL_ROOT}/" DESTINATION share/overwatch_msgs/idl)
install(EXPORT overwatch_msgsTargets NAMESPACE overwatch_msgs:: DESTINATION share/overwatch_msgs/cmake)
file(WRITE "${CMAKE_CURRENT_BINARY_DIR}/overwatch_msgsConfig.cmake"
"include(CMakeFindDependencyMacro)
find_dependency(fastcdr)
find_dependency(fastrtps)
find_dependency(CycloneDDS)
include(\${CMAKE_CURRENT_LIST_DIR}/overwatch_msgsTargets.cmake)
")
install(FILES "${CMAKE_CURRENT_BINARY_DIR}/overwatch_msgsConfig.cmake"
  DESTINATION share/overwatch_msgs/cmake)

include(CTest)
if(BUILD_TESTING)
  # Generated code lives in the build tree only: no generator output next to the sources.
  overwatch_add_check(overwatch_msgs_nothing_generated_in_the_source_tree LABEL unit
    COMMAND sh -c "test -z \"$(find '${IDL_ROOT}' '${CMAKE_CURRENT_SOURCE_DIR}' -name '*.cxx' -o -name '*.c' -o -name '*PubSubTypes.h' | head -1)\"")
endif()
