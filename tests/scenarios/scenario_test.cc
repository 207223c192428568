// The scenario tests of the 1-DOF door (see the YAML files beside this one for what each
// shows): each runs in lock-step through the whole stack and fails with the expectation that
// did not hold and the value the run measured.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "activedoor/sim/scenarios/scenario_loader.h"
#include "all_components.h"
#include "sim_run.h"

namespace activedoor::tools {
namespace {

// The scenes of `dirs` this stack runs: every *.yaml but those that load and name a door type
// other than the swing door (two-DOF doors are not simulated by this stack yet). A file that
// does not load stays in: its run fails with the loader's message instead of vanishing.
std::vector<std::string> ScenarioFiles(const std::vector<std::string>& dirs) {
  std::vector<std::string> files;
  for (const std::string& dir : dirs) {
    for (const auto& entry : std::filesystem::directory_iterator(dir)) {
      if (entry.path().extension() != ".yaml") continue;
      auto scenario = sim::LoadScenario(entry.path().string(), ACTIVEDOOR_PARAMS_DIR);
      if (scenario && scenario->door.kind != sim::DoorKind::kSwing) continue;
      files.push_back(entry.path().string());
    }
  }
  std::sort(files.begin(), files.end());
  return files;
}

// The scenario tests here and the shipped scenes of sim/scenarios.
std::vector<std::string> ScenarioFiles() {
  return ScenarioFiles({ACTIVEDOOR_SCENARIO_DIR, ACTIVEDOOR_SHIPPED_SCENARIO_DIR});
}

std::string Stem(const std::string& file) { return std::filesystem::path(file).stem().string(); }

// `ground_truth`: the world adds the true obstacles to obstacle_set, which then supersede the
// ultrasonic echoes (activedoor sim --ground-truth-obstacles) — for tests about something else
// than sensing.
runtime::Expected<ScenarioRun> RunScenario(const std::string& file, bool ground_truth = false) {
  runtime::ComponentRegistry registry;
  RegisterAllComponents(registry);
  LockstepRunOptions options;
  options.scenario = file;
  options.run_dir = std::string(ACTIVEDOOR_SCENARIO_RUNS) + "/" + Stem(file) +
                    (ground_truth ? "-ground-truth" : "");
  options.record_topics = false;
  if (ground_truth) options.parameters.emplace_back("world.ground_truth_obstacles", "true");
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
                         [](const auto& scene) { return Stem(scene.param); });

// A broken file is run (and fails with the loader's message); only a scene that loads and
// names a two-DOF door is left out.
TEST(ScenarioFilesTest, ABrokenFileIsRunOnlyALoadedTwoDofSceneIsLeftOut) {
  const std::filesystem::path dir =
      std::filesystem::path(ACTIVEDOOR_SCENARIO_RUNS) / "selection-probe";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const auto copy = [&](const char* from, const char* name) {
    std::filesystem::copy_file(from, dir / name);
    return (dir / name).string();
  };
  const std::string swing = copy(ACTIVEDOOR_SHIPPED_SCENARIO_DIR "/d2_1_wall.yaml", "a.yaml");
  copy(ACTIVEDOOR_SHIPPED_SCENARIO_DIR "/tld_s4_four_spheres.yaml", "b.yaml");
  const std::string broken = (dir / "c.yaml").string();
  std::ofstream(broken) << "schema: activedoor.scenario/1\nname: c\n"
                           "door: {type: swing, params: swing_door_bmw3_like.yaml}\n"
                           "simulation: {duration: 1.0}\nexpect:\n  - {kind: max_sped}\n";
  EXPECT_EQ(ScenarioFiles({dir.string()}), (std::vector<std::string>{swing, broken}));
  auto run = RunScenario(broken);
  ASSERT_FALSE(run);
  EXPECT_NE(run.message().find("expect[0].kind: max_sped"), std::string::npos) << run.message();
}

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
// On ground truth: both scenes swing towards a post, and on the ultrasonic echoes (a range each,
// placed on the sensor's axis) the post looks near from the closed door, so the door stop
// brakes both swings early and caps the light door's speed — which says nothing about the
// profile. Each scene's own expectations hold on sensing (Scenario.EveryExpectationHolds).
TEST(UserProfile, SelectedAtRunTimeTheLightDoorSwingsFasterThanTheHeavyOne) {
  auto light = RunScenario(ACTIVEDOOR_SCENARIO_DIR "/profile_light_swing.yaml", true);
  auto heavy = RunScenario(ACTIVEDOOR_SCENARIO_DIR "/profile_heavy_swing.yaml", true);
  ASSERT_TRUE(light) << light.message();
  ASSERT_TRUE(heavy) << heavy.message();
  EXPECT_GT(PeakSpeed(*light), 1.15 * PeakSpeed(*heavy))
      << "light " << PeakSpeed(*light) << " rad/s, heavy " << PeakSpeed(*heavy) << " rad/s";
}

}  // namespace
}  // namespace activedoor::tools

namespace activedoor::tools {
namespace {

// A scene written for one test (not a file of this folder, so not run on its own).
std::string WriteScene(const std::string& name, const std::string& yaml) {
  const std::filesystem::path dir = std::filesystem::path(ACTIVEDOOR_SCENARIO_RUNS) / "scenes";
  std::filesystem::create_directories(dir);
  const std::string file = (dir / (name + ".yaml")).string();
  std::ofstream(file) << yaml;
  return file;
}

runtime::Expected<ScenarioRun> RunWith(const std::string& file,
                                       const std::string& deployment = kSimLockstepDeployment) {
  runtime::ComponentRegistry registry;
  RegisterAllComponents(registry);
  LockstepRunOptions options;
  options.scenario = file;
  options.deployment = deployment;
  options.record_topics = false;
  return RunScenarioLockstep(options, registry);
}

// The lock-step deployment with the state machine's clamping_warning and collision_state inputs
// remapped to topics nobody publishes: the stack never hears of a body part in the gap
// (clamping protection off: the clamping warning, and the collision check's danger level, whose
// stiff wall also stops a closing door before a body part), everything else as deployed. Data
// only, no code path of the stack changes.
// `name` keeps the files of tests that ctest runs in parallel apart.
std::string DeploymentWithoutClampingProtection(const std::string& name) {
  YAML::Node d = YAML::LoadFile(kSimLockstepDeployment);
  const std::filesystem::path source = std::filesystem::path(kSimLockstepDeployment).parent_path();
  d["qos_profiles"] = (source / d["qos_profiles"].as<std::string>()).string();
  bool found = false;
  for (YAML::Node c : d["components"]) {
    if (c["type"].as<std::string>() != "door.state_machine") continue;
    c["remap"]["clamping_warning"] = "clamping_warning_unplugged";
    c["remap"]["collision_state"] = "collision_state_unplugged";
    found = true;
  }
  EXPECT_TRUE(found) << kSimLockstepDeployment << ": no door.state_machine";
  const std::filesystem::path dir = std::filesystem::path(ACTIVEDOOR_SCENARIO_RUNS) / "scenes";
  std::filesystem::create_directories(dir);
  const std::string file = (dir / ("without_clamping_protection_" + name + ".yaml")).string();
  std::ofstream(file) << d;
  return file;
}

const sim::ExpectationResult* ResultOf(const ScenarioRun& run, const std::string& prefix) {
  for (const sim::ExpectationResult& r : run.results) {
    if (r.expectation.rfind(prefix, 0) == 0) return &r;
  }
  return nullptr;
}

// The push acts at the lever the action names: once the hand's force has risen, the torque
// about the hinge is F r with r the action's lever. The inner handle (0.7 m) gives 0.7 F, not
// the outer handle's 1.1 F. Both torque and force are recorded from the same step, so the ratio
// is exact up to rounding.
TEST(UserAction, PushActsAtTheLeverTheActionNames) {
  const std::string file = WriteScene("push_inner_handle", R"(schema: activedoor.scenario/1
name: push_inner_handle
door:
  type: swing
  params: swing_door_bmw3_like.yaml
  geometry: door_geometry_bmw6.yaml
  initial: {angle: 0.35, latched: false}
simulation: {duration: 1.0, step: 0.001, seed: 3}
user:
  - {at: 0.1, action: push, force: 40, release_angle: 0.9, lever: 0.7}
expect:
  - {kind: max_speed, value: 10}
)");
  auto run = RunWith(file);
  ASSERT_TRUE(run) << run.message();
  int pushing = 0;
  for (const sim::TraceSample& s : run->trace.samples) {
    if (s.contact_force < 10.0) continue;  // the hand's force rising or falling
    ++pushing;
    EXPECT_NEAR(s.user_torque / s.contact_force, 0.7, 1e-9) << "t = " << s.t;
  }
  EXPECT_GT(pushing, 100) << "the hand must have pushed";
}

// A passive door (door.actuator: none) has no drive at all: no torque, no holding brake, the
// drive never enabled; it moves under the user's hand and gravity only. The car is rolled by
// 20 deg, so gravity pulls the door off its rest position at 0.72 rad with
// m g l_CG sin(20 deg) sin(phi) = 26 * 9.81 * 0.65 * 0.34 * 0.66 ~ 37 N m, far more than the
// detent's 12 N m peak plus 4.5 N m of hinge friction; a holding brake (40 N m) would keep it.
TEST(PassiveDoor, NoDriveActsAndGravityAloneMovesTheDoor) {
  const std::string file = WriteScene("passive_door_rolled", R"(schema: activedoor.scenario/1
name: passive_door_rolled
door:
  type: swing
  params: swing_door_bmw3_like.yaml
  actuator: none
  initial: {angle: 0.72, latched: false}
vehicle: {roll_deg: 20}
simulation: {duration: 2.0, step: 0.001, seed: 4}
expect:
  - {kind: max_speed, value: 10}
)");
  auto run = RunWith(file);
  ASSERT_TRUE(run) << run.message();
  double travel = 0.0;
  for (const sim::TraceSample& s : run->trace.samples) {
    EXPECT_EQ(s.drive_torque, 0.0) << "t = " << s.t;
    EXPECT_FALSE(s.drive_enabled) << "t = " << s.t;
    EXPECT_EQ(s.user_torque, 0.0);
    travel = std::max(travel, std::abs(s.angle - 0.72));
  }
  EXPECT_GT(travel, 0.1) << "gravity must move the unbraked door";
}

// The validation push of 4.2.1.10 on the passive door: the user alone closes it.
TEST(PassiveDoor, ClosingPushValidationSceneHasNoDriveTorque) {
  auto run = RunWith(ACTIVEDOOR_SHIPPED_SCENARIO_DIR "/closing_push_validation.yaml");
  ASSERT_TRUE(run) << run.message();
  for (const sim::TraceSample& s : run->trace.samples) {
    ASSERT_EQ(s.drive_torque, 0.0) << "t = " << s.t;
    ASSERT_FALSE(s.drive_enabled) << "t = " << s.t;
  }
  EXPECT_TRUE(run->passed());
}

// The reaction delay the phi_obs expectations allow (kPhiObsReactionDelay) is derived from the
// world's refresh of a moving obstacle's phi_obs: the trace must show it changing every
// kPhiObsRefresh, or one collision_state period later (the refresh is due at a publication, on
// the 10 ms grid), never more often or later. The post moves away from the door at 0.2 m/s, so
// phi_obs grows at every refresh.
TEST(PhiObsInForce, AMovingObstaclesPhiObsChangesEveryRefreshPeriod) {
  const std::string file = WriteScene("moving_post", R"(schema: activedoor.scenario/1
name: moving_post
door:
  type: swing
  params: swing_door_bmw3_like.yaml
  geometry: door_geometry_bmw6.yaml
  initial: {angle: 0.0, latched: true}
simulation: {duration: 1.0, step: 0.001, seed: 5}
obstacles:
  - {name: post, type: cylinder, center: [0.99, -1.50, -0.35], radius: 0.08, height: 4.0,
     velocity: [0, -0.2, 0]}
expect:
  - {kind: within_phi_obs}
)");
  auto run = RunWith(file);
  ASSERT_TRUE(run) << run.message();
  std::vector<double> changes;
  for (std::size_t i = 1; i < run->trace.samples.size(); ++i) {
    if (run->trace.samples[i].phi_obs != run->trace.samples[i - 1].phi_obs) {
      changes.push_back(run->trace.samples[i].t);
    }
  }
  ASSERT_GE(changes.size(), 5u) << "the moving post must change phi_obs";
  for (std::size_t i = 1; i < changes.size(); ++i) {
    const double gap = changes[i] - changes[i - 1];
    EXPECT_GE(gap, sim::kPhiObsRefresh - 0.0015) << "refreshed at " << changes[i] << " s";
    EXPECT_LE(gap, sim::kPhiObsRefresh + sim::kCollisionStatePeriod + 0.0015)
        << "refreshed at " << changes[i] << " s";
  }
  EXPECT_TRUE(run->passed());
}

// The clamping scenes can fail: with the clamping protection switched off (the state machine
// deaf to clamping_warning) the same automatic closing presses the body part beyond the
// scene's force limit, where the protected run stays below it.
class ClampingScene : public ::testing::TestWithParam<std::string> {};

TEST_P(ClampingScene, WithoutClampingProtectionTheForceLimitIsExceeded) {
  auto protected_run = RunWith(GetParam());
  auto unprotected = RunWith(GetParam(), DeploymentWithoutClampingProtection(Stem(GetParam())));
  ASSERT_TRUE(protected_run) << protected_run.message();
  ASSERT_TRUE(unprotected) << unprotected.message();
  const sim::ExpectationResult* with = ResultOf(*protected_run, "clamping force <=");
  const sim::ExpectationResult* without = ResultOf(*unprotected, "clamping force <=");
  ASSERT_NE(with, nullptr) << "the scene must limit the clamping force";
  ASSERT_NE(without, nullptr);
  EXPECT_TRUE(with->passed) << with->expectation << ": " << with->measured;
  EXPECT_FALSE(without->passed) << without->expectation << ": " << without->measured;
}

INSTANTIATE_TEST_SUITE_P(
    Shipped, ClampingScene,
    ::testing::Values(ACTIVEDOOR_SHIPPED_SCENARIO_DIR "/d2_5_clamped_hand_outside.yaml",
                      ACTIVEDOOR_SHIPPED_SCENARIO_DIR "/d2_6_clamped_foot_inside.yaml",
                      ACTIVEDOOR_SCENARIO_DIR "/clamping_stop_and_reverse.yaml"),
    [](const auto& scene) { return Stem(scene.param); });

// The lock-step deployment with impedance_control's collision_rendering switched off (data
// only, as the one above).
std::string DeploymentWithoutCollisionRendering() {
  YAML::Node d = YAML::LoadFile(kSimLockstepDeployment);
  const std::filesystem::path source = std::filesystem::path(kSimLockstepDeployment).parent_path();
  d["qos_profiles"] = (source / d["qos_profiles"].as<std::string>()).string();
  bool found = false;
  for (YAML::Node c : d["components"]) {
    if (c["type"].as<std::string>() != "door.impedance_control") continue;
    c["parameters"]["collision_rendering"] = false;
    found = true;
  }
  EXPECT_TRUE(found) << kSimLockstepDeployment << ": no door.impedance_control";
  const std::filesystem::path dir = std::filesystem::path(ACTIVEDOOR_SCENARIO_RUNS) / "scenes";
  std::filesystem::create_directories(dir);
  const std::string file = (dir / "without_collision_rendering.yaml").string();
  std::ofstream(file) << d;
  return file;
}

// A user pushing steadily towards a pillar (33 N m, below the drive's 50 N m): the haptic
// rendering of the avoidance zones holds the door off it for as long as he pushes; with the
// variable door stop alone, which releases a door held at it after release_time, his push
// carries the door into the pillar.
TEST(CollisionRendering, HoldsAPushedDoorOffThePillarThatTheDoorStopAloneLetsItHit) {
  const std::string scene = ACTIVEDOOR_SCENARIO_DIR "/manual_push_held_off_pillar.yaml";
  auto with = RunWith(scene);
  auto without = RunWith(scene, DeploymentWithoutCollisionRendering());
  ASSERT_TRUE(with) << with.message();
  ASSERT_TRUE(without) << without.message();
  const sim::ExpectationResult* held = ResultOf(*with, "no contact");
  const sim::ExpectationResult* hit = ResultOf(*without, "no contact");
  ASSERT_NE(held, nullptr);
  ASSERT_NE(hit, nullptr);
  EXPECT_TRUE(held->passed) << held->measured;
  EXPECT_FALSE(hit->passed) << hit->measured;
  EXPECT_TRUE(with->trace.impacts.empty());
  EXPECT_FALSE(without->trace.impacts.empty());
}

// A door guided into a post rests against it: the post holds it where it first touched, the
// hand cannot settle at its target, lets go after its time-out, and the report says so.
TEST(Contact, ADoorGuidedIntoAPostRestsThereAndTheHandsTimeOutIsReported) {
  auto run = RunScenario(ACTIVEDOOR_SCENARIO_DIR "/contact_guided_against_post.yaml");
  ASSERT_TRUE(run) << run.message();
  ASSERT_EQ(run->trace.notes.size(), 1U);
  EXPECT_NE(run->trace.notes[0].find("move_to 1.0000 rad timed out"), std::string::npos)
      << run->trace.notes[0];
  ASSERT_FALSE(run->trace.impacts.empty());
  const sim::TraceSample& last = run->trace.samples.back();
  EXPECT_EQ(last.velocity, 0.0);
  // At rest against the post, not bounced away: the hand's 99 N m are gone, so only gravity,
  // detent and friction (< 20 N m) press on it, delta < 20 / (1e6 * 1.28) = 0.02 mm; the
  // interpolated gap is good to 0.1 mm (1 mrad table, curvature over it).
  EXPECT_LT(std::abs(last.clearance), 1e-4) << "gap " << last.clearance << " m";
}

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
