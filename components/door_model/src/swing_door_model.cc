#include "activedoor/door_model/swing_door_model.h"

#include <Eigen/Geometry>
#include <cmath>

namespace activedoor::door_model {

SwingDoorModel::SwingDoorModel(const SwingDoorModelParams& params) : params_(params) {
  const Eigen::Vector3d axis = (params.hinge_upper - params.hinge_lower).normalized();
  const Eigen::Vector3d rel = params.cog - params.hinge_lower;
  const Eigen::Vector3d perp = rel - rel.dot(axis) * axis;
  lever_ = perp.norm();
  e1_ = perp / lever_;
  e2_ = -axis.cross(e1_);
}

Eigen::Vector2d SwingDoorModel::GravityInDoorPlane(const Inclination& v) const {
  // Pitch first, then roll, as the inclination sensor in the car's horizontal plane reports.
  const Eigen::Vector3d g = kGravity * Eigen::Vector3d(-std::sin(v.pitch),
                                                       -std::cos(v.pitch) * std::sin(v.roll),
                                                       -std::cos(v.pitch) * std::cos(v.roll));
  return {g.dot(e1_), g.dot(e2_)};
}

double SwingDoorModel::TangentialGravity(double phi, const Inclination& v) const {
  const Eigen::Vector2d g = GravityInDoorPlane(v);
  return g.y() * std::cos(phi) - g.x() * std::sin(phi);
}

double SwingDoorModel::TangentialGravitySlope(double phi, const Inclination& v) const {
  const Eigen::Vector2d g = GravityInDoorPlane(v);
  return -g.y() * std::sin(phi) - g.x() * std::cos(phi);
}

double SwingDoorModel::GravityTorque(double phi, const Inclination& v) const {
  return params_.mass * lever_ * TangentialGravity(phi, v);
}

double SwingDoorModel::GravityTorqueSlope(double phi, const Inclination& v) const {
  return params_.mass * lever_ * TangentialGravitySlope(phi, v);
}

double SwingDoorModel::AccelerometerReading(double phi, double phi_ddot,
                                            const Inclination& v) const {
  return params_.accelerometer_lever * phi_ddot - TangentialGravity(phi, v);
}

}  // namespace activedoor::door_model
