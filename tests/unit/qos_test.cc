// QoS profiles and the request-versus-offered matching rules.
#include "activedoor/runtime/qos.h"

#include <gtest/gtest.h>

#include <fstream>

namespace activedoor::runtime {
namespace {

using namespace std::chrono_literals;

TEST(Qos, DefaultsMatchThemselves) {
  const QosTable t = QosTable::Defaults();
  for (const char* name : {"control", "command", "state", "diagnostics"}) {
    ASSERT_NE(t.Find(name), nullptr) << name;
    EXPECT_TRUE(IncompatiblePolicies(*t.Find(name), *t.Find(name)).empty()) << name;
  }
}

TEST(Qos, EachIncompatiblePolicyIsNamed) {
  QosProfile writer{"w", Reliability::kBestEffort, Durability::kVolatile, 1, 100ms, 1s};
  QosProfile reader{"r", Reliability::kReliable, Durability::kTransientLocal, 1, 50ms, 500ms};
  auto why = IncompatiblePolicies(writer, reader);
  ASSERT_EQ(why.size(), 4u);
  EXPECT_EQ(why[0].rfind("reliability", 0), 0u);
  EXPECT_EQ(why[1].rfind("durability", 0), 0u);
  EXPECT_EQ(why[2].rfind("deadline", 0), 0u);
  EXPECT_EQ(why[3].rfind("liveliness", 0), 0u);
  // The stronger offer satisfies the weaker request.
  EXPECT_TRUE(IncompatiblePolicies(reader, writer).empty());
}

TEST(Qos, NoDeadlineOfferedIsIncompatibleWithADeadlineRequested) {
  QosProfile writer{"w", Reliability::kReliable, Durability::kVolatile, 1, 0ms, 0ms};
  QosProfile reader = writer;
  reader.deadline = 10ms;
  EXPECT_EQ(IncompatiblePolicies(writer, reader).size(), 1u);
}

std::string WriteFile(const std::string& name, const std::string& text) {
  const std::string path = ::testing::TempDir() + name;
  std::ofstream(path) << text;
  return path;
}

TEST(Qos, LoadReadsProfilesAndKeepsDefaults) {
  auto t = QosTable::Load(WriteFile("qos_ok.yaml",
                                    "profiles:\n  fast_control:\n    reliability: best_effort\n"
                                    "    depth: 1\n    deadline_ms: 2.5\n"));
  ASSERT_TRUE(t) << t.message();
  ASSERT_NE(t->Find("fast_control"), nullptr);
  EXPECT_EQ(t->Find("fast_control")->deadline, 2500us);
  EXPECT_NE(t->Find("control"), nullptr);
}

// The message of loading `text` as the QoS profile file `name` ("" when it loads), with the
// temporary directory cut from the file names.
std::string LoadError(const std::string& name, const std::string& text) {
  auto t = QosTable::Load(WriteFile(name, text));
  if (t) return "";
  std::string m = t.message();
  for (auto at = m.find(::testing::TempDir()); at != std::string::npos;
       at = m.find(::testing::TempDir())) {
    m.erase(at, ::testing::TempDir().size());
  }
  return m;
}

TEST(Qos, LoadErrorsNameFileLineKeyAndValue) {
  EXPECT_EQ(
      LoadError("qos_bad.yaml", "profiles:\n  control:\n    reliability: maybe\n"),
      "qos_bad.yaml:3: profiles.control.reliability: maybe: expected reliable or best_effort");
}

TEST(Qos, UnknownKeyIsNamedWithTheKnownOnes) {
  EXPECT_EQ(LoadError("qos_key.yaml", "profiles:\n  control:\n    colour: red\n"),
            "qos_key.yaml:3: profiles.control.colour: red: unknown key (known: deadline_ms, depth, "
            "durability, liveliness_lease_ms, reliability)");
  EXPECT_EQ(LoadError("qos_top.yaml", "profiles: {}\nprofile:\n  control: {depth: 1}\n"),
            "qos_top.yaml:2: profile: {...}: unknown key (known: profiles)");
}

// yaml-cpp alone keeps one of two equal keys: a profile given twice would silently lose one.
TEST(Qos, DuplicateKeyIsRefusedNamingBothLines) {
  EXPECT_EQ(LoadError("qos_dup.yaml", "profiles:\n  control:\n    depth: 1\n    depth: 2\n"),
            "qos_dup.yaml:4: profiles.control.depth: 2: duplicate key (first at line 3)");
  EXPECT_EQ(LoadError("qos_dup_profile.yaml",
                      "profiles:\n  control: {depth: 1}\n  control: {depth: 2}\n"),
            "qos_dup_profile.yaml:3: profiles.control: {...}: duplicate key (first at line 2)");
}

TEST(Qos, AbsurdValuesAreRefusedWithTheirRange) {
  EXPECT_EQ(LoadError("qos_huge.yaml", "profiles:\n  control:\n    deadline_ms: 1e308\n"),
            "qos_huge.yaml:3: profiles.control.deadline_ms: 1e308: must be in [0, 60000] ms");
  EXPECT_EQ(
      LoadError("qos_nan.yaml", "profiles:\n  control:\n    liveliness_lease_ms: .nan\n"),
      "qos_nan.yaml:3: profiles.control.liveliness_lease_ms: .nan: must be a finite number in "
      "[0, 60000] ms");
  EXPECT_EQ(LoadError("qos_depth.yaml", "profiles:\n  control:\n    depth: -1\n"),
            "qos_depth.yaml:3: profiles.control.depth: -1: expected an integer in [1, 10000]");
}

TEST(Qos, EmptyFileIsRefusedAtLineOne) {
  EXPECT_EQ(LoadError("qos_empty.yaml", ""), "qos_empty.yaml:1: empty file: expected a mapping");
}

TEST(Qos, TopicOverrideWinsOverThePortsClass) {
  QosTable t = QosTable::Defaults();
  t.OverrideTopic("door_mode", "diagnostics");
  EXPECT_EQ(t.Resolve("door_mode", "state")->name, "diagnostics");
  EXPECT_EQ(t.Resolve("other", "state")->name, "state");
  EXPECT_FALSE(t.Resolve("other", "nonexistent"));
}

}  // namespace
}  // namespace activedoor::runtime
