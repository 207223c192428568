// Renders a benchmark scene with the simulated stereo camera and scores stereo obstacle
// detection against the renderer's exact truth.
#pragma once

#include <Eigen/Geometry>
#include <ostream>
#include <string>
#include <vector>

#include "activedoor/sim/camera/stereo_renderer.h"
#include "activedoor/sim/door_geometry.h"
#include "activedoor/sim/scenarios/scenario.h"
#include "activedoor/stereo_obstacles/stereo_obstacle_detector.h"

namespace activedoor::stereo_test {

struct SceneCase {
  std::string scenario;  // file in sim/scenarios; "" for the empty scene (no obstacles)
  std::string camera;    // file in sim/params/stereo
  double door_angle;     // [rad]
};
inline void PrintTo(const SceneCase& c, std::ostream* os) {
  *os << (c.scenario.empty() ? "empty" : c.scenario) << " " << c.camera << " phi " << c.door_angle;
}

struct RenderedScene {
  sim::Scenario scenario;
  stereo_obstacles::StereoCalibration calibration;
  sim::camera::StereoFrame frame;
  stereo_obstacles::GroundPlane ground;
  std::vector<stereo_obstacles::OwnBox> own;  // body boxes and the door's hull box
  double door_angle = 0.0;
};

// Sensor options of the tests: 2 grey levels of noise, seed of the scenario.
RenderedScene Render(const SceneCase& c, double noise_sigma = 2.0, double blur_sigma = 0.0,
                     double exposure = 1.0);

struct DisparityScore {
  double bad_rate = 0.0;  // |d - d_true| > 1 px, over pixels with truth and a disparity
  double density = 0.0;   // pixels with a disparity over pixels with truth
};
DisparityScore ScoreDisparity(const cv::Mat& disparity16, const cv::Mat& truth);

struct ObstacleScore {
  std::string name;
  double extent = 0.0;            // [m] largest edge or diameter
  int visible_points = 0;         // truth points in the working range, clear of the ground
  double covered = 0.0;           // share of them inside a primitive
  double nearest_true = 0.0;      // [m] from the left camera, truth
  double nearest_measured = 0.0;  // [m] nearest reconstructed point on it, -1: none
};
// Truth points: every 2nd pixel of the obstacle in the left image whose true disparity the
// detector's PointFilter keeps (in range, clear of the ground and own-car bands).
std::vector<ObstacleScore> ScoreObstacles(
    const RenderedScene& scene, const stereo_obstacles::StereoObstacleDetector& det,
    const std::vector<stereo_obstacles::CloudPoint>& cloud,
    const std::vector<stereo_obstacles::StereoObstacle>& boxes);

bool Inside(const stereo_obstacles::StereoObstacle& box, const Eigen::Vector3d& p);

}  // namespace activedoor::stereo_test
