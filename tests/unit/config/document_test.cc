// config::Document: the checks every configuration file passes before any reader looks at it.
#include "activedoor/config/document.h"

#include <gtest/gtest.h>

#include <fstream>

namespace activedoor::config {
namespace {

std::string Error(const std::string& text) {
  auto doc = Document::Parse(text, "f.yaml");
  return doc ? "" : doc.message();
}

TEST(DocumentTest, AMappingLoads) {
  auto doc = Document::Parse("a: 1\nb: {c: [1, 2]}\n", "f.yaml");
  ASSERT_TRUE(doc) << doc.message();
  EXPECT_EQ(doc->root()["b"]["c"].size(), 2u);
  EXPECT_TRUE(doc->Finish());
}

TEST(DocumentTest, EmptyOrCommentOnlyFileIsRefusedAtLineOne) {
  EXPECT_EQ(Error(""), "f.yaml:1: empty file: expected a mapping");
  EXPECT_EQ(Error("\n# a comment\n\n"), "f.yaml:1: empty file: expected a mapping");
}

TEST(DocumentTest, TopLevelOtherThanAMappingIsRefused) {
  EXPECT_EQ(Error("- a\n- b\n"), "f.yaml:1: top level: [2 entries]: expected a mapping");
  EXPECT_EQ(Error("just text\n"), "f.yaml:1: top level: just text: expected a mapping");
}

TEST(DocumentTest, InvalidYamlNamesItsLine) {
  EXPECT_EQ(Error("a: 1\nb: [1, 2\n"), "f.yaml:3: invalid YAML: end of sequence flow not found");
}

// yaml-cpp keeps both entries of a duplicated key in the tree but a look-up finds only the
// first: without this check the second value would be dropped without a word.
TEST(DocumentTest, DuplicateKeysAreRefusedAtAnyDepthNamingBothLines) {
  EXPECT_EQ(Error("a: 1\nb: 2\na: 3\n"), "f.yaml:3: a: 3: duplicate key (first at line 1)");
  EXPECT_EQ(Error("a:\n  b:\n    - {c: 1}\n    - {c: 2, d: 3,\n       c: 4}\n"),
            "f.yaml:5: a.b[1].c: 4: duplicate key (first at line 4)");
  EXPECT_EQ(Error("list:\n  - name: post\n    r: 1\n    r: 2\n"),
            "f.yaml:4: list.post.r: 2: duplicate key (first at line 3)");
  // Every duplicate at once, not only the first.
  EXPECT_EQ(Error("a: 1\na: 2\nb: {x: 1, x: 2}\n"),
            "f.yaml:2: a: 2: duplicate key (first at line 1)\n"
            "f.yaml:3: b.x: 2: duplicate key (first at line 3)");
}

TEST(DocumentTest, KeyThatIsNotPlainTextIsRefused) {
  EXPECT_EQ(Error("? [x, y]\n: 1\n"), "f.yaml:1: [2 entries]: 1: a key must be plain text");
}

TEST(DocumentTest, FileThatDoesNotOpenIsNamed) {
  auto doc = Document::Load("/nonexistent/f.yaml", "scenario file");
  ASSERT_FALSE(doc);
  EXPECT_EQ(doc.message(), "/nonexistent/f.yaml: cannot open scenario file");
}

TEST(DocumentTest, LoadReadsAFile) {
  const std::string path = ::testing::TempDir() + "document_test.yaml";
  std::ofstream(path) << "a: 1\na: 2\n";
  auto doc = Document::Load(path, "file");
  ASSERT_FALSE(doc);
  EXPECT_EQ(doc.message(), path + ":2: a: 2: duplicate key (first at line 1)");
}

}  // namespace
}  // namespace activedoor::config
