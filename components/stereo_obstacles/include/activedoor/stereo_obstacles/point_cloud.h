// Disparity -> 3-D points in the car frame, without the ground and the own vehicle.
//
// Reprojection uses the calibration's Q exactly as cv::reprojectImageTo3D does
// ((X, Y, Z, W) = Q (u, v, d, 1)), for every pixel_stride-th pixel with a valid disparity only
// (a full-image reprojectImageTo3D spends most of its time on pixels that are dropped anyway).
// Depth uncertainty (App. D.1): sigma_Z = Z^2 sigma_d / (f B).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <opencv2/core.hpp>
#include <vector>

#include "activedoor/stereo_obstacles/stereo_calibration.h"
#include "activedoor/stereo_obstacles/stereo_params.h"

namespace activedoor::stereo_obstacles {

// The ground as the plane up . p = offset in the car frame (up: unit, away from the ground).
struct GroundPlane {
  Eigen::Vector3d up = Eigen::Vector3d::UnitZ();
  double offset = -0.35;  // [m]
};

// A box of the own vehicle: car frame (body) or door frame (the door, moves with it).
struct OwnBox {
  Eigen::Vector3d center = Eigen::Vector3d::Zero();        // [m]
  Eigen::Vector3d half_extents = Eigen::Vector3d::Zero();  // [m]
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
  bool on_door = false;
};

struct CloudPoint {
  Eigen::Vector3f car;  // [m] car frame
  float depth;          // [m] camera Z
  float sigma_z;        // [m] depth uncertainty
  std::uint16_t u;      // [px] where in the left image
  std::uint16_t v;
};

// [m] sigma_Z = Z^2 sigma_d / (f B).
inline double DepthSigma(double z, double sigma_d, double focal_baseline) {
  return z * z * sigma_d / focal_baseline;
}

// [m] Euclidean distance from p to the box (0 inside).
double DistanceToBox(const Eigen::Vector3d& p, const Eigen::Vector3d& center,
                     const Eigen::Vector3d& half_extents, const Eigen::Matrix3d& rotation);

// Which points of one frame are kept: depth within [min_depth, max_depth]; not ground (less
// than ground_margin + sigma_factor sigma_Z (its part along `ground.up`) above the plane, or a
// disparity no more than ground_disparity_band above the ground's along the same ray); not
// the own vehicle (within body_margin + sigma_factor sigma_Z of an own box).
class PointFilter {
 public:
  enum class Verdict { kKeep, kOutOfRange, kGround, kOwnVehicle };

  PointFilter(const StereoCalibration& calibration, const StereoParams& params, double door_angle,
              const GroundPlane& ground, const std::vector<OwnBox>& own);

  // Pixel (u, v) [px] of the left image with disparity d [px] > 0.
  Verdict Classify(double u, double v, double d) const;
  // The point (car frame) and its depth of (u, v, d), by Q as cv::reprojectImageTo3D does.
  Eigen::Vector3d ToCar(double u, double v, double d, double* depth = nullptr) const;

 private:
  const StereoCalibration& calibration_;
  const StereoParams& params_;
  Eigen::Matrix4d q_;
  Eigen::Isometry3d camera_;
  GroundPlane ground_;
  double camera_height_;       // [m] up . camera centre - offset
  std::vector<OwnBox> boxes_;  // car frame at this door angle
};

// `disparity16`: CV_16SC1 in 1/16 px (OpenCV's StereoMatcher output), invalid <= 0; every
// pixel_stride-th pixel that PointFilter keeps.
std::vector<CloudPoint> Reproject(const cv::Mat& disparity16, const StereoCalibration& calibration,
                                  const StereoParams& params, double door_angle,
                                  const GroundPlane& ground, const std::vector<OwnBox>& own);

}  // namespace activedoor::stereo_obstacles
