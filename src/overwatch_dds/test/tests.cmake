# The tests of overwatch_dds (included from CMakeLists.txt), in two executables:
#   overwatch_dds_unit_test  LABEL unit  no participant: message <-> core conversions, QoS
#                            translations, options, config files, the generated structs and both
#                            vendors' generated glue
#   overwatch_dds_test       LABEL dds   real participants of both vendors, each test on its own
#                            domain id (test_support.hpp)
# Both cover idl/ and the test IDL (test/idl, every kind of field), generated exactly alike.
set(TEST_DIR ${CMAKE_CURRENT_SOURCE_DIR}/test)
set(TEST_GEN ${CMAKE_CURRENT_BINARY_DIR}/test_idl)
find_package(GTest REQUIRED)
find_package(tinyxml2 REQUIRED)

overwatch_idl_vendor_libraries(overwatch_dds_test_idl IDL_ROOT ${TEST_DIR}/idl
  OUT_DIR ${TEST_GEN}/vendor)
overwatch_idl_generate(overwatch_dds_test_gen IDL_ROOT ${TEST_DIR}/idl OUT_DIR ${TEST_GEN}/gen
  NAMESPACE overwatch::test_msgs PARTS mirrors samples fastdds cyclone)

# Vendor-neutral: the test IDL's structs, and the sample makers of both IDLs.
add_library(overwatch_dds_test_samples STATIC ${overwatch_dds_glue_SAMPLES_SOURCES}
  ${overwatch_dds_test_gen_SAMPLES_SOURCES} ${overwatch_dds_test_gen_MIRROR_HEADERS})
overwatch_target_defaults(overwatch_dds_test_samples)
target_include_directories(overwatch_dds_test_samples PUBLIC ${overwatch_dds_glue_SAMPLES_DIR}
  ${overwatch_dds_test_gen_SAMPLES_DIR} ${overwatch_dds_test_gen_INCLUDE_DIR})
target_link_libraries(overwatch_dds_test_samples PUBLIC overwatch_msgs::types)

# Per vendor (the vendor trees share header names, so each is its own object library): the test
# IDL's glue and entities (dds), and the glue round trips of both IDLs (unit).
foreach(_vendor fastdds cyclone)
  string(TOUPPER ${_vendor} _VENDOR)
  set(_includes ${DDS_INCLUDE} ${CMAKE_CURRENT_SOURCE_DIR}/src/${_vendor} ${TEST_DIR}
      ${overwatch_dds_glue_${_VENDOR}_DIR} ${overwatch_dds_test_gen_${_VENDOR}_DIR})
  set(_libs overwatch_dds_test_samples overwatch_dds_test_idl_${_vendor} overwatch_msgs::${_vendor}
      spdlog::spdlog GTest::gtest)
  add_library(overwatch_dds_test_glue_${_vendor} OBJECT
    ${overwatch_dds_test_gen_${_VENDOR}_SOURCES} ${TEST_DIR}/test_types_${_vendor}.cpp)
  add_library(overwatch_dds_unit_${_vendor} OBJECT ${TEST_DIR}/round_trip_${_vendor}_test.cpp)
  foreach(_t overwatch_dds_test_glue_${_vendor} overwatch_dds_unit_${_vendor})
    overwatch_target_defaults(${_t})
    target_include_directories(${_t} PRIVATE ${_includes})
    target_link_libraries(${_t} PUBLIC ${_libs})
  endforeach()
endforeach()

set(_unit_tests conversions_test config_files_test generated_types_test qos_test qos_file_test
    ros_graph_test
    vendor_qos_test vendor_test)
set(_dds_tests discovery_test entity_test image_test peer_test qos_events_test raw_entities_test
    node_graph_test security_test test_idl_exchange_test type_hash_test type_matrix_test)
list(TRANSFORM _unit_tests PREPEND ${TEST_DIR}/)
list(TRANSFORM _unit_tests APPEND .cpp)
list(TRANSFORM _dds_tests PREPEND ${TEST_DIR}/)
list(TRANSFORM _dds_tests APPEND .cpp)
# Every *_test.cpp belongs to one of the two.
file(GLOB _all_tests CONFIGURE_DEPENDS ${TEST_DIR}/*_test.cpp)
foreach(_t IN LISTS _all_tests)
  if(NOT _t IN_LIST _unit_tests AND NOT _t IN_LIST _dds_tests AND NOT _t MATCHES "round_trip_")
    message(FATAL_ERROR "${_t}: add it to the unit or dds tests in test/tests.cmake")
  endif()
endforeach()

overwatch_add_gtest(overwatch_dds_unit_test LABEL unit SOURCES ${_unit_tests}
  ${TEST_DIR}/endpoint_qos_unit.cpp ${TEST_DIR}/type_hash_unit.cpp ${TEST_DIR}/test_support.cpp
  LIBS overwatch_dds_unit_fastdds overwatch_dds_unit_cyclone overwatch_dds_test_glue_fastdds
       overwatch_dds_test_glue_cyclone overwatch_dds spdlog::spdlog fastrtps CycloneDDS::ddsc
       tinyxml2::tinyxml2)
target_compile_definitions(overwatch_dds_unit_test PRIVATE
  OVERWATCH_QOS_SOURCE_DIR="${OVERWATCH_QOS_SOURCE_DIR}")
overwatch_add_gtest(overwatch_dds_test LABEL dds SOURCES ${_dds_tests}
  ${TEST_DIR}/test_support.cpp ${TEST_DIR}/peer_process.cpp ${TEST_DIR}/security_test_support.cpp
  LIBS overwatch_dds_test_glue_fastdds overwatch_dds_test_glue_cyclone overwatch_dds
       spdlog::spdlog fastrtps CycloneDDS::ddsc)
foreach(_t overwatch_dds_unit_test overwatch_dds_test)
  target_compile_definitions(${_t} PRIVATE
    OVERWATCH_DDS_TEST_CONFIG_DIR="${OVERWATCH_CONFIG_SOURCE_DIR}"
    OVERWATCH_DDS_PEER="$<TARGET_FILE:overwatch_dds_peer>"
    OVERWATCH_DDS_KEYSTORE_SH="${CMAKE_CURRENT_SOURCE_DIR}/../../deploy/keystore.sh")
  target_include_directories(${_t} PRIVATE ${TEST_DIR})
endforeach()
add_dependencies(overwatch_dds_test overwatch_dds_peer)

# The vendor-neutral core of overwatch_dds must not include vendor headers.
overwatch_add_check(overwatch_dds_neutral_sources_have_no_vendor_includes LABEL unit
  COMMAND sh -c "! grep -En '#include *[<\"](fastdds|fastrtps|fastcdr|dds/)' src/*.cpp src/*.hpp include -r"
  WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
# Nothing generated next to the sources (the test IDL is generated into the build tree only).
overwatch_add_check(overwatch_dds_nothing_generated_in_the_source_tree LABEL unit
  COMMAND sh -c "! grep -rl 'Generated by overwatch_idl[g]en' src include test"
  WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
