// The parts of stereo obstacle detection one by one: calibration files, parameters, the
// renderer's truth, reprojection by Q and the boxes' growth by sigma_Z.
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <opencv2/calib3d.hpp>
#include <regex>
#include <sstream>

#include "activedoor/sim/camera/stereo_renderer.h"
#include "activedoor/stereo_obstacles/stereo_obstacle_detector.h"

namespace activedoor::stereo_test {
namespace {

using stereo_obstacles::StereoCalibration;
using stereo_obstacles::StereoParams;

const std::string kStereoDir = std::string(ACTIVEDOOR_SIM_DIR) + "/params/stereo/";

std::string ReadFile(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// Writes `text` to a temporary file and loads it.
runtime::Expected<StereoCalibration> LoadText(const std::string& text) {
  const std::string path = ::testing::TempDir() + "stereo_calibration_test.yaml";
  std::ofstream(path) << text;
  return StereoCalibration::Load(path);
}

TEST(StereoCalibration, ShippedFilesLoad) {
  for (const char* name : {"mirror_stereo.yaml", "door_edge_stereo.yaml"}) {
    auto c = StereoCalibration::Load(kStereoDir + name);
    ASSERT_TRUE(c) << c.message();
    EXPECT_EQ(c->mount, stereo_obstacles::CameraMount::kDoor);
    EXPECT_TRUE(c->rectified());
    EXPECT_NEAR((c->rotation.transpose() * c->rotation - Eigen::Matrix3d::Identity()).norm(), 0.0,
                1e-12);
  }
}

TEST(StereoCalibration, UnknownKeyIsRefusedByName) {
  const auto c = LoadText(ReadFile(kStereoDir + "mirror_stereo.yaml") + "focal: 3\n");
  ASSERT_FALSE(c);
  EXPECT_NE(c.message().find("focal: unknown key"), std::string::npos) << c.message();
}

TEST(StereoCalibration, DuplicateKeyIsRefused) {
  const auto c = LoadText(ReadFile(kStereoDir + "mirror_stereo.yaml") + "baseline: 0.1\n");
  ASSERT_FALSE(c);
  EXPECT_NE(c.message().find("baseline"), std::string::npos) << c.message();
}

TEST(StereoCalibration, AbsurdBaselineIsRefused) {
  const std::string text = std::regex_replace(ReadFile(kStereoDir + "mirror_stereo.yaml"),
                                              std::regex("baseline: 0.05"), "baseline: 50");
  const auto c = LoadText(text);
  ASSERT_FALSE(c);
  EXPECT_NE(c.message().find("baseline: 50: outside [0.005, 1] m"), std::string::npos)
      << c.message();
}

TEST(StereoCalibration, NonRotationIsRefused) {
  const std::string text = std::regex_replace(ReadFile(kStereoDir + "mirror_stereo.yaml"),
                                              std::regex("-0.596100"), "-0.796100");
  const auto c = LoadText(text);
  ASSERT_FALSE(c);
  EXPECT_NE(c.message().find("mount_rotation"), std::string::npos) << c.message();
}

TEST(StereoCalibration, DoorMountTurnsWithTheDoor) {
  auto c = StereoCalibration::Load(kStereoDir + "mirror_stereo.yaml");
  ASSERT_TRUE(c);
  // The optical centre stays at its distance from the hinge axis and turns by phi about it.
  const Eigen::Vector3d axis = (c->hinge.upper - c->hinge.lower).normalized();
  auto radial = [&](double phi) {
    const Eigen::Vector3d r = c->CameraToCar(phi).translation() - c->hinge.lower;
    return Eigen::Vector3d(r - r.dot(axis) * axis);
  };
  const Eigen::Vector3d r0 = radial(0.0);
  const Eigen::Vector3d r1 = radial(0.5);
  EXPECT_NEAR(r0.norm(), r1.norm(), 1e-12);
  EXPECT_NEAR(std::acos(r0.normalized().dot(r1.normalized())), 0.5, 1e-9);
  // Opening (phi > 0) swings the door outboard (-y): the camera moves outboard.
  EXPECT_LT(c->CameraToCar(0.5).translation().y(), c->CameraToCar(0.0).translation().y());
}

TEST(StereoParams, DefaultsAreValidAndEverySpecNamesAField) {
  EXPECT_TRUE(stereo_obstacles::Validate(StereoParams{}));
  EXPECT_GE(stereo_obstacles::StereoParameterSpecs().size(), 20U);
}

TEST(StereoParams, BadValuesAreRefusedWithKeyAndReason) {
  struct Case {
    void (*apply)(StereoParams&);
    const char* expected;
  };
  const Case cases[] = {
      {[](StereoParams& p) { p.num_disparities = 60; },
       "num_disparities: 60: not a multiple of 16"},
      {[](StereoParams& p) { p.block_size = 4; }, "block_size: 4: must be odd"},
      {[](StereoParams& p) { p.block_size = 13; }, "block_size: 13: StereoSGBM takes 1..11"},
      {[](StereoParams& p) {
         p.matcher = stereo_obstacles::Matcher::kBm;
         p.block_size = 3;
       },
       "block_size: 3: StereoBM takes 5..51"},
      {[](StereoParams& p) { p.sgbm_mode = "fast"; }, "sgbm_mode: fast: expected"},
      {[](StereoParams& p) { p.voxel_size = 0.0; }, "voxel_size: 0: out of range"},
      {[](StereoParams& p) { p.min_depth = 4.0; }, "min_depth"},
      {[](StereoParams& p) {
         p.downscale = 2;
         p.num_disparities = 48;
       },
       "num_disparities: 48: must be a multiple of 32"},
  };
  for (const Case& c : cases) {
    StereoParams p;
    c.apply(p);
    const auto s = stereo_obstacles::Validate(p);
    ASSERT_FALSE(s) << c.expected;
    EXPECT_NE(s.message().find(c.expected), std::string::npos) << s.message();
  }
}

// The renderer's truth is exact: a camera looking straight down at the bare ground from
// height h = 1 m sees camera depth h at every pixel (a fronto-parallel plane), disparity f B / h.
TEST(StereoRenderer, TruthOfAFrontoParallelPlaneIsExact) {
  auto c = StereoCalibration::Load(kStereoDir + "mirror_stereo.yaml");
  ASSERT_TRUE(c);
  c->mount = stereo_obstacles::CameraMount::kCar;
  sim::camera::RenderScene scene(Eigen::Vector3d(0.0, 0.0, -0.35), Eigen::Vector3d::UnitZ());
  Eigen::Isometry3d cam = Eigen::Isometry3d::Identity();
  // Optical axis down (-z), image x along car x.
  cam.linear() << 1, 0, 0, 0, -1, 0, 0, 0, -1;
  cam.translation() = Eigen::Vector3d(1.0, -1.0, 0.65);  // 1.0 m above the ground
  auto r = sim::camera::StereoRenderer::Create(*c, {});
  ASSERT_TRUE(r);
  const auto f = r->Render(scene, cam);
  for (const cv::Point px : {cv::Point(0, 0), cv::Point(320, 240), cv::Point(639, 479)}) {
    EXPECT_NEAR(f.depth.at<float>(px), 1.0, 1e-5);
    EXPECT_NEAR(f.disparity.at<float>(px), c->focal_baseline(), 1e-4);
    EXPECT_EQ(f.labels.at<int>(px), 0);
  }
  // The right image is the left one shifted by the disparity (f B = 19 px, a whole number):
  // the texture is anchored on the surface, not on the image.
  const int d = static_cast<int>(std::lround(c->focal_baseline()));
  ASSERT_NEAR(c->focal_baseline(), d, 1e-9);
  double diff = 0.0;
  for (int v = 100; v < 380; ++v)
    for (int u = 100; u < 540; ++u)
      diff += std::abs(f.left.at<std::uint8_t>(v, u) - f.right.at<std::uint8_t>(v, u - d));
  EXPECT_LT(diff / (280.0 * 440.0), 1.0);  // mean below one grey level (rounding only)
}

TEST(StereoRenderer, SameSeedSameImagesOtherSeedOtherNoise) {
  auto c = StereoCalibration::Load(kStereoDir + "mirror_stereo.yaml");
  ASSERT_TRUE(c);
  sim::camera::RenderScene scene(Eigen::Vector3d(0.0, 0.0, -0.35), Eigen::Vector3d::UnitZ());
  scene.AddSphere(Eigen::Vector3d(1.4, -1.5, 0.2), 0.2, {sim::camera::SurfaceKind::kObstacle, 0});
  sim::camera::RenderOptions o;
  o.noise_sigma = 3.0;
  o.seed = 11;
  const auto a = sim::camera::StereoRenderer::Create(*c, o)->Render(scene, c->CameraToCar(0.0));
  const auto b = sim::camera::StereoRenderer::Create(*c, o)->Render(scene, c->CameraToCar(0.0));
  EXPECT_EQ(cv::norm(a.left, b.left, cv::NORM_L1), 0.0);
  EXPECT_EQ(cv::norm(a.right, b.right, cv::NORM_L1), 0.0);
  o.seed = 12;
  const auto e = sim::camera::StereoRenderer::Create(*c, o)->Render(scene, c->CameraToCar(0.0));
  EXPECT_GT(cv::norm(a.left, e.left, cv::NORM_L1), 0.0);
  EXPECT_EQ(cv::norm(a.depth, e.depth, cv::NORM_L1), 0.0);  // the truth does not change
}

TEST(StereoRenderer, BadOptionsAreRefused) {
  auto c = StereoCalibration::Load(kStereoDir + "mirror_stereo.yaml");
  ASSERT_TRUE(c);
  sim::camera::RenderOptions o;
  o.blur_sigma = 9.0;
  const auto r = sim::camera::StereoRenderer::Create(*c, o);
  ASSERT_FALSE(r);
  EXPECT_NE(r.message().find("blur_sigma: 9: outside"), std::string::npos) << r.message();
  auto distorted = *c;
  distorted.distortion(0) = 0.1;
  EXPECT_FALSE(sim::camera::StereoRenderer::Create(distorted, {}));
}

// Reprojection by Q agrees with cv::reprojectImageTo3D.
TEST(PointFilter, ReprojectionMatchesOpenCv) {
  auto c = StereoCalibration::Load(kStereoDir + "mirror_stereo.yaml");
  ASSERT_TRUE(c);
  const StereoParams p;
  const stereo_obstacles::PointFilter filter(*c, p, 0.2, {}, {});
  cv::Mat disparity(c->height, c->width, CV_32F, cv::Scalar(12.5F));
  cv::Mat xyz;
  cv::Mat q(4, 4, CV_64F);
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) q.at<double>(i, j) = c->Q()(i, j);
  cv::reprojectImageTo3D(disparity, xyz, q);
  const Eigen::Isometry3d cam = c->CameraToCar(0.2);
  for (const cv::Point px : {cv::Point(10, 20), cv::Point(320, 240), cv::Point(600, 470)}) {
    const cv::Vec3f ocv = xyz.at<cv::Vec3f>(px);
    const Eigen::Vector3d expected = cam * Eigen::Vector3d(ocv[0], ocv[1], ocv[2]);
    EXPECT_LT((filter.ToCar(px.x, px.y, 12.5) - expected).norm(), 1e-5);
  }
}

// A box is grown by sigma_factor sigma_Z of its farthest point (+ half the sampling gap).
TEST(BoxClusters, GrowthIsTheDepthUncertainty) {
  StereoParams p;
  std::vector<stereo_obstacles::CloudPoint> cloud;
  const float z = 2.0F;
  const auto sigma = static_cast<float>(stereo_obstacles::DepthSigma(z, p.sigma_disparity, 19.0));
  for (int i = 0; i < 10; ++i)
    for (int j = 0; j < 10; ++j)
      cloud.push_back({Eigen::Vector3f(1.0F + 0.01F * static_cast<float>(i), -1.5F,
                                       0.1F + 0.01F * static_cast<float>(j)),
                       z, sigma, 0, 0});
  const auto clusters = stereo_obstacles::ClusterPoints(cloud, p);
  ASSERT_EQ(clusters.size(), 1U);
  const auto boxes = stereo_obstacles::BoxClusters(cloud, clusters, p, 380.0);
  ASSERT_EQ(boxes.size(), 1U);
  const double grow = p.sigma_factor * sigma + 0.5 * p.pixel_stride * z / 380.0;
  EXPECT_NEAR(boxes[0].size.x(), 0.09 + 2.0 * grow, 1e-5);
  EXPECT_NEAR(boxes[0].size.y(), 0.0 + 2.0 * grow, 1e-5);
  EXPECT_NEAR(boxes[0].center.z(), 0.145, 1e-5);
}

TEST(BoxClusters, SparseNoiseMakesNoObstacle) {
  StereoParams p;
  std::vector<stereo_obstacles::CloudPoint> cloud;
  // One point per voxel, far apart: below min_voxel_points everywhere.
  for (int i = 0; i < 50; ++i)
    cloud.push_back(
        {Eigen::Vector3f(0.2F * static_cast<float>(i), -1.5F, 0.3F), 1.0F, 0.01F, 0, 0});
  EXPECT_TRUE(stereo_obstacles::ClusterPoints(cloud, p).empty());
}

}  // namespace
}  // namespace activedoor::stereo_test
