cmake_minimum_required(VERSION 3.21)
project(overwatch_idlgen C CXX)

# overwatch_idlgen: the generator of the per-type glue (docs/codegen.md), an idlc generator
# plugin (`idlc -l <path of liboverwatch_idlgen.so>`), and the CMake functions of the IDL build
# (cmake/overwatch_idl.cmake) that overwatch_msgs and the tests call.
#   src/idl_walk.c   libidl tree -> sink.h (C: libidl's headers do not compile as C++)
#   src/sink.cpp     sink.h -> model -> emitters -> files
#   src/model.*, naming.*, emit*.cpp   the type model and the emitters (model -> text, tested)
find_package(overwatch_cmake REQUIRED)
find_package(CycloneDDS REQUIRED)  # CycloneDDS::idl, libidl
find_package(OpenSSL REQUIRED)  # emit_typehash.cpp: the SHA-256 of the ROS 2 type hashes

# The plugin runs inside idlc: no sanitizers (overwatch_target_defaults), only the warnings.
function(overwatch_idlgen_defaults target)
  set_target_properties(${target} PROPERTIES CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON
                        CXX_EXTENSIONS OFF C_STANDARD 11 POSITION_INDEPENDENT_CODE ON)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Werror)
endfunction()

add_library(overwatch_idlgen_emitters STATIC src/model.cpp src/naming.cpp src/emit.cpp
  src/emit_mirrors.cpp src/emit_ros2msg.cpp src/emit_typehash.cpp src/emit_samples.cpp src/emit_fastdds.cpp
  src/emit_cyclone.cpp)
overwatch_idlgen_defaults(overwatch_idlgen_emitters)
target_include_directories(overwatch_idlgen_emitters PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(overwatch_idlgen_emitters PRIVATE OpenSSL::Crypto)

add_library(overwatch_idlgen_plugin MODULE src/idl_walk.c src/sink.cpp)
add_library(overwatch_idlgen::plugin ALIAS overwatch_idlgen_plugin)
overwatch_idlgen_defaults(overwatch_idlgen_plugin)
set_target_properties(overwatch_idlgen_plugin PROPERTIES OUTPUT_NAME overwatch_idlgen
                      EXPORT_NAME plugin)
target_link_libraries(overwatch_idlgen_plugin PRIVATE overwatch_idlgen_emitters CycloneDDS::idl)

install(TARGETS overwatch_idlgen_plugin EXPORT overwatch_idlgenTargets LIBRARY DESTINATION lib)
install(EXPORT overwatch_idlgenTargets NAMESPACE overwatch_idlgen::
        DESTINATION share/overwatch_idlgen/cmake)
install(FILES cmake/overwatch_idl.cmake cmake/fastddsgen_layout.cmake
        DESTINATION share/overwatch_idlgen/cmake)
file(WRITE "${CMAKE_CURRENT_BINARY_DIR}/overwatch_idlgenConfig.cmake"
"include(\${CMAKE_CURRENT_LIST_DIR}/overwatch_idlgenTargets.cmake)
include(\${CMAKE_CURRENT_LIST_DIR}/overwatch_idl.cmake)
")
install(FILES "${CMAKE_CURRENT_BINARY_DIR}/overwatch_idlgenConfig.cmake"
        DESTINATION share/overwatch_idlgen/cmake)

include(CTest)
if(BUILD_TESTING)
  file(GLOB IDLGEN_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test/*_test.cpp)
  overwatch_add_gtest(overwatch_idlgen_test LABEL unit SOURCES ${IDLGEN_TESTS}
    LIBS overwatch_idlgen_emitters)
  find_program(IDLC_EXECUTABLE idlc REQUIRED)
  # The plugin inside idlc: an IDL the generated code cannot express fails with one line naming
  # the file, the line and the construct; a good one writes every part.
  overwatch_add_check(overwatch_idlgen_plugin_in_idlc LABEL integration
    COMMAND ${CMAKE_COMMAND} -DIDLC=${IDLC_EXECUTABLE} -DPLUGIN=$<TARGET_FILE:overwatch_idlgen_plugin>
            -DIDL_DIR=${CMAKE_CURRENT_SOURCE_DIR}/test/idl -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/plugin_check
            -P ${CMAKE_CURRENT_SOURCE_DIR}/test/plugin_check.cmake)
endif()
