#include "activedoor/sim/semi_active_damper.h"

#include "activedoor/sim/param_bounds.h"
#include "activedoor/sim/param_reader.h"

namespace activedoor::sim {

runtime::Expected<std::unique_ptr<SemiActiveDamper>> SemiActiveDamper::Create(
    const SemiActiveDamperParams& params) {
  if (!(params.time_constant >= 0) || !(params.max_torque > 0)) {
    return runtime::Error{"semi-active damper: time_constant >= 0 and max_torque > 0 required"};
  }
  return std::unique_ptr<SemiActiveDamper>(new SemiActiveDamper(params));
}

runtime::Expected<SemiActiveDamperParams> LoadSemiActiveDamperParams(const std::string& path) {
  auto reader = ParamReader::Open(path);
  if (!reader) return runtime::Error{reader.message()};
  ParamReader& r = *reader;
  if (const std::string schema = r.Text("schema", "");
      schema != "activedoor.sim.semi_active_damper/1") {
    r.Fail("schema", schema.empty() ? "<missing>" : schema,
           "expected 'activedoor.sim.semi_active_damper/1'");
  }
  SemiActiveDamperParams p;
  p.time_constant = r.Scalar("time_constant", bounds::kDamperTimeConstant);
  p.max_torque = r.Scalar("max_torque", bounds::kDamperTorque);
  if (const runtime::Status s = r.Finish(); !s) return runtime::Error{s.message()};
  return p;
}

}  // namespace activedoor::sim
