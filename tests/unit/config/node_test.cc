// config::Node: paths, lines and the checked reads, each problem in the one format
// "file:line: key: value: why".
#include "activedoor/config/node.h"

#include <gtest/gtest.h>

#include "activedoor/config/document.h"

namespace activedoor::config {
namespace {

constexpr Quantity kInertia = Quantity::Positive("kg*m^2", 300.0);

Document Parse(const std::string& text) {
  auto doc = Document::Parse(text, "f.yaml");
  EXPECT_TRUE(doc) << doc.message();
  return std::move(*doc);
}

TEST(NodeTest, PathsAreDottedAndNamedEntriesGoByTheirName) {
  const Document doc = Parse("a:\n  b:\n    - {name: post, c: 1}\n    - {c: 2}\n");
  const Node b = doc.root()["a"]["b"];
  EXPECT_EQ(b.path(), "a.b");
  EXPECT_EQ(b.Entry(0)["c"].path(), "a.b.post.c");
  EXPECT_EQ(b.Entry(1)["c"].path(), "a.b[1].c");
  EXPECT_EQ(b.Entry(1)["c"].line(), 4);
}

TEST(NodeTest, AbsentKeyCarriesTheLineOfItsMap) {
  const Document doc = Parse("x: 1\nsim:\n  step: 1\n");
  const Node missing = doc.root()["sim"]["duration"];
  EXPECT_FALSE(missing.present());
  EXPECT_FALSE(missing.Number(kInertia).has_value()) << "absent: nothing, and no problem";
  EXPECT_TRUE(doc.Finish());
  EXPECT_FALSE(missing.Require());
  EXPECT_EQ(doc.Finish().message(), "f.yaml:3: sim.duration: <missing>: required");
}

TEST(NodeTest, NumbersOutsideTheirRangeOrNotFiniteAreRefused) {
  const Document doc = Parse("a: 14.38\nb: 1e308\nc: -1\nd: .nan\ne: -.inf\nf: 1e999\ng: ten\n");
  EXPECT_EQ(doc.root()["a"].Number(kInertia), 14.38);
  for (const char* key : {"b", "c", "d", "e", "f", "g"}) {
    EXPECT_FALSE(doc.root()[key].Number(kInertia).has_value()) << key;
  }
  EXPECT_EQ(doc.Finish().message(),
            "f.yaml:2: b: 1e308: must be in (0, 300] kg*m^2\n"
            "f.yaml:3: c: -1: must be in (0, 300] kg*m^2\n"
            "f.yaml:4: d: .nan: must be a finite number in (0, 300] kg*m^2\n"
            "f.yaml:5: e: -.inf: must be a finite number in (0, 300] kg*m^2\n"
            "f.yaml:6: f: 1e999: must be a finite number in (0, 300] kg*m^2\n"
            "f.yaml:7: g: ten: expected a number");
}

TEST(NodeTest, ListsOfNumbersNameTheBadEntry) {
  const Document doc = Parse("p: [1, 2, .nan]\nq: [1, 2]\n");
  const Quantity m = Quantity::In("m", -10.0, 10.0);
  EXPECT_FALSE(doc.root()["p"].Numbers(m, 3, 3).has_value());
  EXPECT_FALSE(doc.root()["q"].Numbers(m, 3, 3).has_value());
  EXPECT_EQ(doc.Finish().message(),
            "f.yaml:1: p[2]: .nan: must be a finite number in [-10, 10] m\n"
            "f.yaml:2: q: [2 entries]: expected a list of 3 numbers in [-10, 10] m");
}

TEST(NodeTest, UnknownKeysAreNamedWithTheKnownOnesSorted) {
  const Document doc = Parse("depth: 1\ncolour: red\n");
  EXPECT_TRUE(doc.root().ExpectMap({"depth", "deadline_ms"}));
  EXPECT_EQ(doc.Finish().message(),
            "f.yaml:2: colour: red: unknown key (known: deadline_ms, depth)");
}

TEST(NodeTest, IntegersChoicesTextAndFlags) {
  const Document doc = Parse("n: 7\nm: 7.5\nc: lockstep\nd: zenoh\nt: [x]\nf: true\ng: perhaps\n");
  const Node& r = doc.root();
  EXPECT_EQ(r["n"].Integer(0, 232), 7);
  EXPECT_FALSE(r["m"].Integer(0, 232));
  EXPECT_EQ(r["c"].OneOf({"fastdds", "lockstep"}), 1u);
  EXPECT_FALSE(r["d"].OneOf({"fastdds", "lockstep", "cyclone"}));
  EXPECT_FALSE(r["t"].Text());
  EXPECT_EQ(r["f"].Flag(), true);
  EXPECT_FALSE(r["g"].Flag());
  EXPECT_EQ(doc.Finish().message(),
            "f.yaml:2: m: 7.5: expected an integer in [0, 232]\n"
            "f.yaml:4: d: zenoh: expected fastdds, lockstep or cyclone\n"
            "f.yaml:5: t: [1 entries]: expected text\n"
            "f.yaml:7: g: perhaps: expected true or false");
}

TEST(NodeTest, HugeValuesAreShortenedAndKeptOnOneLine) {
  EXPECT_EQ(Shorten(std::string(40, 'a')), std::string(40, 'a'));
  EXPECT_EQ(Shorten(std::string(41, 'a')), std::string(37, 'a') + "...");
  EXPECT_EQ(Shorten("two\nlines"), "two\\nlines");
  const Document doc = Parse("v: " + std::string(10000, '9') + "\n");
  EXPECT_FALSE(doc.root()["v"].Number(kInertia));
  EXPECT_EQ(doc.Finish().message(), "f.yaml:1: v: " + std::string(37, '9') +
                                        "...: must be a finite number in (0, 300] "
                                        "kg*m^2");
}

TEST(QuantityTest, DescribesItsRangeAndUnit) {
  EXPECT_EQ(Quantity::Positive("kg", 150.0).Describe(), "(0, 150] kg");
  EXPECT_EQ(Quantity::In("1", 1.0, 4.0).Describe(), "[1, 4]");
  EXPECT_EQ(Quantity::In("Pa", -1e4, 1e15).Describe(), "[-10000, 1e15] Pa");
  EXPECT_FALSE(Quantity::Positive("kg", 150.0).Contains(0.0));
  EXPECT_TRUE(Quantity::Positive("kg", 150.0).Contains(150.0));
}

}  // namespace
}  // namespace activedoor::config
