# overwatch_target_defaults(<target>)
#   C++17, -Wall -Wextra -Werror, and the sanitizers when OVERWATCH_SANITIZE is ON.
#   Apply it to every project target (never to generated code targets).
option(OVERWATCH_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)

function(overwatch_target_defaults target)
  target_compile_features(${target} PUBLIC cxx_std_17)
  set_target_properties(${target} PROPERTIES CXX_EXTENSIONS OFF POSITION_INDEPENDENT_CODE ON)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Werror)
  if(OVERWATCH_SANITIZE)
    target_compile_options(${target} PUBLIC -fsanitize=address,undefined -fno-omit-frame-pointer
                                            -fno-sanitize-recover=all)
    target_link_options(${target} PUBLIC -fsanitize=address,undefined)
  endif()
endfunction()

# Test labels and their per-test timeouts (seconds). Every test carries exactly one of these:
#   unit         pure logic, no process, no network, no whole mission     `ctest -L unit`: seconds
#   integration  several parts together in one process, or a real child process (CLI cases)
#   dds          real DDS participants (both vendors), each test on its own domain id
#   acceptance   whole in-process missions on shipped and generated arenas
#   e2e          the DDS deployment: several real processes, whole missions
set(OVERWATCH_TEST_TIMEOUT_unit 30)
set(OVERWATCH_TEST_TIMEOUT_integration 120)
set(OVERWATCH_TEST_TIMEOUT_dds 180)
set(OVERWATCH_TEST_TIMEOUT_acceptance 600)
set(OVERWATCH_TEST_TIMEOUT_e2e 1800)

# overwatch_test_timeout(<label> <out-var>): fails the configure step for an unknown label.
function(overwatch_test_timeout label out)
  if(NOT DEFINED OVERWATCH_TEST_TIMEOUT_${label})
    message(FATAL_ERROR "overwatch test label '${label}': must be unit, integration, dds, acceptance or e2e")
  endif()
  set(${out} ${OVERWATCH_TEST_TIMEOUT_${label}} PARENT_SCOPE)
endfunction()

# Files per unity batch of a test executable (see overwatch_add_gtest); 1 or 0 turns batching off.
set(OVERWATCH_TEST_UNITY_BATCH 8 CACHE STRING "Test sources per unity translation unit (<= 1: off)")

# overwatch_add_gtest(<name> LABEL <label> SOURCES ... LIBS ... [RUN_SERIAL])
#   One gtest executable, each TEST registered with CTest via gtest_discover_tests, with the
#   label's timeout. One label per test: gtest_discover_tests (CMake 3.25) flattens list-valued
#   properties, so a second label would be read as a property name; select finer groups by
#   name (ctest -R) instead.
function(overwatch_add_gtest name)
  cmake_parse_arguments(ARG "RUN_SERIAL" "LABEL" "SOURCES;LIBS" ${ARGN})
  if(NOT ARG_LABEL)
    message(FATAL_ERROR "overwatch_add_gtest(${name}): LABEL is required")
  endif()
  overwatch_test_timeout(${ARG_LABEL} _timeout)
  find_package(GTest REQUIRED)
  include(GoogleTest)
  add_executable(${name} ${ARG_SOURCES})
  overwatch_target_defaults(${name})
  # Test sources are compiled in batches of OVERWATCH_TEST_UNITY_BATCH files per translation
  # unit: most of a test file's compile time is gtest's headers and template instances, which
  # a batch shares (about 4x less CPU for the tests). Contract for test files: names at
  # namespace scope (anonymous namespaces included) must be unique within the executable.
  if(OVERWATCH_TEST_UNITY_BATCH GREATER 1)
    set_target_properties(${name} PROPERTIES UNITY_BUILD ON
                                             UNITY_BUILD_BATCH_SIZE ${OVERWATCH_TEST_UNITY_BATCH})
  endif()
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest GTest::gtest_main GTest::gmock)
  set(_props TIMEOUT ${_timeout} LABELS ${ARG_LABEL})
  if(ARG_RUN_SERIAL)
    list(APPEND _props RUN_SERIAL TRUE)
  endif()
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES ${_props})
endfunction()

# overwatch_add_check(<name> LABEL <label> COMMAND ... [WORKING_DIRECTORY dir])
#   A plain CTest command (source greps, link checks) with a label and its timeout.
function(overwatch_add_check name)
  cmake_parse_arguments(ARG "" "LABEL;WORKING_DIRECTORY" "COMMAND" ${ARGN})
  overwatch_test_timeout(${ARG_LABEL} _timeout)
  if(ARG_WORKING_DIRECTORY)
    add_test(NAME ${name} COMMAND ${ARG_COMMAND} WORKING_DIRECTORY ${ARG_WORKING_DIRECTORY})
  else()
    add_test(NAME ${name} COMMAND ${ARG_COMMAND})
  endif()
  set_tests_properties(${name} PROPERTIES TIMEOUT ${_timeout} LABELS ${ARG_LABEL})
endfunction()
