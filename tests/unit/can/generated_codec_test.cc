// The codecs generated from hal/door.dbc (activedoor/can/door_codec.h), and from a DBC of the
// layouts door.dbc does not use (tests/data/codegen_layouts.dbc), against the generic codec of
// the signal database (codec.h), for every message: the same frame bits for the same values,
// the same values bit for bit from the same frame, and the same frames rejected.
// Any slip of the generator in a start bit, a chunk shift, the byte order, the sign
// extension, a factor or an offset changes either the packed bytes or a decoded value.
#include "activedoor/can/generated_codec.h"

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "activedoor/can/codec.h"
#include "activedoor/can/codegen_layouts_codec_testing.h"
#include "activedoor/can/dbc_parser.h"
#include "activedoor/can/door_codec_testing.h"
#include "test_support.h"

namespace activedoor::can {
namespace {

using MessageCodec = GeneratedMessage;

const Database& LayoutsDatabase() {
  static const Database database = [] {
    Expected<Database> loaded = LoadDbc(ACTIVEDOOR_CODEGEN_LAYOUTS_DBC, {.strict = true});
    if (!loaded) ADD_FAILURE() << loaded.message();
    return loaded ? std::move(loaded.value()) : Database();
  }();
  return database;
}

// A database and the codecs generated from it.
struct Generated {
  const char* file;
  const Database& (*database)();
  std::span<const MessageCodec> (*messages)();
};
const Generated kGenerated[] = {
    {"hal/door.dbc", &testing::DoorDatabase, &door::testing::Messages},
    {"tests/data/codegen_layouts.dbc", &LayoutsDatabase, &codegen_layouts::testing::Messages},
};

// Random values on the raw grid of each signal and inside its DBC range, built the way the
// decoder computes a physical value (raw * factor + offset), labelled signals from their
// labels, and a multiplexor from the values that select signals.
std::vector<double> RandomValues(const Message& message, std::mt19937_64& rng) {
  std::vector<double> values(message.signals.size());
  for (std::size_t i = 0; i < values.size(); ++i) {
    const Signal& s = message.signals[i];
    if (s.value_type != ValueType::kInteger) {
      // Floats: inside the range and, for float32, a float (so both codecs see the same one).
      const double limit = s.value_type == ValueType::kFloat32 ? 1e38 : 1e300;
      std::uniform_real_distribution<double> u(std::max(s.minimum, -limit),
                                               std::min(s.maximum, limit));
      values[i] = u(rng);
      if (s.value_type == ValueType::kFloat32) {
        values[i] = static_cast<double>(static_cast<float>(values[i]));
      }
      continue;
    }
    if (!s.value_labels.empty()) {
      std::uniform_int_distribution<std::size_t> pick(0, s.value_labels.size() - 1);
      values[i] = static_cast<double>(s.value_labels[pick(rng)].raw) * s.factor + s.offset;
      continue;
    }
    // Raw values whose physical value lies in [minimum, maximum] (below 2^62, so that a 64-bit
    // raw value stays exact on its way through a double).
    const double a = (s.minimum - s.offset) / s.factor, b = (s.maximum - s.offset) / s.factor;
    const double bound = std::ldexp(1.0, 62);
    const auto lo = static_cast<std::int64_t>(std::max(std::ceil(std::min(a, b)), -bound));
    const auto hi = static_cast<std::int64_t>(std::min(std::floor(std::max(a, b)), bound));
    std::uniform_int_distribution<std::int64_t> raw(lo, hi);
    values[i] = static_cast<double>(raw(rng)) * s.factor + s.offset;
  }
  return values;
}

std::uint64_t Bits(double v) { return std::bit_cast<std::uint64_t>(v); }

// Both decoders on one frame: same verdict, and if accepted the same values bit for bit.
void ExpectSameDecode(const Message& message, const MessageCodec& codec, const Frame& frame,
                      const std::string& what) {
  DecodedMessage generic;
  const Status expected = Decode(message, frame, generic);
  std::vector<double> values(message.signals.size());
  std::vector<std::uint8_t> present(message.signals.size());
  const CodecResult got = codec.unpack(frame, values, present);
  ASSERT_EQ(expected.ok(), static_cast<bool>(got))
      << message.name << " " << what << ": generic says '" << expected.message()
      << "', generated status " << static_cast<int>(got.status) << " signal " << got.signal;
  if (!got) {
    // The generated codec names the signal the generic one complains about.
    if (got.signal >= 0) {
      const std::string& name = message.signals[static_cast<std::size_t>(got.signal)].name;
      EXPECT_NE(expected.message().find(name), std::string::npos)
          << what << ": " << expected.message() << " vs signal " << name;
    }
    EXPECT_EQ(DescribeUnpackError(message, frame, got).message, expected.message());
    return;
  }
  for (std::size_t i = 0; i < values.size(); ++i) {
    EXPECT_EQ(present[i], generic.present[i]) << message.signals[i].name << " " << what;
    EXPECT_EQ(Bits(values[i]), Bits(generic.values[i]))
        << message.name << "." << message.signals[i].name << " " << what << ": generated "
        << values[i] << ", generic " << generic.values[i];
  }
}

// Every generated message codec with its message in the database it was generated from.
template <class Body>
void ForEachMessage(Body&& body) {
  for (const Generated& generated : kGenerated) {
    for (const MessageCodec& codec : generated.messages()) {
      const Message* message = generated.database().FindMessage(codec.name);
      ASSERT_NE(message, nullptr) << generated.file << ": " << codec.name;
      SCOPED_TRACE(std::string(generated.file) + ": " + codec.name);
      body(*message, codec);
    }
  }
}

TEST(GeneratedCodec, CoversEveryMessageOfTheDatabaseWithItsExactLayout) {
  for (const Generated& generated : kGenerated) {
    std::size_t on_bus = 0;
    for (const Message& m : generated.database().messages()) {
      on_bus += m.independent_signals ? 0 : 1;
    }
    EXPECT_EQ(generated.messages().size(), on_bus) << generated.file;
  }
  ForEachMessage([](const Message& message, const MessageCodec& codec) {
    EXPECT_TRUE(CheckLayout(message, codec.layout())) << codec.name;
  });
}

TEST(GeneratedCodec, PacksRandomInRangeValuesToTheSameBitsAsEncode) {
  std::mt19937_64 rng(20261221);
  ForEachMessage([&](const Message& message, const MessageCodec& codec) {
    for (int n = 0; n < 2000; ++n) {
      const std::vector<double> values = RandomValues(message, rng);
      Expected<Frame> expected = Encode(message, values);
      ASSERT_TRUE(expected) << expected.message();
      Frame got;
      const CodecResult packed = codec.pack(values, got);
      ASSERT_TRUE(packed) << codec.name << ": status " << static_cast<int>(packed.status)
                          << " signal " << packed.signal << " value " << packed.value;
      ASSERT_TRUE(SameFrame(got, *expected)) << codec.name << " sample " << n;
      EXPECT_EQ(got.bitrate_switch, expected->bitrate_switch);
      EXPECT_EQ(got.data, expected->data) << "bytes beyond the payload must stay zero";
      ExpectSameDecode(message, codec, *expected, "sample " + std::to_string(n));
    }
  });
}

TEST(GeneratedCodec, DecodesAndRejectsRandomPayloadsExactlyLikeDecode) {
  // Random bytes reach the range, label and multiplexor checks of every signal (a random
  // 16-bit hinge angle is out of range two times in three); frames that differ from a valid
  // one in a single byte test the accepted side.
  std::mt19937_64 rng(7);
  std::uniform_int_distribution<int> byte(0, 255);
  ForEachMessage([&](const Message& message, const MessageCodec& codec) {
    int accepted = 0;
    for (int n = 0; n < 4000; ++n) {
      Frame frame = *Encode(message, RandomValues(message, rng));
      if (n % 2 == 0) {
        for (std::size_t k = 0; k < frame.size; ++k)
          frame.data[k] = static_cast<std::uint8_t>(byte(rng));
      } else {
        frame.data[static_cast<std::size_t>(byte(rng)) % frame.size] =
            static_cast<std::uint8_t>(byte(rng));
      }
      DecodedMessage generic;
      accepted += Decode(message, frame, generic) ? 1 : 0;
      ExpectSameDecode(message, codec, frame, "payload " + std::to_string(n));
    }
    EXPECT_GT(accepted, 0) << codec.name;
  });
}

TEST(GeneratedCodec, RejectsEveryWrongLengthIdAndFormatLikeDecode) {
  std::mt19937_64 rng(11);
  ForEachMessage([&](const Message& message, const MessageCodec& codec) {
    const Frame good = *Encode(message, RandomValues(message, rng));
    for (int size = 0; size <= kMaxFdSize; ++size) {
      if (size == message.size) continue;
      Frame frame = good;
      frame.size = static_cast<std::uint8_t>(size);
      ExpectSameDecode(message, codec, frame, "size " + std::to_string(size));
      std::vector<double> v(message.signals.size());
      std::vector<std::uint8_t> p(message.signals.size());
      EXPECT_EQ(codec.unpack(frame, v, p).status, CodecStatus::kWrongSize);
    }
    Frame other_id = good;
    other_id.id ^= 1;
    ExpectSameDecode(message, codec, other_id, "other id");
    Frame extended = good;
    extended.extended = !extended.extended;
    ExpectSameDecode(message, codec, extended, "extended id");
    Frame format = good;
    format.fd = !format.fd;
    ExpectSameDecode(message, codec, format, "other format");
  });
}

TEST(GeneratedCodec, RejectsValuesOutsideTheRangeLikeEncode) {
  std::mt19937_64 rng(3);
  ForEachMessage([&](const Message& message, const MessageCodec& codec) {
    for (std::size_t i = 0; i < message.signals.size(); ++i) {
      const Signal& s = message.signals[i];
      const double span = s.maximum - s.minimum;
      for (double bad :
           {s.maximum + std::max(span, 1.0), s.minimum - std::max(span, 1.0), std::nan("")}) {
        std::vector<double> values = RandomValues(message, rng);
        values[i] = bad;
        if (s.mux_role == MuxRole::kMultiplexed) {  // select the signal, or both ignore it
          values[*message.multiplexor] = static_cast<double>(s.mux_value);
        }
        Expected<Frame> expected = Encode(message, values);
        Frame got;
        const CodecResult packed = codec.pack(values, got);
        ASSERT_EQ(static_cast<bool>(packed), expected.ok())
            << s.name << " = " << bad << ": " << (expected ? "" : expected.message());
        if (!packed) {
          EXPECT_EQ(packed.signal, static_cast<int>(i)) << s.name;
          EXPECT_EQ(DescribePackError(message, packed).message, expected.message()) << s.name;
        } else {
          EXPECT_TRUE(SameFrame(got, *expected)) << s.name;
        }
      }
    }
  });
}

}  // namespace
}  // namespace activedoor::can
