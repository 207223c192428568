// Every YAML file the product ships loads with its reader, under every check of the
// configuration layer (no duplicate key, no unknown key, every number in its physical range):
// deployments (with each component's parameters checked against its schema), QoS profiles,
// scenarios, and plant parameter sets.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "activedoor/runtime/qos.h"
#include "activedoor/sim/door_geometry.h"
#include "activedoor/sim/scenarios/scenario_loader.h"
#include "activedoor/sim/semi_active_damper.h"
#include "activedoor/sim/spindle_params.h"
#include "activedoor/sim/swing_door_params.h"
#include "activedoor/sim/two_dof_params.h"
#include "all_components.h"
#include "deployment.h"

namespace activedoor {
namespace {

const std::filesystem::path kSource = ACTIVEDOOR_SOURCE_DIR;

std::vector<std::string> YamlFiles(const std::string& dir) {
  std::vector<std::string> files;
  for (const auto& entry : std::filesystem::directory_iterator(kSource / dir)) {
    if (entry.path().extension() == ".yaml") files.push_back(entry.path().string());
  }
  std::sort(files.begin(), files.end());
  return files;
}

bool IsQosFile(const std::string& file) {
  return std::filesystem::path(file).filename().string().rfind("qos", 0) == 0;
}

runtime::Status LoadDeploymentAndParameters(const std::string& file,
                                            const runtime::ComponentRegistry& registry) {
  auto d = tools::LoadDeployment(file, registry);
  if (!d) return d.status();
  for (const tools::ComponentConfig& c : d->components) {
    runtime::ComponentContext context;
    context.name = c.name;
    auto component = registry.Find(c.type)->create(context);
    if (runtime::Status s = tools::CheckParameters(c, *component); !s) return s;
  }
  return {};
}

TEST(ShippedFiles, EveryDeploymentAndQosProfileFileLoads) {
  runtime::ComponentRegistry registry;
  tools::RegisterAllComponents(registry);
  int deployments = 0;
  int qos = 0;
  for (const char* dir : {"deployment", "deployment/hil"}) {
    for (const std::string& file : YamlFiles(dir)) {
      if (IsQosFile(file)) {
        auto table = runtime::QosTable::Load(file);
        EXPECT_TRUE(table) << table.message();
        ++qos;
      } else {
        const runtime::Status s = LoadDeploymentAndParameters(file, registry);
        EXPECT_TRUE(s) << s.message();
        ++deployments;
      }
    }
  }
  EXPECT_GE(deployments, 10);
  EXPECT_GE(qos, 2);
}

TEST(ShippedFiles, EveryScenarioLoads) {
  const std::string params = (kSource / "sim/params").string();
  int count = 0;
  for (const char* dir : {"sim/scenarios", "tests/scenarios"}) {
    for (const std::string& file : YamlFiles(dir)) {
      auto s = sim::LoadScenario(file, params);
      EXPECT_TRUE(s) << s.message();
      ++count;
    }
  }
  EXPECT_GE(count, 30);
}

// Parameter sets name their model in `schema`; each goes to that model's loader.
runtime::Status LoadParameterFile(const std::string& file) {
  std::ifstream in(file);
  std::stringstream text;
  text << in.rdbuf();
  const std::string content = text.str();
  const auto has = [&](const char* schema) {
    return content.find(std::string("schema: ") + schema + "\n") != std::string::npos;
  };
  if (has("activedoor.sim.swing_door/1")) return sim::LoadSwingDoorParams(file).status();
  if (has("activedoor.sim.two_dof_door/1")) return sim::LoadTwoDofDoorParams(file).status();
  if (has("activedoor.sim.spindle/1")) return sim::LoadSpindleParams(file).status();
  if (has("activedoor.sim.semi_active_damper/1")) {
    return sim::LoadSemiActiveDamperParams(file).status();
  }
  if (has("activedoor.sim.door_geometry/1")) return sim::DoorGeometry::Load(file).status();
  return runtime::Error{file + ": no loader for its schema"};
}

TEST(ShippedFiles, EveryPlantParameterSetLoads) {
  int count = 0;
  for (const std::string& file : YamlFiles("sim/params")) {
    const runtime::Status s = LoadParameterFile(file);
    EXPECT_TRUE(s) << s.message();
    ++count;
  }
  EXPECT_GE(count, 9);
}

}  // namespace
}  // namespace activedoor
