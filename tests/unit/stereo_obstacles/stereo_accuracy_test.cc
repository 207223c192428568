// Stereo obstacle detection against the simulated camera's exact truth, on the benchmark
// scenes of sim/scenarios (App. D.2) and an empty scene. Fixed seeds, no timing.
//
// Tolerances from the model, not from the results:
//  - bad pixels (|d - d_true| > 1 px) <= 5 % of the pixels with truth and a disparity
//    (issue 14's target for textured scenes);
//  - recall: an obstacle of >= 0.2 m with >= 80 truth pixels (20 at the 2-px stride; the
//    clustering itself needs min_cluster_voxels x min_voxel_points = 12) in the
//    working range and clear of the ground and own-car bands (what sigma_Z lets one tell
//    apart, PointFilter applied to the true disparity) is covered: >= 90 % of its truth points lie
//    in a primitive (the rest may sit at occlusion edges without a disparity, up to the 10-18 % of
//    invalid pixels these scenes have);
//  - nearest point: the nearest reconstructed point of an obstacle is not farther than the
//    true nearest point by more than Z^2 Delta_d / (f B) with Delta_d = 1 px (a good pixel's
//    largest disparity error) plus two sampling gaps 2 Z / f (the nearest truth pixel and the
//    nearest reconstructed one need not coincide). Nearer is allowed and reported: at an
//    occlusion edge the matcher gives the obstacle's border pixels the nearer occluder's
//    disparity (foreground fattening), which errs on the safe side.
#include <gtest/gtest.h>

#include <cstdio>
#include <opencv2/imgproc.hpp>

#include "stereo_truth.h"

namespace activedoor::stereo_test {
namespace {

using stereo_obstacles::StereoObstacleDetector;
using stereo_obstacles::StereoParams;

constexpr double kBadPixelLimit = 0.05;
constexpr double kRecallShare = 0.90;
constexpr double kMinExtent = 0.2;  // [m]
constexpr int kMinVisiblePoints = 20;

struct Detection {
  RenderedScene scene;
  cv::Mat disparity;
  std::vector<stereo_obstacles::CloudPoint> cloud;
  std::vector<stereo_obstacles::StereoObstacle> boxes;
  StereoObstacleDetector detector;
};

Detection Detect(const SceneCase& c, const StereoParams& params = {},
                 double detect_angle_offset = 0.0, double blur = 0.0, double exposure = 1.0) {
  RenderedScene scene = Render(c, 2.0, blur, exposure);
  auto det = StereoObstacleDetector::Create(scene.calibration, params, scene.own);
  if (!det) throw std::runtime_error(det.message());
  cv::Mat disparity = det->Disparity(scene.frame.left, scene.frame.right);
  auto cloud = det->Points(disparity, c.door_angle + detect_angle_offset, scene.ground);
  auto boxes = det->Obstacles(cloud);
  return {std::move(scene), disparity, std::move(cloud), std::move(boxes), std::move(*det)};
}

class BenchmarkScene : public ::testing::TestWithParam<SceneCase> {};

TEST_P(BenchmarkScene, SgbmBadPixelRateStaysWithinFivePercent) {
  const Detection d = Detect(GetParam());
  const DisparityScore s = ScoreDisparity(d.disparity, d.scene.frame.disparity);
  std::printf("| %s | %s | %.2f | bad %.2f %% | density %.1f %% |\n", GetParam().scenario.c_str(),
              GetParam().camera.c_str(), GetParam().door_angle, 100.0 * s.bad_rate,
              100.0 * s.density);
  EXPECT_LE(s.bad_rate, kBadPixelLimit);
  EXPECT_GE(s.density, 0.5);  // a matcher that gives up everywhere would pass the rate alone
}

TEST_P(BenchmarkScene, EveryObstacleInViewIsCoveredAndItsNearestPointPlaced) {
  const Detection d = Detect(GetParam());
  const auto scores = ScoreObstacles(d.scene, d.detector, d.cloud, d.boxes);
  const double fb = d.scene.calibration.focal_baseline();
  const double f = d.scene.calibration.fx;
  int required = 0;
  int seen = 0;
  for (const auto& s : scores) {
    const bool in_view = s.extent >= kMinExtent && s.visible_points >= kMinVisiblePoints;
    std::printf("| %s | %s | extent %.2f | points %d | covered %.1f %% | nearest %.3f / %.3f |\n",
                GetParam().scenario.c_str(), s.name.c_str(), s.extent, s.visible_points,
                100.0 * s.covered, s.nearest_true, s.nearest_measured);
    seen += s.visible_points > 0 ? 1 : 0;
    if (!in_view) continue;
    ++required;
    EXPECT_GE(s.covered, kRecallShare) << s.name;
    ASSERT_GT(s.nearest_measured, 0.0) << s.name << ": no reconstructed point on it";
    const double z = s.nearest_true;
    EXPECT_LE(s.nearest_measured, s.nearest_true + z * z * 1.0 / fb + 2.0 * 2.0 * z / f) << s.name;
  }
  EXPECT_GE(seen, 1) << "the scene has no obstacle in view: the camera pose is wrong";
}

INSTANTIATE_TEST_SUITE_P(
    AppD2, BenchmarkScene,
    ::testing::Values(SceneCase{"d2_1_wall.yaml", "mirror_stereo.yaml", 0.0},
                      SceneCase{"d2_2_pillar.yaml", "mirror_stereo.yaml", 0.0},
                      SceneCase{"d2_2_pillar.yaml", "mirror_stereo.yaml", 0.3},
                      SceneCase{"d2_3_bunch_of_flowers.yaml", "mirror_stereo.yaml", 0.0},
                      SceneCase{"d2_4_parking_lot.yaml", "mirror_stereo.yaml", 0.0},
                      SceneCase{"d2_5_clamped_hand_outside.yaml", "door_edge_stereo.yaml", 0.9},
                      SceneCase{"d2_6_clamped_foot_inside.yaml", "door_edge_stereo.yaml", 0.8}),
    [](const auto& p) {
      return p.param.scenario.substr(0, 4) + "_" + p.param.camera.substr(0, 4) + "_" +
             std::to_string(static_cast<int>(p.param.door_angle * 10));
    });

class EmptyScene : public ::testing::TestWithParam<SceneCase> {};

TEST_P(EmptyScene, GivesNoObstacle) {
  const Detection d = Detect(GetParam());
  const DisparityScore s = ScoreDisparity(d.disparity, d.scene.frame.disparity);
  std::printf("| empty | %s | %.2f | bad %.2f %% | density %.1f %% | primitives %zu |\n",
              GetParam().camera.c_str(), GetParam().door_angle, 100.0 * s.bad_rate,
              100.0 * s.density, d.boxes.size());
  EXPECT_LE(s.bad_rate, kBadPixelLimit);
  EXPECT_TRUE(d.boxes.empty())
      << d.boxes.size() << " false obstacles, first at "
      << (d.boxes.empty() ? Eigen::Vector3d::Zero() : d.boxes[0].center).transpose();
}

INSTANTIATE_TEST_SUITE_P(GroundAndCar, EmptyScene,
                         ::testing::Values(SceneCase{"", "mirror_stereo.yaml", 0.0},
                                           SceneCase{"", "mirror_stereo.yaml", 0.6},
                                           SceneCase{"", "door_edge_stereo.yaml", 0.9}),
                         [](const auto& p) {
                           return p.param.camera.substr(0, 4) + "_" +
                                  std::to_string(static_cast<int>(p.param.door_angle * 10));
                         });

// The mirror camera turns with the door: placing its points with a door angle 0.3 rad off
// misplaces the pillar by ~0.3 m at 1 m, so its truth points are no longer covered.
TEST(MovingCamera, PointsArePlacedWithTheDoorAngle) {
  const SceneCase c{"d2_2_pillar.yaml", "mirror_stereo.yaml", 0.3};
  const Detection wrong = Detect(c, {}, -0.3);
  const auto scores = ScoreObstacles(wrong.scene, wrong.detector, wrong.cloud, wrong.boxes);
  ASSERT_EQ(scores.size(), 1U);
  EXPECT_LT(scores[0].covered, 0.5);
}

TEST(Matchers, BlockMatchingAlsoStaysWithinFivePercentOnTheWall) {
  StereoParams p;
  p.matcher = stereo_obstacles::Matcher::kBm;
  p.block_size = 9;
  const Detection d = Detect({"d2_1_wall.yaml", "mirror_stereo.yaml", 0.0}, p);
  const DisparityScore s = ScoreDisparity(d.disparity, d.scene.frame.disparity);
  std::printf("| BM d2_1 | bad %.2f %% | density %.1f %% |\n", 100.0 * s.bad_rate,
              100.0 * s.density);
  EXPECT_LE(s.bad_rate, kBadPixelLimit);
}

// The whole path in one call gives what the stages give, stamped with the image's time; a
// pair of the wrong size is refused naming the image.
TEST(WholePath, DetectEqualsTheStagesAndRefusesAWrongImage) {
  const SceneCase c{"d2_2_pillar.yaml", "mirror_stereo.yaml", 0.0};
  const Detection stages = Detect(c);
  auto det = StereoObstacleDetector::Create(stages.scene.calibration, {}, stages.scene.own);
  ASSERT_TRUE(det);
  auto set =
      det->Detect(stages.scene.frame.left, stages.scene.frame.right, 0.0, stages.scene.ground, 42);
  ASSERT_TRUE(set) << set.message();
  EXPECT_EQ(set->stamp_ns, 42);
  ASSERT_EQ(set->obstacles.size(), stages.boxes.size());
  ASSERT_FALSE(stages.boxes.empty());
  EXPECT_EQ(set->obstacles[0].center, stages.boxes[0].center);
  cv::Mat small;
  cv::resize(stages.scene.frame.right, small, cv::Size(320, 240));
  const auto bad = det->Detect(stages.scene.frame.left, small, 0.0, stages.scene.ground, 43);
  ASSERT_FALSE(bad);
  EXPECT_NE(bad.message().find("right image: 320x240"), std::string::npos) << bad.message();
}

// A soft lens (0.8 px blur) and a dark exposure (half the light: the texture's contrast and
// thus its distance above the noise halve) still leave the pillar scene within the limit and
// the pillar covered.
TEST(SensorOptions, BlurAndDarkExposureStayWithinFivePercentAndKeepThePillar) {
  const Detection d = Detect({"d2_2_pillar.yaml", "mirror_stereo.yaml", 0.0}, {}, 0.0, 0.8, 0.5);
  const DisparityScore s = ScoreDisparity(d.disparity, d.scene.frame.disparity);
  std::printf("| d2_2 blur 0.8 exposure 0.5 | bad %.2f %% | density %.1f %% |\n",
              100.0 * s.bad_rate, 100.0 * s.density);
  EXPECT_LE(s.bad_rate, kBadPixelLimit);
  const auto scores = ScoreObstacles(d.scene, d.detector, d.cloud, d.boxes);
  ASSERT_EQ(scores.size(), 1U);
  EXPECT_GE(scores[0].covered, kRecallShare);
}

}  // namespace
}  // namespace activedoor::stereo_test
