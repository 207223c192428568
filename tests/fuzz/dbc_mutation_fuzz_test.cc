// Mutation fuzzing of the DBC parser from hal/door.dbc and the seeds in tests/fuzz/dbc_seeds
// (the constructs only the tolerant mode reads): fixed seed, bounded iterations. Every outcome
// is either a database or an error naming file:line, every warning names file:line; parsed
// databases are then exercised through the codec.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

#include "activedoor/can/codec.h"
#include "activedoor/can/dbc_parser.h"
#include "fuzz_support.h"

namespace activedoor::can {
namespace {

constexpr int kIterations = 3000;
constexpr std::uint64_t kSeed = 0xAD00'DBC0'0001ull;

const char* const kTokens[] = {"BO_ ",
                               "SG_ ",
                               "CM_ ",
                               "BA_ ",
                               "BA_DEF_ ",
                               "VAL_ ",
                               "BU_: ",
                               "SIG_VALTYPE_ ",
                               " M ",
                               " m1 ",
                               "@0+",
                               "@1-",
                               "|",
                               ":",
                               ";",
                               "\"",
                               "(",
                               ")",
                               "[",
                               "]",
                               ",",
                               "-",
                               "0",
                               "64",
                               "4294967295",
                               "1e308",
                               "-1",
                               "VAL_TABLE_ ",
                               "NS_ :\n",
                               "\n",
                               " ",
                               "\t",
                               "BO_TX_BU_ ",
                               "EV_ ",
                               "99999999999999999999",
                               ".",
                               "1.5E-3"};

std::vector<std::string> SplitLines(const std::string& text) {
  std::vector<std::string> lines;
  std::size_t start = 0;
  while (start <= text.size()) {
    const std::size_t end = text.find('\n', start);
    if (end == std::string::npos) {
      lines.push_back(text.substr(start));
      break;
    }
    lines.push_back(text.substr(start, end - start + 1));
    start = end + 1;
  }
  return lines;
}

std::string Mutate(std::string text, fuzz::Random& random) {
  const int mutations = 1 + static_cast<int>(random.Below(4));
  for (int m = 0; m < mutations; ++m) {
    if (text.empty()) text = "BO_";
    const std::size_t at = random.Below(text.size());
    switch (random.Below(9)) {
      case 0:  // flip a bit
        text[at] = static_cast<char>(text[at] ^ (1 << random.Below(8)));
        break;
      case 1:  // random byte
        text[at] = static_cast<char>(random.Byte());
        break;
      case 2:  // delete a run
        text.erase(at, 1 + random.Below(16));
        break;
      case 3:  // insert a DBC-ish token
        text.insert(at, kTokens[random.Below(std::size(kTokens))]);
        break;
      case 4: {  // duplicate a line
        auto lines = SplitLines(text);
        const std::size_t i = random.Below(lines.size());
        lines.insert(lines.begin() + static_cast<long>(random.Below(lines.size())), lines[i]);
        text.clear();
        for (auto& l : lines) text += l;
        break;
      }
      case 5: {  // delete a line
        auto lines = SplitLines(text);
        lines.erase(lines.begin() + static_cast<long>(random.Below(lines.size())));
        text.clear();
        for (auto& l : lines) text += l;
        break;
      }
      case 6: {  // swap two lines
        auto lines = SplitLines(text);
        std::swap(lines[random.Below(lines.size())], lines[random.Below(lines.size())]);
        text.clear();
        for (auto& l : lines) text += l;
        break;
      }
      case 7:  // truncate
        text.resize(at);
        break;
      case 8: {  // change a digit
        const std::size_t digit = text.find_first_of("0123456789", at);
        if (digit != std::string::npos) text[digit] = static_cast<char>('0' + random.Below(10));
        break;
      }
    }
  }
  return text;
}

int LineCount(const std::string& text) {
  return 1 + static_cast<int>(std::count(text.begin(), text.end(), '\n'));
}

// Pushes a parsed database through the codec with random payloads and values.
void Exercise(const Database& db, fuzz::Random& random) {
  DecodedMessage decoded;
  for (const Message& m : db.messages()) {
    Frame frame;
    frame.id = m.id;
    frame.extended = m.extended;
    frame.fd = m.fd;
    frame.size = m.size;
    for (std::uint8_t i = 0; i < m.size; ++i) frame.data[i] = random.Byte();
    Status s = Decode(m, frame, decoded);
    if (!s) {
      ASSERT_EQ(s.message().rfind(m.name, 0), 0u) << s.message();
      ASSERT_NE(s.message().find(m.file + ":"), std::string::npos) << s.message();
    }
    std::vector<double> values(m.signals.size());
    for (std::size_t i = 0; i < values.size(); ++i) {
      const Signal& sig = m.signals[i];
      values[i] = sig.minimum +
                  (sig.maximum - sig.minimum) * static_cast<double>(random.Below(1001)) / 1000.0;
    }
    Expected<Frame> encoded = Encode(m, values);
    if (encoded) {
      Status back = Decode(m, *encoded, decoded);
      (void)back;  // labels and multiplexor values may legitimately refuse random values
    } else {
      ASSERT_NE(encoded.message().find(m.name), std::string::npos) << encoded.message();
    }
  }
}

std::size_t SignalCount(const Database& db) {
  std::size_t n = 0;
  for (const Message& m : db.messages()) n += m.signals.size();
  return n;
}

TEST(DbcMutationFuzzTest, MutatedDoorDatabaseNeverCrashesAndErrorsNameFileAndLine) {
  const std::string original = fuzz::ReadFile(ACTIVEDOOR_DOOR_DBC);
  ASSERT_FALSE(original.empty());
  fuzz::Random random(kSeed);
  int parsed = 0, refused = 0;
  for (int i = 0; i < kIterations; ++i) {
    const std::string text = Mutate(original, random);
    Expected<Database> db = ParseDbc(text, "door.dbc", {.strict = true});
    if (db) {
      ++parsed;
      for (const std::string& warning : db->warnings()) {
        ASSERT_TRUE(fuzz::NamesFileAndLine(warning, "door.dbc", LineCount(text)));
      }
      Exercise(*db, random);
    } else {
      ++refused;
      ASSERT_TRUE(fuzz::NamesFileAndLine(db.message(), "door.dbc", LineCount(text)))
          << "iteration " << i;
    }
  }
  // Both outcomes must occur, or the mutations are too weak or too strong to mean anything.
  EXPECT_GT(parsed, kIterations / 50);
  EXPECT_GT(refused, kIterations / 2);
  std::printf("dbc mutation fuzz: %d iterations, %d parsed, %d refused\n", kIterations, parsed,
              refused);
}

std::vector<std::string> Seeds() {
  std::vector<std::string> seeds{fuzz::ReadFile(ACTIVEDOOR_DOOR_DBC)};
  std::vector<std::filesystem::path> paths;
  for (const auto& entry : std::filesystem::directory_iterator(ACTIVEDOOR_DBC_SEEDS)) {
    if (entry.path().extension() == ".dbc") paths.push_back(entry.path());
  }
  std::sort(paths.begin(), paths.end());  // directory order is not fixed; the run must be
  for (const auto& path : paths) seeds.push_back(fuzz::ReadFile(path.string()));
  return seeds;
}

// The tolerant mode on the same kind of input: it reads a superset of what strict mode
// reads (a text that loads strictly loads tolerantly, identically and without warnings), its
// warnings name file:line, and what it keeps is safe to push through the codec.
TEST(DbcMutationFuzzTest, TolerantLoadOfMutatedSeedsNeverCrashesAndReadsASuperset) {
  const std::vector<std::string> seeds = Seeds();
  ASSERT_GE(seeds.size(), 5u) << ACTIVEDOOR_DBC_SEEDS;
  fuzz::Random random(kSeed + 2);
  int strict_parsed = 0, tolerant_parsed = 0;
  for (int i = 0; i < kIterations; ++i) {
    const std::string text = Mutate(seeds[random.Below(seeds.size())], random);
    Expected<Database> tolerant = ParseDbc(text, "car.dbc");
    Expected<Database> strict = ParseDbc(text, "car.dbc", {.strict = true});
    if (strict) {
      ++strict_parsed;
      ASSERT_TRUE(tolerant) << "iteration " << i << ": " << tolerant.message();
      ASSERT_TRUE(tolerant->warnings().empty()) << tolerant->warnings().front();
      ASSERT_EQ(tolerant->messages().size(), strict->messages().size());
      ASSERT_EQ(SignalCount(*tolerant), SignalCount(*strict));
    } else {
      ASSERT_TRUE(fuzz::NamesFileAndLine(strict.message(), "car.dbc", LineCount(text)))
          << "iteration " << i;
    }
    if (!tolerant) {
      ASSERT_TRUE(fuzz::NamesFileAndLine(tolerant.message(), "car.dbc", LineCount(text)))
          << "iteration " << i;
      continue;
    }
    ++tolerant_parsed;
    for (const std::string& warning : tolerant->warnings()) {
      ASSERT_TRUE(fuzz::NamesFileAndLine(warning, "car.dbc", LineCount(text))) << "iteration " << i;
    }
    Exercise(*tolerant, random);
  }
  EXPECT_GT(tolerant_parsed, strict_parsed);
  std::printf("dbc tolerant fuzz: %d iterations, %d loaded tolerantly, %d strictly\n", kIterations,
              tolerant_parsed, strict_parsed);
}

TEST(DbcMutationFuzzTest, RandomBytesNeverCrashTheParser) {
  fuzz::Random random(kSeed + 1);
  for (int i = 0; i < 2000; ++i) {
    std::string text(random.Below(256), '\0');
    for (char& c : text) c = static_cast<char>(random.Byte());
    for (const bool strict : {false, true}) {
      Expected<Database> db = ParseDbc(text, "noise.dbc", {.strict = strict});
      if (!db) {
        ASSERT_TRUE(fuzz::NamesFileAndLine(db.message(), "noise.dbc", LineCount(text)));
        continue;
      }
      for (const std::string& warning : db->warnings()) {
        ASSERT_TRUE(fuzz::NamesFileAndLine(warning, "noise.dbc", LineCount(text)));
      }
      Exercise(*db, random);
    }
  }
}

}  // namespace
}  // namespace activedoor::can
