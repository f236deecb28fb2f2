# cmake -DIDLC=<idlc> -DPLUGIN=<liboverwatch_idlgen.so> -DIDL_DIR=<test/idl> -DWORK_DIR=<dir>
#       -P plugin_check.cmake
# The plugin inside idlc: a good IDL writes every part with every member; each IDL under bad/
# fails with a line "<file>:<line>:<column>: overwatch_idlgen: <what>"; a bad option fails.
file(REMOVE_RECURSE "${WORK_DIR}")

function(run_idlc root file)
  execute_process(
    COMMAND "${IDLC}" -l "${PLUGIN}" ${ARGN} -f case-sensitive -x final -I "${root}" -b "${root}"
            -o "${WORK_DIR}/out" "${root}/${file}"
    RESULT_VARIABLE rc ERROR_VARIABLE err OUTPUT_QUIET)
  set(rc "${rc}" PARENT_SCOPE)
  set(err "${err}" PARENT_SCOPE)
endfunction()

run_idlc("${IDL_DIR}/good" demo_msgs/msg/Demo.idl -N demo::msgs)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "good IDL: idlc exited ${rc}: ${err}")
endif()
foreach(f include/demo/msgs/demo_msgs/msg/Demo.hpp include/demo/msgs/all.hpp
          include/demo/msgs/topic_types.hpp include/demo/msgs/ros2msg.hpp
          samples/demo/msgs/samples.cpp fastdds/demo/msgs/fastdds_glue.cpp
          cyclone/demo/msgs/cyclone_glue.cpp)
  if(NOT EXISTS "${WORK_DIR}/out/${f}")
    message(FATAL_ERROR "good IDL: ${f} not written")
  endif()
endforeach()
file(READ "${WORK_DIR}/out/include/demo/msgs/demo_msgs/msg/Demo.hpp" mirror)
foreach(expected "struct Part {" "struct Demo {" "kMemberCount = 3;" "kMemberCount = 1;"
                 "inline constexpr std::uint8_t MODE = 1;" "kPartsMaxSize = 4;")
  string(FIND "${mirror}" "${expected}" at)
  if(at EQUAL -1)
    message(FATAL_ERROR "good IDL: \"${expected}\" missing from Demo.hpp:\n${mirror}")
  endif()
endforeach()

set(cases
  "Enum.idl:2:3: overwatch_idlgen: unsupported declaration (enum)"
  "Keyed.idl:3:10: overwatch_idlgen: @key, @optional and @external members are not supported"
  "Matrix.idl:3:10: overwatch_idlgen: multi-dimensional arrays are not supported"
  "Names.idl:3:5: overwatch_idlgen: sequences of bounded strings are not supported"
  "NotInMsg.idl:2:10: overwatch_idlgen: struct NotInMsg must be declared in module <package>::msg"
  "StringArray.idl:3:12: overwatch_idlgen: arrays of strings are not supported"
  "Typedef.idl:2:3: overwatch_idlgen: unsupported declaration (typedef)")
foreach(case IN LISTS cases)
  string(REGEX MATCH "^[A-Za-z]+\\.idl" file "${case}")
  run_idlc("${IDL_DIR}/bad" "bad_msgs/msg/${file}")
  string(FIND "${err}" "bad_msgs/msg/${case}" at)
  if(rc EQUAL 0 OR at EQUAL -1)
    message(FATAL_ERROR "bad_msgs/msg/${file}: exit ${rc}, expected \"${case}\" on stderr, got: ${err}")
  endif()
endforeach()

run_idlc("${IDL_DIR}/good" demo_msgs/msg/Demo.idl -P mirrors,java)
string(FIND "${err}" "-P mirrors,java: unknown part \"java\"" at)
if(rc EQUAL 0 OR at EQUAL -1)
  message(FATAL_ERROR "-P java: exit ${rc}, stderr: ${err}")
endif()
message(STATUS "overwatch_idlgen in idlc: the good IDL written, the bad ones and a bad option rejected")
