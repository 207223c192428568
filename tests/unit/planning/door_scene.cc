#include "door_scene.h"

#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include <cstdio>
#include <cstdlib>

#include "activedoor/sim/door_geometry.h"
#include "activedoor/sim/scenarios/scenario_loader.h"
#include "activedoor/sim/two_dof_params.h"

namespace activedoor::planning::testing {
namespace {

[[noreturn]] void Fail(const std::string& message) {
  std::fprintf(stderr, "door_scene: %s\n", message.c_str());
  std::abort();
}

collision::Obstacle ToPlanner(const sim::Obstacle& o, std::uint32_t id) {
  collision::Obstacle out;
  out.id = id;
  switch (o.shape) {
    case sim::ObstacleShape::kSphere:
      out.shape = collision::ObstacleShape::kSphere;
      out.position = o.center;
      out.size = Eigen::Vector3d(o.radius, 0.0, 0.0);
      break;
    case sim::ObstacleShape::kBox:
      out.shape = collision::ObstacleShape::kBox;
      out.position = o.center;
      out.orientation = Eigen::Quaterniond(o.rotation);
      out.size = o.size;
      break;
    case sim::ObstacleShape::kCylinder:  // the scenario gives the base centre, vertical axis
      out.shape = collision::ObstacleShape::kCylinder;
      out.position = o.center + Eigen::Vector3d(0.0, 0.0, 0.5 * o.height);
      out.size = Eigen::Vector3d(o.radius, o.radius, o.height);
      break;
  }
  return out;
}

// OMPL's seed before any of its generators exists (static initialisation, before main), so every
// planner's samples repeat from run to run; OMPL's info chatter off.
const bool kSeeded = [] {
  ompl::RNG::setSeed(20240515);
  ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
  return true;
}();

}  // namespace

DoorScene LoadDoorScene(const std::string& scenario_file) {
  auto scenario = sim::LoadScenario(scenario_file, ACTIVEDOOR_SIM_PARAMS_DIR);
  if (!scenario) Fail(scenario.message());
  auto params = sim::LoadTwoDofDoorParams(scenario->door.params_path);
  if (!params) Fail(params.message());
  auto geometry = sim::DoorGeometry::Load(scenario->door.geometry_path);
  if (!geometry) Fail(geometry.message());
  auto links = DoorLinks::Create(*params, *geometry, LinkShape{}, DefaultJointLimits(params->type));
  if (!links) Fail(links.message());
  DoorScene scene;
  scene.links = std::make_shared<const DoorLinks>(std::move(links.value()));
  scene.type = params->type;
  for (std::size_t i = 0; i < scenario->obstacles.size(); ++i) {
    scene.obstacles.push_back(ToPlanner(scenario->obstacles[i], static_cast<std::uint32_t>(i + 1)));
  }
  scene.start = scenario->door.initial_joints;
  if (scenario->commands.empty()) Fail(scenario_file + ": no command with a goal");
  scene.goal = scenario->commands.front().goal;
  return scene;
}

std::vector<collision::Obstacle> PillarsOfSpheres(const std::vector<collision::Obstacle>& spheres,
                                                  int per_sphere) {
  std::vector<collision::Obstacle> out;
  std::uint32_t id = 1;
  for (const collision::Obstacle& s : spheres) {
    for (int k = 0; k < per_sphere; ++k) {
      collision::Obstacle o = s;
      o.id = id++;
      const double f = per_sphere > 1 ? static_cast<double>(k) / (per_sphere - 1) - 0.5 : 0.0;
      o.position.z() += f;
      out.push_back(o);
    }
  }
  return out;
}

const DoorScene& Scenario4() {
  static const DoorScene scene =
      LoadDoorScene(ACTIVEDOOR_SCENARIOS_DIR "/tld_s4_four_spheres.yaml");
  return scene;
}

}  // namespace activedoor::planning::testing
