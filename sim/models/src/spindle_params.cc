#include "activedoor/sim/spindle_params.h"

#include <cmath>

#include "activedoor/sim/param_bounds.h"
#include "activedoor/sim/param_reader.h"

namespace activedoor::sim {
namespace {

runtime::Expected<SpindleParams> ParseFrom(ParamReader r) {
  namespace b = bounds;
  SpindleParams p;
  if (const std::string schema = r.Text("schema", ""); schema != "activedoor.sim.spindle/1") {
    r.Fail("schema", schema.empty() ? "<missing>" : schema, "expected 'activedoor.sim.spindle/1'");
  }
  p.la = r.Scalar("kinematics.la", b::kSpindleLink);
  p.lc = r.Scalar("kinematics.lc", b::kSpindleLink);
  p.lm = r.Scalar("kinematics.lm", b::kSpindleLink);
  p.ratio = r.Scalar("drive.ratio", b::kSpindleRatio);
  p.torque_constant = r.Scalar("drive.torque_constant", b::kTorqueConstant);
  p.efficiency_motoring = r.Scalar("drive.efficiency_motoring", b::kEfficiency);
  p.efficiency_generating = r.Scalar("drive.efficiency_generating", b::kEfficiency);
  p.efficiency_blend_speed = r.Scalar("drive.efficiency_blend_speed", b::kBlendSpeed);
  p.current_limit = r.Scalar("drive.current_limit", b::kCurrentLimit);
  p.rotor_inertia = r.Scalar("drive.rotor_inertia", b::kRotorInertia);
  p.coulomb_friction = r.Scalar("friction.coulomb", b::kRodFriction);
  p.viscous_friction = r.Scalar("friction.viscous", b::kRodViscousFriction);
  p.backlash = r.ScalarOr("backlash", b::kBacklash, 0.0);
  p.encoder_counts_per_rev = r.Scalar("encoder.counts_per_rev", b::kEncoderCounts);
  if (const runtime::Status s = r.Finish(); !s) return runtime::Error{s.message()};
  if (const runtime::Status s = Validate(p); !s) {
    r.Fail("kinematics.lm", std::to_string(p.lm), s.message());
    return runtime::Error{r.Finish().message()};
  }
  return p;
}

}  // namespace

runtime::Status Validate(const SpindleParams& p) {
  if (!(p.la > 0 && p.lc > 0 && p.lm > std::abs(p.la - p.lc) && p.lm < p.la + p.lc)) {
    return runtime::Error{"kinematics: |la - lc| < lm < la + lc required (triangle A-B-C)"};
  }
  if (!(p.ratio > 0 && p.torque_constant > 0 && p.current_limit > 0)) {
    return runtime::Error{"drive: ratio, torque_constant and current_limit must be > 0"};
  }
  if (!(p.efficiency_motoring > 0 && p.efficiency_motoring <= 1 && p.efficiency_generating > 0 &&
        p.efficiency_generating <= 1)) {
    return runtime::Error{"drive: efficiencies must be in (0, 1]"};
  }
  if (!(p.efficiency_blend_speed > 0)) {
    return runtime::Error{"drive: efficiency_blend_speed must be > 0"};
  }
  if (!(p.coulomb_friction >= 0 && p.viscous_friction >= 0 && p.rotor_inertia >= 0 &&
        p.backlash >= 0)) {
    return runtime::Error{"friction, rotor_inertia and backlash must be >= 0"};
  }
  if (p.backlash > 0 && !(p.viscous_friction > 0)) {
    return runtime::Error{"backlash > 0 needs friction.viscous > 0 (the free drive's speed)"};
  }
  return runtime::Status::Ok();
}

runtime::Expected<SpindleParams> LoadSpindleParams(const std::string& path) {
  auto reader = ParamReader::Open(path);
  if (!reader) return runtime::Error{reader.message()};
  return ParseFrom(std::move(*reader));
}

runtime::Expected<SpindleParams> ParseSpindleParams(const std::string& yaml,
                                                    const std::string& name) {
  auto reader = ParamReader::Parse(yaml, name);
  if (!reader) return runtime::Error{reader.message()};
  return ParseFrom(std::move(*reader));
}

}  // namespace activedoor::sim
