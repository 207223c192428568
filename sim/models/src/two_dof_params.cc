#include "activedoor/sim/two_dof_params.h"

#include <Eigen/LU>
#include <cmath>

#include "activedoor/sim/param_bounds.h"
#include "activedoor/sim/param_reader.h"

namespace activedoor::sim {
namespace {

// A rotational stop in rad, N*m/rad and N*m*s/rad, a linear one in m, N/m and N*s/m.
void ReadStop(ParamReader& r, const std::string& key, bool linear, JointStopParams& s) {
  namespace b = bounds;
  s.enabled = r.Flag(key + ".enabled", false);
  if (!s.enabled) {
    r.Skip(key);  // a disabled stop may keep its figures
    return;
  }
  const config::Quantity& position = linear ? b::kSliderStopPosition : b::kJointStopAngle;
  s.lower = r.Scalar(key + ".lower", position);
  s.upper = r.Scalar(key + ".upper", position);
  s.stiffness = r.Scalar(key + ".stiffness", linear ? b::kSliderStopStiffness : b::kStopStiffness);
  s.damping = r.Scalar(key + ".damping", linear ? b::kSliderStopDamping : b::kStopDamping);
  if (!(s.upper > s.lower)) r.Fail(key + ".upper", std::to_string(s.upper), "must be > lower");
}

runtime::Expected<TwoDofDoorParams> ParseFrom(ParamReader r) {
  namespace b = bounds;
  TwoDofDoorParams p;
  if (const std::string schema = r.Text("schema", ""); schema != "activedoor.sim.two_dof_door/1") {
    r.Fail("schema", schema.empty() ? "<missing>" : schema,
           "expected 'activedoor.sim.two_dof_door/1'");
  }
  p.name = r.Text("name", "");
  const std::string type = r.Text("type", "");
  bool linear_joint1 = false;
  if (type == "two_link") {
    p.type = TwoDofDoorType::kTwoLink;
    TwoLinkDoorParams& t = p.tld;
    t.link_mass = r.Scalar("link.mass", b::kLinkMass);
    t.link_length = r.Scalar("link.length", b::kLinkLength);
    t.link_inertia = r.Scalar("link.inertia", b::kLinkInertia);
    t.link_damping = r.Scalar("link.damping", b::kJointDamping);
    t.door_mass = r.Scalar("door.mass", b::kDoorMass);
    t.door_inertia = r.Scalar("door.inertia", b::kDoorInertia);
    t.door_cog_lever = r.Scalar("door.cog_lever", b::kDoorLever);
    t.handle_lever = r.Scalar("door.handle_lever", b::kDoorLever);
    t.door_damping = r.Scalar("door.damping", b::kJointDamping);
    if (r.ok() && !(t.door_inertia >= t.door_mass * t.door_cog_lever * t.door_cog_lever)) {
      r.Fail("door.inertia", std::to_string(t.door_inertia),
             "must be >= door.mass * door.cog_lever^2 (inertia about the hinge)");
    }
  } else if (type == "pivotable_sliding") {
    p.type = TwoDofDoorType::kPivotableSliding;
    linear_joint1 = true;
    PivotableSlidingDoorParams& s = p.psd;
    s.slider_mass = r.Scalar("slider.mass", b::kSliderMass);
    s.slider_damping = r.Scalar("slider.damping", b::kSliderDamping);
    s.door_mass = r.Scalar("door.mass", b::kDoorMass);
    s.door_inertia = r.Scalar("door.inertia", b::kDoorCentreInertia);
    s.cog_lever = r.Scalar("door.cog_lever", b::kDoorLever);
    s.handle_lever = r.Scalar("door.handle_lever", b::kDoorLever);
    s.door_damping = r.Scalar("door.damping", b::kJointDamping);
  } else {
    r.Fail("type", type.empty() ? "<missing>" : type, "expected two_link or pivotable_sliding");
  }
  p.actuator_time_constant[0] =
      r.Scalar("actuators.joint1.time_constant", b::kActuatorTimeConstant);
  p.actuator_limit[0] =
      r.Scalar("actuators.joint1.limit", linear_joint1 ? b::kActuatorForce : b::kActuatorTorque);
  p.actuator_time_constant[1] =
      r.Scalar("actuators.joint2.time_constant", b::kActuatorTimeConstant);
  p.actuator_limit[1] = r.Scalar("actuators.joint2.limit", b::kActuatorTorque);
  ReadStop(r, "stops.joint1", linear_joint1, p.stops[0]);
  ReadStop(r, "stops.joint2", false, p.stops[1]);
  const std::vector<double> origin = r.Vector("placement.origin", b::kCarPoint, 3);
  if (origin.size() == 3) p.origin_in_car = {origin[0], origin[1], origin[2]};
  const std::vector<double> axes = r.Vector("placement.axes", b::kAxisEntry, 4);
  if (axes.size() == 4) p.axes_in_car << axes[0], axes[1], axes[2], axes[3];
  p.max_substep = r.ScalarOr("integration.max_substep", b::kMaxSubstep, 2.5e-4);
  if (const runtime::Status s = r.Finish(); !s) return runtime::Error{s.message()};
  if (const runtime::Status s = Validate(p); !s) {
    r.Fail("placement.axes", "", s.message());
    return runtime::Error{r.Finish().message()};
  }
  return p;
}

}  // namespace

runtime::Status Validate(const TwoDofDoorParams& p) {
  const double det = p.axes_in_car.determinant();
  if (!((p.axes_in_car.transpose() * p.axes_in_car - Eigen::Matrix2d::Identity()).norm() < 1e-9 &&
        std::abs(std::abs(det) - 1.0) < 1e-9)) {
    return runtime::Error{"placement.axes must be orthonormal (a rotation or a mirror)"};
  }
  for (std::size_t i = 0; i < 2; ++i) {
    if (!(p.actuator_limit[i] > 0 && p.actuator_time_constant[i] >= 0)) {
      return runtime::Error{"actuators: limit > 0 and time_constant >= 0 required"};
    }
  }
  if (!(p.max_substep > 0)) return runtime::Error{"integration.max_substep must be > 0"};
  return runtime::Status::Ok();
}

runtime::Expected<TwoDofDoorParams> LoadTwoDofDoorParams(const std::string& path) {
  auto reader = ParamReader::Open(path);
  if (!reader) return runtime::Error{reader.message()};
  return ParseFrom(std::move(*reader));
}

runtime::Expected<TwoDofDoorParams> ParseTwoDofDoorParams(const std::string& yaml,
                                                          const std::string& name) {
  auto reader = ParamReader::Parse(yaml, name);
  if (!reader) return runtime::Error{reader.message()};
  return ParseFrom(std::move(*reader));
}

}  // namespace activedoor::sim
