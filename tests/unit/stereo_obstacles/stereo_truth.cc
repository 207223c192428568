#include "stereo_truth.h"

#include <cmath>
#include <limits>
#include <stdexcept>

#include "activedoor/sim/scenarios/scenario_loader.h"

namespace activedoor::stereo_test {
namespace {

const std::string kSimDir = ACTIVEDOOR_SIM_DIR;

template <class T>
T OrThrow(runtime::Expected<T> e) {
  if (!e) throw std::runtime_error(e.message());
  return std::move(e.value());
}

}  // namespace

RenderedScene Render(const SceneCase& c, double noise_sigma, double blur_sigma, double exposure) {
  RenderedScene r;
  // The empty scene: the wall scene's door and car without its wall.
  r.scenario = OrThrow(sim::LoadScenario(
      kSimDir + "/scenarios/" + (c.scenario.empty() ? "d2_1_wall.yaml" : c.scenario),
      kSimDir + "/params"));
  if (c.scenario.empty()) {
    r.scenario.obstacles.clear();
    r.scenario.seed = 7;
  }
  r.calibration =
      OrThrow(stereo_obstacles::StereoCalibration::Load(kSimDir + "/params/stereo/" + c.camera));
  const auto geometry = OrThrow(sim::DoorGeometry::Load(r.scenario.door.geometry_path));
  r.door_angle = c.door_angle;
  const Eigen::Isometry3d door = r.calibration.DoorToCar(c.door_angle);
  const auto scene = sim::camera::RenderScene::FromScenario(
      r.scenario, &geometry, sim::DoorPose{door.translation(), door.linear()});
  sim::camera::RenderOptions options;
  options.noise_sigma = noise_sigma;
  options.blur_sigma = blur_sigma;
  options.exposure = exposure;
  options.seed = r.scenario.seed;
  const auto renderer = OrThrow(sim::camera::StereoRenderer::Create(r.calibration, options));
  r.frame = renderer.Render(scene, r.calibration.CameraToCar(c.door_angle));
  r.ground = {scene.up(), scene.ground_offset()};
  for (const auto& b : geometry.body()) r.own.push_back({b.center, b.half_extents, b.rotation});
  r.own.push_back({0.5 * (geometry.hull_min() + geometry.hull_max()),
                   0.5 * (geometry.hull_max() - geometry.hull_min()), Eigen::Matrix3d::Identity(),
                   true});
  return r;
}

DisparityScore ScoreDisparity(const cv::Mat& disparity16, const cv::Mat& truth) {
  long with_truth = 0;
  long with_disparity = 0;
  long bad = 0;
  for (int v = 0; v < truth.rows; ++v) {
    for (int u = 0; u < truth.cols; ++u) {
      const float t = truth.at<float>(v, u);
      if (t <= 0.0F) continue;
      ++with_truth;
      const std::int16_t d = disparity16.at<std::int16_t>(v, u);
      if (d <= 0) continue;
      ++with_disparity;
      if (std::abs(d / 16.0 - t) > 1.0) ++bad;
    }
  }
  return {
      with_disparity > 0 ? static_cast<double>(bad) / static_cast<double>(with_disparity) : 1.0,
      with_truth > 0 ? static_cast<double>(with_disparity) / static_cast<double>(with_truth) : 0.0};
}

bool Inside(const stereo_obstacles::StereoObstacle& box, const Eigen::Vector3d& p) {
  return ((p - box.center).cwiseAbs() - 0.5 * box.size).maxCoeff() <= 1e-9;
}

std::vector<ObstacleScore> ScoreObstacles(
    const RenderedScene& scene, const stereo_obstacles::StereoObstacleDetector& det,
    const std::vector<stereo_obstacles::CloudPoint>& cloud,
    const std::vector<stereo_obstacles::StereoObstacle>& boxes) {
  const auto& c = scene.calibration;
  const stereo_obstacles::PointFilter filter(c, det.params(), scene.door_angle, scene.ground,
                                             scene.own);
  const Eigen::Vector3d eye = scene.frame.camera_to_car.translation();
  auto covered_by_a_box = [&](const Eigen::Vector3d& q) {
    for (const auto& b : boxes)
      if (Inside(b, q)) return true;
    return false;
  };
  std::vector<ObstacleScore> scores;
  for (std::size_t i = 0; i < scene.scenario.obstacles.size(); ++i) {
    const sim::Obstacle& o = scene.scenario.obstacles[i];
    ObstacleScore s;
    s.name = o.name;
    s.extent = o.shape == sim::ObstacleShape::kBox      ? o.size.maxCoeff()
               : o.shape == sim::ObstacleShape::kSphere ? 2.0 * o.radius
                                                        : std::max(2.0 * o.radius, o.height);
    const int code =
        sim::camera::EncodeLabel({sim::camera::SurfaceKind::kObstacle, static_cast<int>(i)});
    int covered = 0;
    s.nearest_true = std::numeric_limits<double>::infinity();
    for (int v = 0; v < c.height; v += 2) {
      for (int u = 0; u < c.width; u += 2) {
        if (scene.frame.labels.at<int>(v, u) != code) continue;
        const double d = scene.frame.disparity.at<float>(v, u);
        // Only what the model can tell from the ground and the own car at this depth.
        if (filter.Classify(u, v, d) != stereo_obstacles::PointFilter::Verdict::kKeep) continue;
        // The true point from the renderer's depth and the pinhole model (not through Q).
        const double z = scene.frame.depth.at<float>(v, u);
        const Eigen::Vector3d pt = scene.frame.camera_to_car *
                                   Eigen::Vector3d(z * (u - c.cx) / c.fx, z * (v - c.cy) / c.fy, z);
        ++s.visible_points;
        s.nearest_true = std::min(s.nearest_true, (pt - eye).norm());
        covered += covered_by_a_box(pt) ? 1 : 0;
      }
    }
    s.covered = s.visible_points > 0 ? static_cast<double>(covered) / s.visible_points : 0.0;
    // The nearest reconstructed point of this obstacle (by the truth of its pixel) that a
    // primitive holds: what the detector measured of it.
    double best = std::numeric_limits<double>::infinity();
    for (const auto& pt : cloud) {
      if (scene.frame.labels.at<int>(pt.v, pt.u) != code) continue;
      const Eigen::Vector3d q = pt.car.cast<double>();
      if (covered_by_a_box(q)) best = std::min(best, (q - eye).norm());
    }
    s.nearest_measured = std::isfinite(best) ? best : -1.0;
    scores.push_back(s);
  }
  return scores;
}

}  // namespace activedoor::stereo_test
