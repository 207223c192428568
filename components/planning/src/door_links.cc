#include "activedoor/planning/door_links.h"

#include <cmath>
#include <numbers>
#include <sstream>

#include "activedoor/sim/pivotable_sliding_door.h"
#include "activedoor/sim/two_link_door.h"

namespace activedoor::planning {
namespace {

// [rad] or [m] A state exactly on a limit (the TLD's parallel-open goal q2 = -q1) is inside.
constexpr double kLimitTolerance = 1e-9;

Eigen::Vector3d Lift(const Eigen::Vector3d& origin, const Eigen::Matrix2d& axes,
                     const Eigen::Vector2d& p) {
  const Eigen::Vector2d xy = axes * p;
  return origin + Eigen::Vector3d(xy.x(), xy.y(), 0.0);
}

// A box from `a` to `b` (car frame, same height) with the given cross-section.
LinkBox Bar(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const LinkShape& shape,
            double inflation) {
  const Eigen::Vector3d along = b - a;
  const double length = along.norm();
  const Eigen::Vector3d x =
      length > 0.0 ? Eigen::Vector3d(along / length) : Eigen::Vector3d::UnitX();
  const Eigen::Vector3d z = Eigen::Vector3d::UnitZ();
  LinkBox box;
  box.pose.linear().col(0) = x;
  box.pose.linear().col(1) = z.cross(x);
  box.pose.linear().col(2) = z;
  box.pose.translation() = 0.5 * (a + b);
  box.half_extents = Eigen::Vector3d(0.5 * length, 0.5 * shape.width, 0.5 * shape.height) +
                     Eigen::Vector3d::Constant(inflation);
  return box;
}

}  // namespace

std::string JointLimits::Violation(const Eigen::Vector2d& q) const {
  std::ostringstream out;
  for (int j = 0; j < 2; ++j) {
    if (!std::isfinite(q(j))) {
      out << "q" << j + 1 << " is not finite";
      return out.str();
    }
    if (q(j) < lower(j) - kLimitTolerance) {
      out << "q" << j + 1 << " = " << q(j) << " is below its lower limit " << lower(j);
      return out.str();
    }
    if (q(j) > upper(j) + kLimitTolerance) {
      out << "q" << j + 1 << " = " << q(j) << " is above its upper limit " << upper(j);
      return out.str();
    }
  }
  if (q2_at_least_minus_q1 && q(1) < -q(0) - kLimitTolerance) {
    out << "q2 = " << q(1) << " is below -q1 = " << -q(0)
        << " (the door would turn outward of parallel)";
  }
  return out.str();
}

JointLimits DefaultJointLimits(sim::TwoDofDoorType type) {
  JointLimits limits;
  if (type == sim::TwoDofDoorType::kTwoLink) {
    limits.lower = {0.0, -std::numbers::pi / 2};
    limits.upper = {std::numbers::pi / 2, 0.0};
    limits.q2_at_least_minus_q1 = true;
  } else {
    limits.lower = {-0.88, 0.0};
    limits.upper = {0.0, 1.38};
  }
  return limits;
}

runtime::Expected<DoorLinks> DoorLinks::Create(const sim::TwoDofDoorParams& params,
                                               const sim::DoorGeometry& geometry,
                                               const LinkShape& link_shape, JointLimits limits) {
  DoorLinks links;
  links.type_ = params.type;
  links.plane_origin_ = params.origin_in_car;
  links.plane_axes_ = params.axes_in_car;
  links.link_shape_ = link_shape;
  links.limits_ = limits;
  const Eigen::Vector3d lo = geometry.hull_min();
  const Eigen::Vector3d hi = geometry.hull_max();
  links.door_center_ = 0.5 * (lo + hi);
  links.door_half_ = 0.5 * (hi - lo);
  if ((links.door_half_.array() <= 0.0).any()) {
    return runtime::Error{"planning: the door hull of the geometry has no volume (extent " +
                          std::to_string(2 * links.door_half_.minCoeff()) + " m)"};
  }
  for (int j = 0; j < 2; ++j) {
    if (!(limits.lower(j) < limits.upper(j))) {
      return runtime::Error{"planning: joint limits of q" + std::to_string(j + 1) +
                            " are empty (lower " + std::to_string(limits.lower(j)) + " >= upper " +
                            std::to_string(limits.upper(j)) + ")"};
    }
  }
  // The largest in-plane lever of a door box corner about the hinge.
  const double door_lever = std::hypot(std::max(std::abs(lo.x()), std::abs(hi.x())),
                                       std::max(std::abs(lo.y()), std::abs(hi.y())));
  if (params.type == sim::TwoDofDoorType::kTwoLink) {
    if (!(params.tld.link_length > 0.0) || !(link_shape.width > 0.0) ||
        !(link_shape.height > 0.0)) {
      return runtime::Error{
          "planning: the two-link door needs a link length and a link "
          "cross-section > 0"};
    }
    links.dynamics_ = std::make_shared<sim::TwoLinkDoor>(params.tld);
    links.link_length_ = params.tld.link_length;
    links.link_count_ = 2;
    const double r1 = links.link_length_ + std::max(door_lever, 0.5 * link_shape.width);
    links.lipschitz_ = std::hypot(r1, door_lever);
  } else {
    links.dynamics_ = std::make_shared<sim::PivotableSlidingDoor>(params.psd);
    links.link_count_ = 1;
    links.lipschitz_ = std::hypot(1.0, door_lever);
  }
  return links;
}

const char* DoorLinks::link_name(int i) const {
  if (link_count_ == 2 && i == 0) return "link A";
  return "door";
}

DoorLinks::Boxes DoorLinks::At(const Eigen::Vector2d& q, double inflation) const {
  Boxes boxes;
  const Eigen::Vector2d hinge = dynamics_->DoorHinge(q);
  const Eigen::Vector3d hinge_car = Lift(plane_origin_, plane_axes_, hinge);
  const Eigen::Vector3d handle_car = Lift(plane_origin_, plane_axes_, dynamics_->HandlePosition(q));
  Eigen::Vector3d x = handle_car - hinge_car;
  x.normalize();
  const Eigen::Vector3d z = Eigen::Vector3d::UnitZ();
  Eigen::Matrix3d r;
  r.col(0) = x;
  r.col(1) = z.cross(x);
  r.col(2) = z;
  LinkBox& door = boxes[static_cast<std::size_t>(link_count_ - 1)];
  door.pose.linear() = r;
  door.pose.translation() = hinge_car + r * door_center_;
  door.half_extents = door_half_ + Eigen::Vector3d::Constant(inflation);
  if (link_count_ == 2) {
    boxes[0] = Bar(plane_origin_, hinge_car, link_shape_, inflation);
  }
  return boxes;
}

}  // namespace activedoor::planning
