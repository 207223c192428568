# Cost of the CAN receive path per frame, E2E check + decode by the signal database, by the
# codecs generated from it and by hand, and of the sender side (encode + protect), generic and
# generated (included by tests/bench/CMakeLists.txt).
add_executable(can_codec_bench ${CMAKE_CURRENT_LIST_DIR}/can_codec_bench.cc)
target_compile_definitions(can_codec_bench PRIVATE ACTIVEDOOR_DOOR_DBC="${PROJECT_SOURCE_DIR}/hal/door.dbc")
target_link_libraries(can_codec_bench PRIVATE activedoor_can activedoor_door_codec)
activedoor_warnings(can_codec_bench)
add_test(NAME can_codec_bench COMMAND can_codec_bench --frames 200000)
set_tests_properties(can_codec_bench PROPERTIES LABELS bench TIMEOUT 120)

# Residual error rate of the E2E profiles (CRC-8 P01 vs CRC-16 P05) under bit flips, bursts
# and random frames; the table is in doc/can-bus-load.md.
add_executable(e2e_residual_bench ${CMAKE_CURRENT_LIST_DIR}/e2e_residual_bench.cc)
target_link_libraries(e2e_residual_bench PRIVATE activedoor_can)
activedoor_warnings(e2e_residual_bench)
add_test(NAME e2e_residual_bench COMMAND e2e_residual_bench --samples 100000)
set_tests_properties(e2e_residual_bench PROPERTIES LABELS bench TIMEOUT 300)
