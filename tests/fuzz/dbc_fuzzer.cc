// libFuzzer entry point: any bytes as a DBC file, loaded tolerantly and strictly. Errors and
// warnings must name file:line; what loads goes through the decoder. Seeds: hal/door.dbc and
// tests/fuzz/dbc_seeds (e.g. dbc_fuzzer -max_total_time=600 corpus/ hal/ tests/fuzz/dbc_seeds/).
#include <cstdint>
#include <cstdlib>
#include <string>
#include <string_view>

#include "activedoor/can/codec.h"
#include "activedoor/can/dbc_parser.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace activedoor::can;
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  for (const bool strict : {false, true}) {
    Expected<Database> db = ParseDbc(text, "fuzz.dbc", {.strict = strict});
    if (!db) {
      if (db.message().rfind("fuzz.dbc:", 0) != 0) std::abort();
      continue;
    }
    for (const std::string& warning : db->warnings()) {
      if (warning.rfind("fuzz.dbc:", 0) != 0) std::abort();
    }
    DecodedMessage decoded;
    for (const Message& m : db->messages()) {
      Frame frame;
      frame.id = m.id;
      frame.extended = m.extended;
      frame.size = m.size;
      for (std::size_t i = 0; i < m.size && i < size; ++i) frame.data[i] = data[i];
      (void)Decode(m, frame, decoded);
    }
  }
  return 0;
}
