#include "activedoor/sim/swing_door_params.h"

#include <sstream>

#include "activedoor/sim/param_bounds.h"
#include "activedoor/sim/param_reader.h"

namespace activedoor::sim {
namespace {

std::string Num(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

Eigen::Vector3d Point(ParamReader& r, const std::string& key) {
  const std::vector<double> v = r.Vector(key, bounds::kCarPoint, 3);
  if (v.size() != 3) {
    if (r.ok()) r.Fail(key, "[" + std::to_string(v.size()) + " entries]", "expected [x, y, z]");
    return Eigen::Vector3d::Zero();
  }
  return {v[0], v[1], v[2]};
}

struct Problem {
  std::string field;  // dotted key as in the YAML file
  double value;
  std::string why;
};

class Problems {
 public:
  void Add(const std::string& field, double value, const std::string& why) {
    list_.push_back({field, value, why});
  }
  const std::vector<Problem>& list() const { return list_; }

 private:
  std::vector<Problem> list_;
};

void Check(const SwingDoorParams& p, Problems& bad);

void Check(const SwingDoorParams& p, Problems& bad) {
  if (!(p.mass > 0)) bad.Add("mass", p.mass, "must be > 0");
  const Eigen::Vector3d axis = p.hinge_upper - p.hinge_lower;
  if (!(axis.norm() > 1e-3)) {
    bad.Add("hinge", axis.norm(), "upper and lower hinge points must be apart");
  } else {
    const Eigen::Vector3d a = axis.normalized();
    const Eigen::Vector3d rel = p.cog - p.hinge_lower;
    const double lever = (rel - rel.dot(a) * a).norm();
    // Parallel-axis theorem: the inertia about the hinge is at least m l_CG^2.
    if (!(p.inertia >= p.mass * lever * lever)) {
      bad.Add("inertia", p.inertia,
              "must be >= mass * l_CG^2 = " + Num(p.mass * lever * lever) + " (parallel axis)");
    }
  }
  if (!(p.friction.dynamic_torque >= 0)) {
    bad.Add("friction.dynamic", p.friction.dynamic_torque, "must be >= 0");
  }
  if (!(p.friction.static_torque >= p.friction.dynamic_torque)) {
    bad.Add("friction.static", p.friction.static_torque, "must be >= friction.dynamic");
  }
  const auto& d = p.detent;
  if (d.angle.size() < 2 || d.torque_opening.size() != d.angle.size() ||
      d.torque_closing.size() != d.angle.size()) {
    bad.Add("detent.angle", static_cast<double>(d.angle.size()),
            "needs >= 2 breakpoints and one opening and one closing torque per breakpoint");
  } else {
    for (std::size_t i = 0; i < d.angle.size(); ++i) {
      if (i > 0 && !(d.angle[i] > d.angle[i - 1])) {
        bad.Add("detent.angle[" + std::to_string(i) + "]", d.angle[i], "must increase strictly");
      }
      if (d.torque_closing[i] < d.torque_opening[i]) {
        bad.Add("detent.torque_closing[" + std::to_string(i) + "]", d.torque_closing[i],
                "must be >= torque_opening (the difference is the detent's friction)");
      }
    }
  }
  const auto& v = p.ventilation;
  if (v.enabled) {
    if (!(v.area >= 0)) bad.Add("ventilation.area", v.area, "must be >= 0");
    if (!(v.lever >= 0)) bad.Add("ventilation.lever", v.lever, "must be >= 0");
    if (v.speed.size() < 2 || v.angle.size() < 2 ||
        v.pressure.size() != v.speed.size() * v.angle.size()) {
      bad.Add("ventilation.pressure", static_cast<double>(v.pressure.size()),
              "needs speed.size() * angle.size() entries (rows: speed)");
    } else {
      for (std::size_t i = 0; i < v.speed.size(); ++i) {
        for (std::size_t j = 0; j < v.angle.size(); ++j) {
          const double pij = v.pressure[i * v.angle.size() + j];
          if (pij * v.speed[i] > 0) {
            bad.Add("ventilation.pressure[" + std::to_string(i * v.angle.size() + j) + "]", pij,
                    "must oppose the motion (p * speed <= 0)");
          }
        }
      }
    }
  }
  if (!(p.packing.contact_angle > p.latch.angle)) {
    bad.Add("packing.contact_angle", p.packing.contact_angle, "must be > latch.angle");
  }
  if (!(p.packing.full_torque >= 0)) {
    bad.Add("packing.full_torque", p.packing.full_torque, "must be >= 0");
  }
  if (!(p.packing.exponent >= 1)) bad.Add("packing.exponent", p.packing.exponent, "must be >= 1");
  if (!(p.packing.speed_factor >= 0)) {
    bad.Add("packing.speed_factor", p.packing.speed_factor, "must be >= 0");
  }
  if (!(p.end_stop.max_angle > p.packing.contact_angle)) {
    bad.Add("end_stop.max_angle", p.end_stop.max_angle, "must be > packing.contact_angle");
  }
  if (!(p.end_stop.stiffness >= 0)) {
    bad.Add("end_stop.stiffness", p.end_stop.stiffness, "must be >= 0");
  }
  if (!(p.end_stop.damping >= 0)) bad.Add("end_stop.damping", p.end_stop.damping, "must be >= 0");
  if (!(p.internal_torque_scale >= 0)) {
    bad.Add("internal_torque_scale", p.internal_torque_scale, "must be >= 0");
  }
  if (!(p.max_substep > 0 && p.max_substep <= 1e-2)) {
    bad.Add("integration.max_substep", p.max_substep, "must be in (0, 0.01] s");
  }
}

runtime::Expected<SwingDoorParams> ParseFrom(ParamReader r) {
  namespace b = bounds;
  SwingDoorParams p;
  const std::string schema = r.Text("schema", "");
  if (schema != "activedoor.sim.swing_door/1") {
    r.Fail("schema", schema.empty() ? "<missing>" : schema,
           "expected 'activedoor.sim.swing_door/1'");
  }
  p.name = r.Text("name", "");
  p.mass = r.Scalar("mass", b::kDoorMass);
  p.inertia = r.Scalar("inertia", b::kDoorInertia);
  p.hinge_lower = Point(r, "hinge.lower");
  p.hinge_upper = Point(r, "hinge.upper");
  p.cog = Point(r, "cog");
  p.outer_handle_lever = r.Scalar("handles.outer_lever", b::kDoorLever);
  p.inner_handle_lever = r.Scalar("handles.inner_lever", b::kDoorLever);
  p.friction.static_torque = r.Scalar("friction.static", b::kFrictionTorque);
  p.friction.dynamic_torque = r.Scalar("friction.dynamic", b::kFrictionTorque);
  p.detent.angle = r.Vector("detent.angle", b::kDoorAngle, 2);
  p.detent.torque_opening = r.Vector("detent.torque_opening", b::kDetentTorque, 2);
  p.detent.torque_closing = r.Vector("detent.torque_closing", b::kDetentTorque, 2);
  p.ventilation.enabled = r.Flag("ventilation.enabled", true);
  if (p.ventilation.enabled) {
    p.ventilation.area = r.Scalar("ventilation.area", b::kVentilationArea);
    p.ventilation.lever = r.Scalar("ventilation.lever", b::kDoorLeverOrZero);
    p.ventilation.speed = r.Vector("ventilation.speed", b::kDoorSpeed, 2);
    p.ventilation.angle = r.Vector("ventilation.angle", b::kDoorAngle, 2);
    p.ventilation.pressure = r.Vector("ventilation.pressure", b::kCabinPressure, 4);
  } else {
    r.Skip("ventilation");  // a disabled ventilation may keep its tables
  }
  p.packing.contact_angle = r.Scalar("packing.contact_angle", b::kOpeningAngle);
  p.packing.full_torque = r.Scalar("packing.full_torque", b::kPackingTorque);
  p.packing.exponent = r.Scalar("packing.exponent", b::kPackingExponent);
  p.packing.speed_factor = r.Scalar("packing.speed_factor", b::kPackingSpeedFactor);
  p.end_stop.max_angle = r.Scalar("end_stop.max_angle", b::kOpeningAngle);
  p.end_stop.stiffness = r.Scalar("end_stop.stiffness", b::kStopStiffness);
  p.end_stop.damping = r.Scalar("end_stop.damping", b::kStopDamping);
  p.latch.enabled = r.Flag("latch.enabled", true);
  p.latch.angle = r.ScalarOr("latch.angle", b::kDoorAngle, 0.0);
  p.internal_torque_scale = r.ScalarOr("internal_torque_scale", b::kInternalTorqueScale, 1.0);
  p.max_substep = r.ScalarOr("integration.max_substep", b::kMaxSubstep, 2.5e-4);
  if (const runtime::Status s = r.Finish(); !s) return runtime::Error{s.message()};
  Problems bad;
  Check(p, bad);
  for (const Problem& e : bad.list()) r.Fail(e.field, Num(e.value), e.why);
  if (const runtime::Status s = r.Finish(); !s) return runtime::Error{s.message()};
  return p;
}

}  // namespace

runtime::Status Validate(const SwingDoorParams& p) {
  Problems bad;
  Check(p, bad);
  std::string text;
  for (const Problem& e : bad.list()) {
    if (!text.empty()) text += '\n';
    text += e.field + ": " + Num(e.value) + ": " + e.why;
  }
  return text.empty() ? runtime::Status::Ok() : runtime::Status(runtime::Error{text});
}

runtime::Expected<SwingDoorParams> LoadSwingDoorParams(const std::string& path) {
  auto reader = ParamReader::Open(path);
  if (!reader) return runtime::Error{reader.message()};
  return ParseFrom(std::move(*reader));
}

runtime::Expected<SwingDoorParams> ParseSwingDoorParams(const std::string& yaml,
                                                        const std::string& name) {
  auto reader = ParamReader::Parse(yaml, name);
  if (!reader) return runtime::Error{reader.message()};
  return ParseFrom(std::move(*reader));
}

}  // namespace activedoor::sim
