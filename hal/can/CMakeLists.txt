# activedoor_can: SocketCAN sockets, an in-process bus, the DBC parser and codec, E2E protection
# and bus timing. A plain library: it uses only the header-only result types of the runtime.
add_library(activedoor_can STATIC
  src/bus_off_policy.cc
  src/can_socket.cc
  src/codec.cc
  src/controller_restart.cc
  src/crc8.cc
  src/crc16.cc
  src/database.cc
  src/dbc_attributes.cc
  src/dbc_parser.cc
  src/dbc_statements.cc
  src/dbc_tokenizer.cc
  src/dbc_validate.cc
  src/e2e_checker.cc
  src/e2e_protector.cc
  src/error_event.cc
  src/frame.cc
  src/frame_timing.cc
  src/generated_codec.cc
  src/id_filter.cc
  src/in_process_bus.cc
  src/socket_can_bus.cc
)
target_include_directories(activedoor_can
  PUBLIC include ${PROJECT_SOURCE_DIR}/components/runtime/include
  PRIVATE src)
target_compile_features(activedoor_can PUBLIC cxx_std_20)
activedoor_warnings(activedoor_can)

# dbc_codegen: the build-time generator of typed codecs from a DBC (cmake/ActiveDoorDbc.cmake).
add_executable(dbc_codegen codegen/dbc_codegen.cc codegen/codec_emitter.cc codegen/codec_model.cc)
target_link_libraries(dbc_codegen PRIVATE activedoor_can)
activedoor_warnings(dbc_codegen)
