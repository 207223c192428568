// The motion walk accepts exactly what it can certify: across sphere 2 of Scenario 4 a motion
// between two valid states is refused with the last certified state before the sphere; every
// accepted motion keeps at least half the safety margin on a dense interpolation; a motion and
// its reverse get one answer.
#include "activedoor/planning/door_motion_validator.h"

#include <gtest/gtest.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>

#include <random>

#include "door_scene.h"

namespace activedoor::planning {
namespace {
namespace ob = ompl::base;

constexpr double kMargin = 0.01;  // [m]

struct Fixture {
  std::shared_ptr<ob::RealVectorStateSpace> space = std::make_shared<ob::RealVectorStateSpace>(2);
  ob::SpaceInformationPtr si;
  std::shared_ptr<DoorValidityChecker> checker;
  std::shared_ptr<DoorMotionValidator> motion;
  testing::DoorScene scene =
      testing::LoadDoorScene(ACTIVEDOOR_SCENARIOS_DIR "/tld_s4_four_spheres.yaml");

  Fixture() {
    ob::RealVectorBounds bounds(2);
    bounds.setLow(-2.0);
    bounds.setHigh(2.0);
    space->setBounds(bounds);
    si = std::make_shared<ob::SpaceInformation>(space);
    auto obstacles = ObstacleScene::Create(scene.obstacles);
    checker = std::make_shared<DoorValidityChecker>(
        si, scene.links, std::make_shared<const ObstacleScene>(std::move(obstacles.value())),
        kMargin);
    motion = std::make_shared<DoorMotionValidator>(si, checker, scene.links, kMargin);
    si->setStateValidityChecker(checker);
    si->setMotionValidator(motion);
    si->setup();
  }
  ob::ScopedState<ob::RealVectorStateSpace> State(const Eigen::Vector2d& q) const {
    ob::ScopedState<ob::RealVectorStateSpace> s(space);
    s[0] = q(0);
    s[1] = q(1);
    return s;
  }
};

TEST(DoorMotionValidator, MotionAcrossSphere2IsRefusedAtItsLastCertifiedState) {
  Fixture f;
  // Closed, and a state in the corridor's wide part: both valid, but the straight motion
  // between them leaves the corridor along q2 = -q1 where it is narrow.
  const Eigen::Vector2d a(0.0, 0.0), b(1.05, -1.0);
  ASSERT_TRUE(f.checker->IsValid(a));
  ASSERT_TRUE(f.checker->IsValid(b));
  double first_blocked = 2.0;
  for (int i = 100; i >= 0; --i) {
    if (!f.checker->IsValid(a + (b - a) * (i / 100.0))) first_blocked = i / 100.0;
  }
  ASSERT_LT(first_blocked, 1.0);
  EXPECT_FALSE(f.motion->checkMotion(f.State(a).get(), f.State(b).get()));
  auto last = f.State(a);
  std::pair<ob::State*, double> last_valid(last.get(), -1.0);
  EXPECT_FALSE(f.motion->checkMotion(f.State(a).get(), f.State(b).get(), last_valid));
  EXPECT_GE(last_valid.second, 0.0);
  EXPECT_LT(last_valid.second, first_blocked);
  const Eigen::Vector2d q(last[0], last[1]);
  EXPECT_NEAR((q - (a + last_valid.second * (b - a))).norm(), 0.0, 1e-12);
  EXPECT_TRUE(f.checker->IsValid(q));
  // Along the corridor from one end to the other it passes.
  EXPECT_TRUE(f.motion->checkMotion(f.State({0.3, -0.3}).get(), f.State({1.45, -1.45}).get()));
}

TEST(DoorMotionValidator, AcceptedMotionsKeepHalfTheMarginAndAgreeWithTheirReverse) {
  Fixture f;
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(0.0, 1.5707963);
  int accepted = 0;
  for (int trial = 0; trial < 400; ++trial) {
    // Pairs near the corridor so that some motions pass and some do not.
    const double s1 = u(rng), s2 = u(rng);
    const Eigen::Vector2d a(s1, -s1 + 0.03 * u(rng));
    const Eigen::Vector2d b(s2, -s2 + 0.03 * u(rng));
    if (!f.checker->IsValid(a) || !f.checker->IsValid(b)) continue;
    const bool forward = f.motion->checkMotion(f.State(a).get(), f.State(b).get());
    EXPECT_EQ(forward, f.motion->checkMotion(f.State(b).get(), f.State(a).get()));
    if (!forward) continue;
    ++accepted;
    for (int i = 0; i <= 400; ++i) {
      const Eigen::Vector2d q = a + (b - a) * (i / 400.0);
      ASSERT_GE(f.checker->Clearance(q), 0.5 * kMargin - 1e-9) << q.transpose();
    }
  }
  EXPECT_GT(accepted, 20);
}

}  // namespace
}  // namespace activedoor::planning
