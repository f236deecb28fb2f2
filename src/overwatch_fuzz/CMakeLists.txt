cmake_minimum_required(VERSION 3.16)
project(overwatch_fuzz C CXX)

# libFuzzer targets for overwatch's decoders (docs/fuzzing.md). Built with clang only, in its
# own build tree:
#   . install/local_setup.sh   # the gcc workspace: overwatch_cmake and overwatch_idlgen
#   colcon build --base-paths src --packages-select overwatch_fuzz --build-base build-fuzz \
#     --install-base install-fuzz --cmake-args -DCMAKE_C_COMPILER=clang-14 \
#     -DCMAKE_CXX_COMPILER=clang++-14
# With any other compiler (the workspace's default gcc build) it configures to nothing.
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(STATUS "overwatch_fuzz: compiler is ${CMAKE_CXX_COMPILER_ID}, not Clang: no fuzz "
                 "targets (build it with clang, docs/fuzzing.md)")
  return()
endif()

find_package(overwatch_cmake REQUIRED)
find_package(overwatch_idlgen REQUIRED)  # a build tool (the idlc plugin), not code under test
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs)
find_package(Eigen3 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(ZLIB REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(ZSTD REQUIRED IMPORTED_TARGET libzstd)
pkg_check_modules(LZ4 REQUIRED IMPORTED_TARGET liblz4)

include(CTest)

# Assertions stay on (programmer errors are findings too); -O1 as libFuzzer recommends.
add_compile_options(-O1 -g -fno-omit-frame-pointer)
set(FUZZ_SANITIZERS -fsanitize=address,undefined -fno-sanitize-recover=all)
set(PKG ${CMAKE_CURRENT_SOURCE_DIR}/..)  # the packages whose code is under test

# overwatch_fuzz_library(<name> SOURCES ... INCLUDES ... LIBS ...)
#   The code under test, compiled again here from its package's sources with coverage
#   instrumentation (fuzzer-no-link) and the sanitizers: the gcc-built libraries in install/
#   carry neither. Only the sources the targets need. Warnings are shown, never errors (the
#   owners' gcc builds keep -Werror; clang must not break CI on their code).
function(overwatch_fuzz_library name)
  cmake_parse_arguments(ARG "" "" "SOURCES;INCLUDES;LIBS" ${ARGN})
  add_library(${name} STATIC ${ARG_SOURCES})
  target_compile_features(${name} PUBLIC cxx_std_17)
  target_compile_options(${name} PRIVATE -Wall -Wextra)
  target_compile_options(${name} PUBLIC ${FUZZ_SANITIZERS} -fsanitize=fuzzer-no-link)
  target_include_directories(${name} PUBLIC ${ARG_INCLUDES})
  target_link_libraries(${name} PUBLIC ${ARG_LIBS})
endfunction()

overwatch_fuzz_library(fuzz_protocol
  SOURCES ${PKG}/overwatch_core/src/protocol/robot_message.cpp
  INCLUDES ${PKG}/overwatch_core/include)

# The bottom packages everything above builds on: option and config errors, YAML fields, and
# the robot interface's config loader (the simulator's robots come from config/robots/).
file(GLOB FUZZ_UTIL_SOURCES CONFIGURE_DEPENDS ${PKG}/overwatch_util/src/*.cpp)
file(GLOB FUZZ_ROBOT_SOURCES CONFIGURE_DEPENDS ${PKG}/overwatch_robot/src/*.cpp)
overwatch_fuzz_library(fuzz_robot
  SOURCES ${FUZZ_UTIL_SOURCES} ${FUZZ_ROBOT_SOURCES}
  INCLUDES ${PKG}/overwatch_util/include ${PKG}/overwatch_robot/include
  LIBS opencv_core Eigen3::Eigen yaml-cpp)
target_compile_definitions(fuzz_robot PRIVATE
  OVERWATCH_ROBOT_CONFIG_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../../config/robots")

file(GLOB FUZZ_SIM_SOURCES CONFIGURE_DEPENDS ${PKG}/overwatch_sim/src/*.cpp)
overwatch_fuzz_library(fuzz_sim
  SOURCES ${FUZZ_SIM_SOURCES}
  INCLUDES ${PKG}/overwatch_core/include ${PKG}/overwatch_sim/include ${PKG}/overwatch_sim/src
  LIBS fuzz_robot opencv_core opencv_imgproc Eigen3::Eigen yaml-cpp)

overwatch_fuzz_library(fuzz_world_ipc
  SOURCES ${PKG}/overwatch_nodes/src/world/wire.cpp
          ${PKG}/overwatch_nodes/src/world/protocol.cpp
          ${PKG}/overwatch_nodes/src/world/world_dispatch.cpp
  INCLUDES ${PKG}/overwatch_nodes/include
  LIBS fuzz_sim)

file(GLOB FUZZ_BAG_SOURCES CONFIGURE_DEPENDS ${PKG}/overwatch_bag/src/*.cpp)
overwatch_fuzz_library(fuzz_bag
  SOURCES ${FUZZ_BAG_SOURCES}
  INCLUDES ${PKG}/overwatch_bag/include ${PKG}/overwatch_bag/src
  LIBS ZLIB::ZLIB PkgConfig::ZSTD PkgConfig::LZ4 yaml-cpp)

# The DDS wire -> core path. The vendors' types (fastddsgen classes, idlc descriptors) and the
# mirrors come from the gcc-built overwatch_msgs of the underlay: compiling the ~40 fastddsgen
# files again with ASan would double CI's cost of this package for code that only calls Fast
# CDR (uninstrumented, it still runs under ASan's allocator). The per-type glue both vendors'
# conversions are generated from is compiled here, instrumented, with the conversions and the
# core parts they feed.
find_package(overwatch_msgs REQUIRED)
overwatch_idl_generate(fuzz_glue IDL_ROOT ${overwatch_msgs_IDL_DIR}
  OUT_DIR ${CMAKE_CURRENT_BINARY_DIR}/glue NAMESPACE overwatch::msgs PARTS fastdds cyclone samples)

file(GLOB FUZZ_CORE_SOURCES CONFIGURE_DEPENDS ${PKG}/overwatch_core/src/map/*.cpp
     ${PKG}/overwatch_core/src/geometry/*.cpp ${PKG}/overwatch_core/src/sonar/*.cpp
     ${PKG}/overwatch_core/src/protocol/*.cpp ${PKG}/overwatch_core/src/util/*.cpp)
overwatch_fuzz_library(fuzz_core
  SOURCES ${FUZZ_CORE_SOURCES}
  INCLUDES ${PKG}/overwatch_core/include
  LIBS fuzz_robot opencv_core opencv_imgproc opencv_imgcodecs Eigen3::Eigen)
file(GLOB FUZZ_CONVERSIONS_SOURCES CONFIGURE_DEPENDS ${PKG}/overwatch_dds/src/conversions_*.cpp)
overwatch_fuzz_library(fuzz_dds_conversions
  SOURCES ${FUZZ_CONVERSIONS_SOURCES}
  INCLUDES ${PKG}/overwatch_dds/include
  LIBS fuzz_core overwatch_msgs::types)
# Each vendor's codec sees only its own generated tree (they share header names).
overwatch_fuzz_library(fuzz_dds_fastdds
  SOURCES support/dds_fastdds_codec.cpp ${fuzz_glue_FASTDDS_SOURCES}
  INCLUDES ${CMAKE_CURRENT_SOURCE_DIR}/support ${PKG}/overwatch_dds/include
           ${PKG}/overwatch_dds/src/fastdds ${fuzz_glue_FASTDDS_DIR}
  LIBS overwatch_msgs::fastdds overwatch_msgs::types)
overwatch_fuzz_library(fuzz_dds_cyclone
  SOURCES support/dds_cyclone_codec.cpp ${fuzz_glue_CYCLONE_SOURCES}
  INCLUDES ${CMAKE_CURRENT_SOURCE_DIR}/support ${PKG}/overwatch_dds/include
           ${PKG}/overwatch_dds/src/cyclone ${fuzz_glue_CYCLONE_DIR}
  LIBS overwatch_msgs::cyclone overwatch_msgs::types)

# The targets' own helpers: sanitized, not instrumented (their branches are not findings).
function(overwatch_fuzz_support name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_library(${name} STATIC ${ARG_SOURCES})
  overwatch_target_defaults(${name})
  target_compile_options(${name} PUBLIC ${FUZZ_SANITIZERS})
  target_include_directories(${name} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/support)
  target_link_libraries(${name} PUBLIC ${ARG_LIBS})
endfunction()
overwatch_fuzz_support(fuzz_check SOURCES support/fuzz_check.cpp)
overwatch_fuzz_support(fuzz_yaml_mutator SOURCES support/yaml_mutator.cpp LIBS yaml-cpp)
overwatch_fuzz_support(fuzz_sim_checks SOURCES support/sim_checks.cpp LIBS fuzz_check fuzz_sim)
target_compile_definitions(fuzz_sim_checks PRIVATE
  OVERWATCH_FUZZ_ARENAS_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../../config/arenas"
  OVERWATCH_FUZZ_ROBOTS_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../../config/robots")
overwatch_fuzz_support(fuzz_mcap_checks SOURCES support/mcap_checks.cpp LIBS fuzz_check fuzz_bag)
# The cover topics' one decoder (overwatch_nodes' cover wire), instrumented as the code under test.
overwatch_fuzz_library(fuzz_cover_wire
  SOURCES ${PKG}/overwatch_nodes/src/map/cover_wire.cpp
  INCLUDES ${PKG}/overwatch_nodes/include
  LIBS fuzz_dds_conversions)
overwatch_fuzz_support(fuzz_dds_checks SOURCES support/dds_core_checks.cpp
  support/dds_cover_checks.cpp LIBS fuzz_check fuzz_dds_conversions fuzz_cover_wire)
target_compile_definitions(fuzz_dds_checks PRIVATE
  OVERWATCH_FUZZ_ROBOTS_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../../config/robots")

# Replays run under the same limits as the fuzzing runs (docs/fuzzing.md); a property failure
# aborts, a sanitizer report exits non-zero: either fails the CTest test.
set(FUZZ_ENV "ASAN_OPTIONS=detect_leaks=1:allocator_may_return_null=1"
             "UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1")

# overwatch_fuzz_target(<name> LIBS ... [ARGS libFuzzer flags...])
#   targets/<name>_fuzz.cpp -> executable <name>_fuzz, its corpus corpus/<name>/, its dictionary
#   dict/<name>.dict when present, ARGS for every run (-max_len, memory limits). Registers the
#   CTest test fuzz_replay_<name> (label unit): every corpus input once, under the sanitizers.
#   Every run also gets -timeout=10 (an input that takes longer is a hang). Writes
#   <name>_fuzz.args (these flags, one a line) for fuzz.sh.
function(overwatch_fuzz_target name)
  cmake_parse_arguments(ARG "" "" "LIBS;ARGS" ${ARGN})
  set(exe ${name}_fuzz)
  add_executable(${exe} targets/${name}_fuzz.cpp)
  overwatch_target_defaults(${exe})
  target_compile_options(${exe} PRIVATE ${FUZZ_SANITIZERS} -fsanitize=fuzzer)
  target_link_options(${exe} PRIVATE ${FUZZ_SANITIZERS} -fsanitize=fuzzer)
  target_compile_definitions(${exe} PRIVATE
    OVERWATCH_FUZZ_ARENAS_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../../config/arenas")
  target_link_libraries(${exe} PRIVATE fuzz_check ${ARG_LIBS})
  set(args -timeout=10 ${ARG_ARGS})
  set(dict ${CMAKE_CURRENT_SOURCE_DIR}/dict/${name}.dict)
  if(EXISTS ${dict})
    list(APPEND args -dict=${dict})
  endif()
  string(REPLACE ";" "\n" _lines "${args}")
  file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/${exe}.args "${_lines}\n")
  if(BUILD_TESTING)
    overwatch_add_check(fuzz_replay_${name} LABEL unit
      COMMAND $<TARGET_FILE:${exe}> ${args} -runs=0 ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name})
    set_tests_properties(fuzz_replay_${name} PROPERTIES ENVIRONMENT "${FUZZ_ENV}")
  endif()
  install(TARGETS ${exe} RUNTIME DESTINATION lib/overwatch_fuzz)
endfunction()

# One line per target (docs/fuzzing.md, "Adding a target").
overwatch_fuzz_target(robot_message LIBS fuzz_protocol ARGS -max_len=128)
overwatch_fuzz_target(robot_message_format LIBS fuzz_protocol ARGS -max_len=17)
overwatch_fuzz_target(arena LIBS fuzz_sim fuzz_sim_checks fuzz_yaml_mutator ARGS -max_len=4096)
overwatch_fuzz_target(sim_options LIBS fuzz_sim fuzz_sim_checks fuzz_yaml_mutator ARGS -max_len=2048)
overwatch_fuzz_target(world_request LIBS fuzz_world_ipc fuzz_sim_checks ARGS -max_len=512)
overwatch_fuzz_target(world_response LIBS fuzz_world_ipc ARGS -max_len=4096)
overwatch_fuzz_target(mcap_reader LIBS fuzz_bag fuzz_mcap_checks
  ARGS -max_len=65536 -malloc_limit_mb=256 -rss_limit_mb=1024)
overwatch_fuzz_target(mcap_roundtrip LIBS fuzz_bag fuzz_mcap_checks
  ARGS -max_len=16384 -malloc_limit_mb=256 -rss_limit_mb=1024)
overwatch_fuzz_target(qos_yaml LIBS fuzz_bag fuzz_yaml_mutator ARGS -max_len=2048)
overwatch_fuzz_target(dds_wire LIBS fuzz_dds_fastdds fuzz_dds_cyclone fuzz_dds_checks
  ARGS -max_len=8192 -malloc_limit_mb=256 -rss_limit_mb=1024)

# Seed files of the MCAP corpus (not a fuzzer): build/overwatch_fuzz/mcap_seeds DIR.
add_executable(mcap_seeds tools/mcap_seeds.cpp)
overwatch_target_defaults(mcap_seeds)
target_link_options(mcap_seeds PRIVATE ${FUZZ_SANITIZERS} -fsanitize=fuzzer-no-link)
target_link_libraries(mcap_seeds PRIVATE fuzz_bag)

# Seed files of the DDS corpus (not a fuzzer): build-fuzz/overwatch_fuzz/dds_seeds DIR.
add_executable(dds_seeds tools/dds_seeds.cpp ${fuzz_glue_SAMPLES_SOURCES})
overwatch_target_defaults(dds_seeds)
target_include_directories(dds_seeds PRIVATE support ${fuzz_glue_SAMPLES_DIR})
target_compile_options(dds_seeds PRIVATE ${FUZZ_SANITIZERS})
target_link_options(dds_seeds PRIVATE ${FUZZ_SANITIZERS} -fsanitize=fuzzer-no-link)
target_link_libraries(dds_seeds PRIVATE fuzz_dds_fastdds fuzz_dds_cyclone)
