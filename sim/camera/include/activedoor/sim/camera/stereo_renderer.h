// A simulated rectified stereo camera: renders the left and right 8-bit grey images of a
// RenderScene by casting one ray through the centre of every pixel, plus the exact truth of
// the left image (depth, disparity f B / Z and what each pixel shows).
//
// Why a ray caster: the scene is a handful of analytic primitives, so one exact intersection
// per pixel is cheap (tens of ms for a VGA pair on two cores) and the truth is exact, with no
// depth-buffer quantisation or mesh tessellation between the truth and the geometry.
//
// Image formation, in this order: albedo of the surface texture (surface_texture.h) times
// Lambert shading under a fixed light, sky a uniform grey; times `exposure`; Gaussian optical
// blur of `blur_sigma` px; additive Gaussian sensor noise of `noise_sigma` grey levels,
// independent per image and drawn from (seed, frame); rounding and clipping to 0..255.
#pragma once

#include <Eigen/Geometry>
#include <cstdint>
#include <opencv2/core.hpp>

#include "activedoor/runtime/result.h"
#include "activedoor/sim/camera/render_scene.h"
#include "activedoor/stereo_obstacles/stereo_calibration.h"

namespace activedoor::sim::camera {

struct RenderOptions {
  double noise_sigma = 0.0;  // [grey levels] 0..50
  double blur_sigma = 0.0;   // [px] 0..5
  double exposure = 1.0;     // [1] gain 0.05..5
  std::uint64_t seed = 1;    // texture and noise
  double sky = 0.85;         // [1] sky radiance (no texture: nothing to match)
  Eigen::Vector3d light = Eigen::Vector3d(-0.2, 0.5, 0.8);  // towards the light, car frame
};

struct StereoFrame {
  cv::Mat left;       // CV_8UC1
  cv::Mat right;      // CV_8UC1
  cv::Mat disparity;  // CV_32FC1 [px] truth of the left image, 0 where the sky shows
  cv::Mat depth;      // CV_32FC1 [m] camera z of the left image, 0 where the sky shows
  cv::Mat labels;     // CV_32SC1 EncodeLabel of the left image
  Eigen::Isometry3d camera_to_car = Eigen::Isometry3d::Identity();  // the left camera
};

class StereoRenderer {
 public:
  // Errors: an invalid calibration, a distorted one (this camera renders rectified pairs
  // only), options out of range (names which).
  static runtime::Expected<StereoRenderer> Create(
      const stereo_obstacles::StereoCalibration& calibration, const RenderOptions& options);

  // The pair of `scene` with the left camera at `camera_to_car`; `frame` selects the noise.
  StereoFrame Render(const RenderScene& scene, const Eigen::Isometry3d& camera_to_car,
                     std::uint64_t frame = 0) const;

  const stereo_obstacles::StereoCalibration& calibration() const { return calibration_; }

 private:
  StereoRenderer(const stereo_obstacles::StereoCalibration& c, const RenderOptions& o)
      : calibration_(c), options_(o) {}
  // Radiance [0, 1] of one view; fills the truth when given.
  cv::Mat RenderView(const RenderScene& scene, const Eigen::Isometry3d& camera_to_car,
                     StereoFrame* truth) const;
  cv::Mat Expose(const cv::Mat& radiance, std::uint64_t stream) const;

  stereo_obstacles::StereoCalibration calibration_;
  RenderOptions options_;
};

}  // namespace activedoor::sim::camera
