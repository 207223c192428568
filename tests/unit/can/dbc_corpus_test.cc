// The corpus of vehicle DBC files (tests/data/dbc_corpus, see its README; or the directory
// ACTIVEDOOR_DBC_CORPUS_DIR names, to check a car's own files): each file loads tolerantly
// without a crash, at least 95 % load, and a loaded file holds exactly as many messages and
// signals as it has BO_ and SG_ lines (multiplexed signals and the VECTOR__INDEPENDENT_SIG_MSG
// pseudo-message included). The line counts are made here, from the text, without the parser.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "activedoor/can/codec.h"
#include "activedoor/can/dbc_parser.h"

namespace activedoor::can {
namespace {

namespace fs = std::filesystem;

struct LineCounts {
  std::size_t messages = 0;  // lines whose first word is BO_
  std::size_t signals = 0;   // lines whose first word is SG_
};

// Counts statement lines outside quoted strings (a comment may span lines).
LineCounts CountLines(const std::string& text) {
  LineCounts counts;
  bool in_string = false;
  std::size_t i = 0;
  while (i < text.size()) {
    const std::size_t end = std::min(text.find('\n', i), text.size());
    if (!in_string) {
      std::size_t word = text.find_first_not_of(" \t", i);
      if (word < end) {
        const std::string_view line(text.data() + word, end - word);
        auto starts = [&](std::string_view keyword) {
          return line.size() > keyword.size() && line.substr(0, keyword.size()) == keyword &&
                 (line[keyword.size()] == ' ' || line[keyword.size()] == '\t');
        };
        if (starts("BO_")) ++counts.messages;
        if (starts("SG_")) ++counts.signals;
      }
    }
    for (std::size_t j = i; j < end; ++j) {
      if (text[j] == '\\' && in_string) {
        ++j;
      } else if (text[j] == '"') {
        in_string = !in_string;
      }
    }
    i = end + 1;
  }
  return counts;
}

std::string Read(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// The built-in corpus, unless ACTIVEDOOR_DBC_CORPUS_DIR names another directory.
fs::path CorpusDirectory() {
  const char* external = std::getenv("ACTIVEDOOR_DBC_CORPUS_DIR");
  return external != nullptr && *external != '\0' ? fs::path(external)
                                                  : fs::path(ACTIVEDOOR_DBC_CORPUS);
}

bool IsBuiltInCorpus(const fs::path& directory) {
  return directory == fs::path(ACTIVEDOOR_DBC_CORPUS);
}

std::vector<fs::path> CorpusFiles(const fs::path& directory) {
  std::vector<fs::path> files;
  for (const auto& entry : fs::directory_iterator(directory)) {
    if (entry.path().extension() == ".dbc") files.push_back(entry.path());
  }
  std::sort(files.begin(), files.end());
  return files;
}

TEST(DbcCorpusTest, LineCounterCountsStatementsNotCommentText) {
  const LineCounts counts = CountLines(
      "BO_ 1 A: 8 X\n SG_ S : 0|8@1+ (1,0) [0|0] \"\" X\n\tSG_ T m1 : 8|8@1+ (1,0) [0|0] \"\" X\n"
      "BO_TX_BU_ 1 : X;\nCM_ BO_ 1 \"text\nSG_ not a signal\nBO_ 2 nor a message\";\n");
  EXPECT_EQ(counts.messages, 1u);
  EXPECT_EQ(counts.signals, 2u);
}

TEST(DbcCorpusTest, EveryFileLoadsWithItsMessagesAndSignals) {
  const fs::path directory = CorpusDirectory();
  ASSERT_TRUE(fs::is_directory(directory))
      << directory << " (ACTIVEDOOR_DBC_CORPUS_DIR) is not a directory";
  const std::vector<fs::path> files = CorpusFiles(directory);
  // The built-in corpus covers every construct its README lists; a car's own directory needs
  // only one file.
  ASSERT_GE(files.size(), IsBuiltInCorpus(directory) ? 15u : 1u) << "corpus at " << directory;
  std::size_t loaded = 0, warnings = 0;
  std::mt19937 random(20261221);  // fixed seed: the same payloads every run
  for (const fs::path& path : files) {
    const std::string text = Read(path);
    Expected<Database> db = LoadDbc(path.string());
    if (!db) {
      ADD_FAILURE() << db.message();
      continue;
    }
    ++loaded;
    warnings += db->warnings().size();
    const LineCounts expected = CountLines(text);
    std::size_t signals = 0;
    for (const Message& m : db->messages()) signals += m.signals.size();
    EXPECT_EQ(db->messages().size(), expected.messages) << path;
    EXPECT_EQ(signals, expected.signals) << path;
    for (const std::string& w : db->warnings()) {
      EXPECT_EQ(w.rfind(path.string() + ":", 0), 0u) << w;
    }
    // Whatever the tolerant load kept must be safe to decode: random payloads, no crash.
    DecodedMessage decoded;
    for (const Message& m : db->messages()) {
      if (m.independent_signals) continue;
      for (int k = 0; k < 20; ++k) {
        Frame frame;
        frame.id = m.id;
        frame.extended = m.extended;
        frame.fd = m.fd;
        frame.size = m.size;
        for (std::uint8_t b = 0; b < m.size; ++b)
          frame.data[b] = static_cast<std::uint8_t>(random());
        (void)Decode(m, frame, decoded);
      }
    }
  }
  // The requirement: at least 95 % of a corpus of production-style files loads.
  EXPECT_GE(static_cast<double>(loaded), 0.95 * static_cast<double>(files.size()))
      << loaded << " of " << files.size();
  std::printf("dbc corpus %s: %zu of %zu files loaded, %zu warnings\n", directory.c_str(), loaded,
              files.size(), warnings);
}

}  // namespace
}  // namespace activedoor::can
