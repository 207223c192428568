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

namespace activedoor::tools {
namespace {

// What a reference within the automatic trajectory limits asks of the drive on the nominal
// door: J a_max (14.38 kg m^2, Tab. B.3, at motion_control's 1 rad/s^2), the gravity the law
// compensates (the largest the plant felt in the run), the hinge friction it compensates
// (4 N m, 4.2.1.10) and the detent it leaves to the PD part (at most 14 N m, the largest entry
// of the tables in swing_door_bmw3_like.yaml), plus 10 % of J a_max for the drive's current
// loop lagging the reference's acceleration steps. A reference that brakes and speeds up
// again at every new phi_obs asks for 2 J a_max steps on top, and the PD for the tracking
// error those leave: 40-50 N m.
double TorqueTheLimitsAllow(const ScenarioRun& run) {
  constexpr double kInertia = 14.38;        // [kg m^2]
  constexpr double kMaxAcceleration = 1.0;  // [rad/s^2]
  constexpr double kHingeFriction = 4.0;    // [N m]
  constexpr double kDetent = 14.0;          // [N m]
  double gravity = 0.0;
  for (const sim::TraceSample& s : run.trace.samples) {
    gravity = std::max(gravity, std::abs(s.gravity_torque));
  }
  return 1.1 * kInertia * kMaxAcceleration + gravity + kHingeFriction + kDetent;
}

struct AutoOpenFigures {
  double peak_torque = 0.0;    // [N m] |drive torque| in AUTO_OPEN
  int stop_go = 0;             // dips of the door's speed in AUTO_OPEN
  double worst_excess = -1e9;  // [rad] max of angle - phi_obs published at the time
  double excess_at = 0.0;      // [s]
};

// A stop-go pulse: the door's speed falls by more than 0.02 rad/s (below which the stack
// counts a door at rest) from a maximum and rises by as much again.
AutoOpenFigures Figures(const ScenarioRun& run) {
  constexpr double kDip = 0.02;  // [rad/s]
  const int auto_open = sim::ModeFromName("AUTO_OPEN");
  AutoOpenFigures f;
  bool falling = false;
  double high = -1e9;
  double low = 0.0;
  for (const sim::TraceSample& s : run.trace.samples) {
    if (s.angle - s.phi_obs > f.worst_excess) {
      f.worst_excess = s.angle - s.phi_obs;
      f.excess_at = s.t;
    }
    if (s.mode != auto_open) continue;
    f.peak_torque = std::max(f.peak_torque, std::abs(s.drive_torque));
    if (!falling) {
      high = std::max(high, s.velocity);
      if (s.velocity < high - kDip) {
        falling = true;
        low = s.velocity;
      }
    } else {
      low = std::min(low, s.velocity);
      if (s.velocity > low + kDip) {
        ++f.stop_go;
        falling = false;
        high = s.velocity;
      }
    }
  }
  return f;
}

// An automatic opening behind a person walking away (phi_obs grows every 100 ms) or towards
// the door (it shrinks): the drive torque stays within what the trajectory limits allow, the
// door's speed makes no stop-go pulses (at most two dips: the catch-up's slow-down to the
// person's pace, and the pace changing as the geometry goes), and the door never passes the
// phi_obs of the moment. (The scenarios' within_phi_obs compares with the smallest phi_obs of
// the whole run, which a door following a receding obstacle must pass.)
TEST(MovingObstacle, AutoOpenFollowsWithoutStopGoWithinTheTrajectoryLimits) {
  for (const char* name :
       {"auto_open_behind_receding_person", "auto_open_toward_approaching_person"}) {
    auto run = RunScenario(std::string(ACTIVEDOOR_SCENARIO_DIR) + "/" + name + ".yaml");
    ASSERT_TRUE(run) << run.message();
    const AutoOpenFigures f = Figures(*run);
    const double allowed = TorqueTheLimitsAllow(*run);
    std::printf(
        "%s: peak drive torque %.1f N m (allowed %.1f), stop-go pulses %d, angle - phi_obs "
        "at most %.4f rad\n",
        name, f.peak_torque, allowed, f.stop_go, f.worst_excess);
    EXPECT_LE(f.peak_torque, allowed) << name;
    EXPECT_LE(f.stop_go, 2) << name;
    EXPECT_LE(f.worst_excess, 0.0) << name << " at t = " << f.excess_at << " s";
  }
}

}  // namespace
}  // namespace activedoor::tools
