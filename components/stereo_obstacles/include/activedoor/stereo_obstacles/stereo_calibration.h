// Calibration of a rectified stereo camera and where it sits on the car, read from an OpenCV
// YAML file (cv::FileStorage; the keys are listed in sim/params/stereo/README.md).
//
// Camera frame: OpenCV's (x right, y down, z along the optical axis) at the left camera's
// optical centre. The right camera sits at +baseline along x with the same intrinsics and axes
// (a rectified pair), so a point at depth Z has disparity d = f B / Z and Q reprojects
// (u, v, d) to (X, Y, Z) as cv::stereoRectify defines it.
//
// Mount: "car" (fixed on the body) or "door" (moves with the 1-DOF swing door, e.g. the door
// mirror). The pose maps camera coordinates into the mount frame: p_mount = R p_cam + t. The door
// frame is that of sim/models door_pose.h: origin at the lower hinge point, the car's axes with
// the door closed; at angle phi it is turned by -phi about the hinge axis (lower -> upper).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <string>

#include "activedoor/runtime/result.h"

namespace activedoor::stereo_obstacles {

enum class CameraMount { kCar, kDoor };

// The hinge axis of the door the camera may be mounted on [m], car frame (Tab. B.1 defaults).
struct HingeAxis {
  Eigen::Vector3d lower{0.6931, -0.8578, 0.1375};
  Eigen::Vector3d upper{0.6959, -0.8495, 0.4574};
};

struct StereoCalibration {
  std::string name;
  int width = 640;  // [px]
  int height = 480;
  double fx = 0.0;  // [px]
  double fy = 0.0;
  double cx = 0.0;
  double cy = 0.0;
  // k1 k2 p1 p2 k3 of both cameras; all zero for an already rectified pair.
  Eigen::Matrix<double, 5, 1> distortion = Eigen::Matrix<double, 5, 1>::Zero();
  double baseline = 0.0;  // [m]
  CameraMount mount = CameraMount::kCar;
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();  // camera -> mount frame
  Eigen::Vector3d translation = Eigen::Vector3d::Zero();   // [m] left optical centre, mount
  HingeAxis hinge;                                         // used by a door mount only

  // Reads and checks a file; the error names the file, the key and why.
  static runtime::Expected<StereoCalibration> Load(const std::string& path);
  // Checks ranges and consistency (rotation orthonormal to 1e-4, principal point in the
  // image, ...).
  runtime::Status Validate() const;

  bool rectified() const { return distortion.isZero(0.0); }
  // 4x4 reprojection matrix (cv::stereoRectify's Q for this pair).
  Eigen::Matrix4d Q() const;
  // [px m] f B: disparity times depth.
  double focal_baseline() const { return fx * baseline; }
  // The left camera in the car frame at door angle phi [rad] (ignored for a car mount).
  Eigen::Isometry3d CameraToCar(double phi) const;
  // The door frame in the car frame at angle phi.
  Eigen::Isometry3d DoorToCar(double phi) const;
};

}  // namespace activedoor::stereo_obstacles
