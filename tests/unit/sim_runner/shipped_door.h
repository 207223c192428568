// Shared pieces of the scenario runner's unit tests: the shipped door and its geometry as a
// fixture, and edited copies of shipped files.
#pragma once

#include <gtest/gtest.h>

#include <fstream>
#include <optional>
#include <sstream>
#include <string>

#include "activedoor/sim/door_geometry.h"
#include "activedoor/sim/swing_door_params.h"

namespace activedoor::sim::test {

// swing_door_bmw3_like.yaml and door_geometry_bmw6.yaml, loaded.
class ShippedDoor : public ::testing::Test {
 protected:
  void SetUp() override {
    auto door = LoadSwingDoorParams(ACTIVEDOOR_PARAMS_DIR "/swing_door_bmw3_like.yaml");
    auto geometry = DoorGeometry::Load(ACTIVEDOOR_PARAMS_DIR "/door_geometry_bmw6.yaml");
    ASSERT_TRUE(door) << door.message();
    ASSERT_TRUE(geometry) << geometry.message();
    door_ = *door;
    geometry_.emplace(std::move(*geometry));
  }
  SwingDoorParams door_;
  std::optional<DoorGeometry> geometry_;
};

// A copy of `file` with the first `from` replaced by `to`, written to the test's temporary
// directory as `name`; returns its path. Fails the test when `from` is not in the file.
inline std::string EditedCopy(const std::string& file, const std::string& from,
                              const std::string& to, const std::string& name) {
  std::ifstream in(file);
  std::stringstream text;
  text << in.rdbuf();
  std::string content = text.str();
  const auto at = content.find(from);
  EXPECT_NE(at, std::string::npos) << from << " not in " << file;
  if (at != std::string::npos) content.replace(at, from.size(), to);
  const std::string path = ::testing::TempDir() + "/" + name;
  std::ofstream(path) << content;
  return path;
}

}  // namespace activedoor::sim::test
