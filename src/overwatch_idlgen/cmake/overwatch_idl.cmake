# The IDL build, shared by overwatch_msgs (idl/) and by tests with an IDL of their own:
#
# overwatch_idl_vendor_libraries(<prefix> IDL_ROOT <dir> OUT_DIR <dir>)   (the project needs C and CXX)
#   fastddsgen -typeros2 (one JVM start for all files) and idlc (C, one call per file) over every
#   .idl below IDL_ROOT, into OUT_DIR/fastdds and OUT_DIR/cyclone (same <pkg>/msg/<File>.h
#   names in both: a translation unit may see only one). Static libraries <prefix>_fastdds and
#   <prefix>_cyclone (generated code: no -Werror).
#
# overwatch_idl_generate(<prefix> IDL_ROOT <dir> OUT_DIR <dir> NAMESPACE <ns> PARTS <part>...)
#   The overwatch_idlgen plugin over every .idl below IDL_ROOT (one idlc call on an umbrella
#   file). Parts: mirrors (the vendor-neutral structs in namespace <ns>), samples, fastdds,
#   cyclone (docs/codegen.md). Sets in the caller, for the parts asked for:
#     <prefix>_INCLUDE_DIR       OUT_DIR/include (mirrors)
#     <prefix>_MIRROR_HEADERS    the generated headers (sources of a target, so they get built)
#     <prefix>_SAMPLES_DIR, <prefix>_SAMPLES_SOURCES
#     <prefix>_FASTDDS_DIR, <prefix>_FASTDDS_SOURCES   (compile with the backend's src/fastdds)
#     <prefix>_CYCLONE_DIR, <prefix>_CYCLONE_SOURCES   (compile with the backend's src/cyclone)
#
# Each IDL file must declare its structs in module <pkg>::msg and live in <pkg>/msg/ below
# IDL_ROOT (the ROS 2 layout); a struct annotated @topic may be a topic's type.

set(OVERWATCH_IDLGEN_CMAKE_DIR "${CMAKE_CURRENT_LIST_DIR}")

function(_overwatch_idl_files root out_rels out_files)
  file(GLOB_RECURSE rels CONFIGURE_DEPENDS RELATIVE "${root}" "${root}/*.idl")
  list(SORT rels)
  set(files "")
  foreach(rel IN LISTS rels)
    list(APPEND files "${root}/${rel}")
  endforeach()
  set(${out_rels} "${rels}" PARENT_SCOPE)
  set(${out_files} "${files}" PARENT_SCOPE)
endfunction()

function(_overwatch_idl_find_tools)
  find_program(FASTDDSGEN_EXECUTABLE fastddsgen REQUIRED)
  if(NOT IDLC_EXECUTABLE)
    if(TARGET CycloneDDS::idlc)
      set(IDLC_EXECUTABLE CycloneDDS::idlc CACHE STRING "idlc" FORCE)
    else()
      find_program(IDLC_EXECUTABLE idlc REQUIRED)  # Debian ships it in cyclonedds-tools
    endif()
  endif()
endfunction()

function(overwatch_idl_vendor_libraries prefix)
  cmake_parse_arguments(ARG "" "IDL_ROOT;OUT_DIR" "" ${ARGN})
  _overwatch_idl_find_tools()
  get_filename_component(root "${ARG_IDL_ROOT}" ABSOLUTE)
  _overwatch_idl_files("${root}" rels files)
  set(flat_dir "${ARG_OUT_DIR}/fastdds_flat")
  set(fast_dir "${ARG_OUT_DIR}/fastdds")
  set(cyclone_dir "${ARG_OUT_DIR}/cyclone")
  set(fast_sources "")
  set(fast_outputs "")
  set(cyclone_sources "")
  foreach(rel IN LISTS rels)
    get_filename_component(dir "${rel}" DIRECTORY)
    get_filename_component(name "${rel}" NAME_WE)
    # A file declaring a struct also gets a TopicDataType.
    file(READ "${root}/${rel}" idl_text)
    set(stems "${name}")
    if(idl_text MATCHES "struct [A-Za-z_]+")
      list(APPEND stems "${name}PubSubTypes")
    endif()
    foreach(stem IN LISTS stems)
      list(APPEND fast_sources "${fast_dir}/${dir}/${stem}.cxx")
      list(APPEND fast_outputs "${fast_dir}/${dir}/${stem}.cxx" "${fast_dir}/${dir}/${stem}.h")
    endforeach()
    add_custom_command(
      OUTPUT "${cyclone_dir}/${dir}/${name}.c" "${cyclone_dir}/${dir}/${name}.h"
      COMMAND ${IDLC_EXECUTABLE} -f case-sensitive -x final -I "${root}" -b "${root}"
              -o "${cyclone_dir}" "${root}/${rel}"
      DEPENDS "${root}/${rel}" ${files}
      COMMENT "idlc ${rel}"
      VERBATIM)
    list(APPEND cyclone_sources "${cyclone_dir}/${dir}/${name}.c")
  endforeach()
  # fastddsgen is a JVM start per call (~10 s on a busy machine): one call for all files. It
  # warns that it ignores @topic (a Cyclone and overwatch_idlgen annotation).
  add_custom_command(
    OUTPUT ${fast_outputs}
    COMMAND ${CMAKE_COMMAND} -E make_directory "${flat_dir}"
    COMMAND ${FASTDDSGEN_EXECUTABLE} -typeros2 -cs -replace -I "${root}" -d "${flat_dir}" ${files}
    COMMAND ${CMAKE_COMMAND} -DFLAT_DIR=${flat_dir} -DOUT_DIR=${fast_dir} "-DIDL_RELS=${rels}"
            -P "${OVERWATCH_IDLGEN_CMAKE_DIR}/fastddsgen_layout.cmake"
    DEPENDS ${files} "${OVERWATCH_IDLGEN_CMAKE_DIR}/fastddsgen_layout.cmake"
    COMMENT "fastddsgen -typeros2 (all IDL files below ${root})"
    VERBATIM)

  # Generated code is not ours: no overwatch_target_defaults (-Werror) on it.
  add_library(${prefix}_fastdds STATIC ${fast_sources})
  set_target_properties(${prefix}_fastdds PROPERTIES POSITION_INDEPENDENT_CODE ON
                        CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON)
  target_include_directories(${prefix}_fastdds PUBLIC $<BUILD_INTERFACE:${fast_dir}>)
  target_link_libraries(${prefix}_fastdds PUBLIC fastrtps fastcdr)
  add_library(${prefix}_cyclone STATIC ${cyclone_sources})
  set_target_properties(${prefix}_cyclone PROPERTIES POSITION_INDEPENDENT_CODE ON)
  target_include_directories(${prefix}_cyclone PUBLIC $<BUILD_INTERFACE:${cyclone_dir}>)
  target_link_libraries(${prefix}_cyclone PUBLIC CycloneDDS::ddsc)
endfunction()

function(overwatch_idl_generate prefix)
  cmake_parse_arguments(ARG "" "IDL_ROOT;OUT_DIR;NAMESPACE" "PARTS" ${ARGN})
  _overwatch_idl_find_tools()
  get_filename_component(root "${ARG_IDL_ROOT}" ABSOLUTE)
  _overwatch_idl_files("${root}" rels files)
  string(REPLACE "::" "/" ns_dir "${ARG_NAMESPACE}")
  set(outputs "")
  if("mirrors" IN_LIST ARG_PARTS)
    set(headers "")
    foreach(rel IN LISTS rels)
      string(REGEX REPLACE "\\.idl$" ".hpp" header "${rel}")
      list(APPEND headers "${ARG_OUT_DIR}/include/${ns_dir}/${header}")
    endforeach()
    foreach(name all topic_types ros2msg)
      list(APPEND headers "${ARG_OUT_DIR}/include/${ns_dir}/${name}.hpp")
    endforeach()
    list(APPEND outputs ${headers})
    set(${prefix}_INCLUDE_DIR "${ARG_OUT_DIR}/include" PARENT_SCOPE)
    set(${prefix}_MIRROR_HEADERS "${headers}" PARENT_SCOPE)
  endif()
  foreach(part samples fastdds cyclone)
    if(NOT part IN_LIST ARG_PARTS)
      continue()
    endif()
    set(stem "${part}_glue")
    if(part STREQUAL "samples")
      set(stem "samples")
    endif()
    string(TOUPPER "${part}" PART)
    set(dir "${ARG_OUT_DIR}/${part}")
    list(APPEND outputs "${dir}/${ns_dir}/${stem}.hpp" "${dir}/${ns_dir}/${stem}.cpp")
    set(${prefix}_${PART}_DIR "${dir}" PARENT_SCOPE)
    set(${prefix}_${PART}_SOURCES "${dir}/${ns_dir}/${stem}.cpp" PARENT_SCOPE)
  endforeach()

  # One idlc run over an umbrella file that includes every IDL file.
  set(umbrella "${ARG_OUT_DIR}/all.idl")
  set(umbrella_text "// Generated: every IDL file below ${root}, for overwatch_idlgen.\n")
  foreach(rel IN LISTS rels)
    string(APPEND umbrella_text "#include \"${rel}\"\n")
  endforeach()
  file(CONFIGURE OUTPUT "${umbrella}" CONTENT "${umbrella_text}" @ONLY)
  string(REPLACE ";" "," parts "${ARG_PARTS}")
  set(stamp "${ARG_OUT_DIR}/overwatch_idlgen.stamp")
  add_custom_command(
    OUTPUT "${stamp}" ${outputs}
    COMMAND ${IDLC_EXECUTABLE} -l "$<TARGET_FILE:overwatch_idlgen::plugin>"
            -N "${ARG_NAMESPACE}" -P "${parts}" -f case-sensitive -x final
            -I "${root}" -b "${root}" -o "${ARG_OUT_DIR}" "${umbrella}"
    COMMAND ${CMAKE_COMMAND} -E touch "${stamp}"
    DEPENDS ${files} "${umbrella}" overwatch_idlgen::plugin
    COMMENT "overwatch_idlgen ${parts} (${ARG_NAMESPACE}, all IDL files below ${root})"
    VERBATIM)
endfunction()
