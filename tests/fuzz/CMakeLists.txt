# Fuzzing of the DBC parser and the frame decoder.
#
# can_fuzz_tests: deterministic mutation fuzzing (fixed seed, bounded iterations) that runs
# in every ctest run with the unit label: no crash, every parse error names file:line, every
# decode error names the message and where it is defined.
#
# With Clang, also libFuzzer entry points for open-ended runs, e.g.
#   build/tests/fuzz/dbc_fuzzer -max_total_time=600 corpus/ hal/ tests/fuzz/dbc_seeds/
add_executable(can_fuzz_tests
  dbc_mutation_fuzz_test.cc
  frame_decode_fuzz_test.cc
)
target_compile_definitions(can_fuzz_tests PRIVATE
  ACTIVEDOOR_DOOR_DBC="${PROJECT_SOURCE_DIR}/hal/door.dbc"
  ACTIVEDOOR_DBC_SEEDS="${PROJECT_SOURCE_DIR}/tests/fuzz/dbc_seeds")
target_link_libraries(can_fuzz_tests PRIVATE activedoor_can GTest::gtest_main)
activedoor_warnings(can_fuzz_tests)
gtest_discover_tests(can_fuzz_tests PROPERTIES LABELS unit)

if(CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  # The library again, instrumented for coverage, so libFuzzer is guided by the parser's and
  # the codec's branches and not only by the entry point's.
  get_target_property(can_sources activedoor_can SOURCES)
  get_target_property(can_dir activedoor_can SOURCE_DIR)
  list(TRANSFORM can_sources PREPEND ${can_dir}/)
  add_library(activedoor_can_fuzzing STATIC ${can_sources})
  target_include_directories(activedoor_can_fuzzing
    PUBLIC $<TARGET_PROPERTY:activedoor_can,INTERFACE_INCLUDE_DIRECTORIES>
    PRIVATE ${can_dir}/src)
  target_compile_options(activedoor_can_fuzzing PUBLIC -fsanitize=fuzzer-no-link,address,undefined)
  foreach(fuzzer dbc_fuzzer frame_fuzzer)
    add_executable(${fuzzer} ${fuzzer}.cc)
    target_compile_definitions(${fuzzer} PRIVATE ACTIVEDOOR_DOOR_DBC="${PROJECT_SOURCE_DIR}/hal/door.dbc")
    target_compile_options(${fuzzer} PRIVATE -fsanitize=fuzzer,address,undefined)
    target_link_options(${fuzzer} PRIVATE -fsanitize=fuzzer,address,undefined)
    target_link_libraries(${fuzzer} PRIVATE activedoor_can_fuzzing)
    activedoor_warnings(${fuzzer})
  endforeach()
endif()
