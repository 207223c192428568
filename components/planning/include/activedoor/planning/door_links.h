// The moving links of a two-DOF door as oriented boxes in the car frame, for a joint vector q,
// and the joint limits the planner keeps to. The door's joint space is planned in; its links are
// checked against obstacles in 3-D.
//
// Geometry (why boxes): the door hull of the geometry file is an outline extruded between two
// skins; the box bounding it in the door frame loses only the rounded corners of the outline,
// is conservative, and lets FCL use its box/sphere, box/box and box/cylinder routines. The TLD's
// link A (Eo to AT) is a bar of LinkShape's cross-section. The PSD's slider runs inside the
// body sill and is not checked. Both doors move in a horizontal plane placed by
// TwoDofDoorParams::origin_in_car / axes_in_car; the door frame is x from hinge to handle,
// y = z x x (inward when closed), z up, origin at the hinge point.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <memory>
#include <string>

#include "activedoor/runtime/result.h"
#include "activedoor/sim/door_geometry.h"
#include "activedoor/sim/two_dof_dynamics.h"
#include "activedoor/sim/two_dof_params.h"

namespace activedoor::planning {

struct LinkBox {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();  // box centre and axes, car frame
  Eigen::Vector3d half_extents = Eigen::Vector3d::Zero();  // [m]
};

// Box limits per joint, and for the TLD the virtual wall q2 >= -q1 (4.1.5.2: the door never
// turns outward of parallel).
struct JointLimits {
  Eigen::Vector2d lower = Eigen::Vector2d::Zero();  // [rad] or [m]
  Eigen::Vector2d upper = Eigen::Vector2d::Zero();
  bool q2_at_least_minus_q1 = false;
  // Empty when q is inside, else which limit q breaks and by how much.
  std::string Violation(const Eigen::Vector2d& q) const;
};

// The TLD: 0 <= q1 <= pi/2, -pi/2 <= q2 <= 0, q2 >= -q1 (4.1.5.2). The PSD: the slider's
// 0.9 m of travel and the door's 1.40 rad on it, 0.02 m / rad inside the mechanical stops at
// the far ends (psd_reference.yaml).
JointLimits DefaultJointLimits(sim::TwoDofDoorType type);

// Cross-section of the TLD's link A, which the geometry file does not describe.
struct LinkShape {
  double width = 0.05;   // [m] in the plane, across the link (assumption)
  double height = 0.10;  // [m] vertical, centred on the hinge height (assumption)
};

class DoorLinks {
 public:
  static constexpr int kMaxLinks = 2;
  using Boxes = std::array<LinkBox, kMaxLinks>;

  // Fails when the geometry gives a box of no volume or the parameters have no link length.
  static runtime::Expected<DoorLinks> Create(const sim::TwoDofDoorParams& params,
                                             const sim::DoorGeometry& geometry,
                                             const LinkShape& link_shape, JointLimits limits);

  int link_count() const { return link_count_; }
  const char* link_name(int i) const;
  const JointLimits& limits() const { return limits_; }
  sim::TwoDofDoorType type() const { return type_; }

  // Link boxes at q, each grown by `inflation` [m] on every face (a box that holds every point
  // within `inflation` of the link).
  Boxes At(const Eigen::Vector2d& q, double inflation = 0.0) const;

  // [m per unit of joint-space distance] No link point moves farther than lipschitz() |dq| for a
  // straight joint-space step dq: |dp| <= r1 |dq1| + r2 |dq2| <= sqrt(r1^2 + r2^2) |dq|, with r
  // the largest lever of any link point about each joint (1 for the PSD's prismatic slider).
  double lipschitz() const { return lipschitz_; }

 private:
  DoorLinks() = default;

  sim::TwoDofDoorType type_ = sim::TwoDofDoorType::kTwoLink;
  std::shared_ptr<const sim::TwoDofDynamics> dynamics_;
  Eigen::Vector3d plane_origin_ = Eigen::Vector3d::Zero();
  Eigen::Matrix2d plane_axes_ = Eigen::Matrix2d::Identity();
  Eigen::Vector3d door_center_ = Eigen::Vector3d::Zero();  // door frame
  Eigen::Vector3d door_half_ = Eigen::Vector3d::Zero();
  double link_length_ = 0.0;
  LinkShape link_shape_;
  JointLimits limits_;
  int link_count_ = 1;
  double lipschitz_ = 0.0;
};

}  // namespace activedoor::planning
