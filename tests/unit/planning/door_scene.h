// A planning scene from a scenario file: the door's links, the obstacles in the planner's
// form, and the scenario's start and goal. Shared by the planning tests and benchmark.
#pragma once

#include <Eigen/Core>
#include <memory>
#include <string>
#include <vector>

#include "activedoor/collision/obstacle.h"
#include "activedoor/planning/door_links.h"

namespace activedoor::planning::testing {

struct DoorScene {
  std::shared_ptr<const DoorLinks> links;
  sim::TwoDofDoorType type = sim::TwoDofDoorType::kTwoLink;
  std::vector<collision::Obstacle> obstacles;
  Eigen::Vector2d start = Eigen::Vector2d::Zero();
  Eigen::Vector2d goal = Eigen::Vector2d::Zero();  // of the scenario's first command
};

// Aborts the test program with the loader's message when a file is bad.
DoorScene LoadDoorScene(const std::string& scenario_file);

// Thesis Scenario 4 (tld_s4_four_spheres.yaml), loaded once.
const DoorScene& Scenario4();

// The scene with every sphere replaced by `per_sphere` spheres of the same radius stacked
// along z over +-0.5 m around it (thesis 3.2.3.5: the spheres stand for vertical pillars; the
// C-space barely changes, the obstacle count does).
std::vector<collision::Obstacle> PillarsOfSpheres(const std::vector<collision::Obstacle>& spheres,
                                                  int per_sphere);

}  // namespace activedoor::planning::testing
