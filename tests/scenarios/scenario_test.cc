// The scenario tests of the 1-DOF door (see the YAML files beside this one for what each
// shows): each runs in lock-step through the whole stack and fails with the expectation that
// did not hold and the value the run measured.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include "activedoor/sim/scenarios/scenario_loader.h"
#include "all_components.h"
#include "sim_run.h"

namespace activedoor::tools {
namespace {

// The scenario tests here and the shipped swing-door scenes of sim/scenarios (the two-DOF
// doors are not simulated by this stack yet).
std::vector<std::string> ScenarioFiles() {
  std::vector<std::string> files;
  for (const char* dir : {ACTIVEDOOR_SCENARIO_DIR, ACTIVEDOOR_SHIPPED_SCENARIO_DIR}) {
    for (const auto& entry : std::filesystem::directory_iterator(dir)) {
      if (entry.path().extension() != ".yaml") continue;
      auto scenario = sim::LoadScenario(entry.path().string(), ACTIVEDOOR_PARAMS_DIR);
      if (scenario && scenario->door.kind == sim::DoorKind::kSwing) {
        files.push_back(entry.path().string());
      }
    }
  }
  std::sort(files.begin(), files.end());
  return files;
}

std::string Stem(const std::string& file) { return std::filesystem::path(file).stem().string(); }

runtime::Expected<ScenarioRun> RunScenario(const std::string& file) {
  runtime::ComponentRegistry registry;
  RegisterAllComponents(registry);
  LockstepRunOptions options;
  options.scenario = file;
  options.run_dir = std::string(ACTIVEDOOR_SCENARIO_RUNS) + "/" + Stem(file);
  options.record_topics = false;
  return RunScenarioLockstep(options, registry);
}

class Scenario : public ::testing::TestWithParam<std::string> {};

TEST_P(Scenario, EveryExpectationHolds) {
  auto run = RunScenario(GetParam());
  ASSERT_TRUE(run) << run.message();
  ASSERT_FALSE(run->results.empty()) << "a scenario test must expect something";
  for (const sim::ExpectationResult& r : run->results) {
    EXPECT_TRUE(r.passed) << r.expectation << ": " << r.measured;
  }
}

INSTANTIATE_TEST_SUITE_P(OneDofDoor, Scenario, ::testing::ValuesIn(ScenarioFiles()),
                         [](const auto& info) { return Stem(info.param); });

// Mean |x(t) - x'(t)| over the run, the two runs sampled at the same times.
double MeanDifference(const ScenarioRun& a, const ScenarioRun& b, double sim::TraceSample::*field) {
  const std::size_t n = std::min(a.trace.samples.size(), b.trace.samples.size());
  double sum = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    sum += std::abs(a.trace.samples[i].*field - b.trace.samples[i].*field);
  }
  return n > 0 ? sum / static_cast<double>(n) : 0.0;
}

double MeanAbsTorque(const ScenarioRun& a) {
  double sum = 0.0;
  for (const sim::TraceSample& s : a.trace.samples) sum += std::abs(s.user_torque);
  return a.trace.samples.empty() ? 0.0 : sum / static_cast<double>(a.trace.samples.size());
}

// With the gravity feed-forward the hand needs the same torque to open the door on a level
// car and on one rolled by 5 deg. Uncompensated, 5 deg of roll tilt the hinge so gravity adds
// m g l_CG sin(5 deg) sin(phi) ~ 26 * 9.81 * 0.65 * 0.087 * sin(phi) ~ 14 N m sin(phi); what
// remains with the feed-forward is the mismatch between the nominal model and the plant
// (hinge axis, detent, packing are not modelled) — 2 N m mean is well below the 14 N m.
TEST(GravityFeedForward, UserTorqueIsTheSameOnALevelAndAnInclinedCar) {
  constexpr double kTolerance = 2.0;  // [N m] mean over the run
  auto level = RunScenario(ACTIVEDOOR_SCENARIO_DIR "/gravity_ff_roll_0deg.yaml");
  auto inclined = RunScenario(ACTIVEDOOR_SCENARIO_DIR "/gravity_ff_roll_5deg.yaml");
  ASSERT_TRUE(level) << level.message();
  ASSERT_TRUE(inclined) << inclined.message();
  ASSERT_GT(MeanAbsTorque(*level), 1.0) << "the hand must actually work the door";
  // The roll did change the gravity torque on the door (measured ~11 N m mean) ...
  EXPECT_GT(MeanDifference(*level, *inclined, &sim::TraceSample::gravity_torque), 3 * kTolerance);
  // ... and the hand does not feel it (measured ~1.1 N m).
  EXPECT_LT(MeanDifference(*level, *inclined, &sim::TraceSample::user_torque), kTolerance);
}

}  // namespace
}  // namespace activedoor::tools

namespace activedoor::tools {
namespace {

double PeakSpeed(const ScenarioRun& run) {
  double peak = 0.0;
  for (const sim::TraceSample& s : run.trace.samples) peak = std::max(peak, std::abs(s.velocity));
  return peak;
}

// The user profile goes to impedance control at run time (scenario `profile:` -> user_command).
// The same push hands the same work to a door rendered with relative mass 0.6 or 1.4, so its
// speed goes as 1/sqrt(m_rel): ideally 1.53 times faster when light. The hand's finite
// stiffness and force bandwidth spread the push over the motion and the real inertia is only
// partly compensated, so less is seen (measured 1.26); 1.15 is well clear of "no effect".
TEST(UserProfile, SelectedAtRunTimeTheLightDoorSwingsFasterThanTheHeavyOne) {
  auto light = RunScenario(ACTIVEDOOR_SCENARIO_DIR "/profile_light_swing.yaml");
  auto heavy = RunScenario(ACTIVEDOOR_SCENARIO_DIR "/profile_heavy_swing.yaml");
  ASSERT_TRUE(light) << light.message();
  ASSERT_TRUE(heavy) << heavy.message();
  EXPECT_GT(PeakSpeed(*light), 1.15 * PeakSpeed(*heavy))
      << "light " << PeakSpeed(*light) << " rad/s, heavy " << PeakSpeed(*heavy) << " rad/s";
}

}  // namespace
}  // namespace activedoor::tools
