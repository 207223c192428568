#include "activedoor/sim/runner/expectations.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <optional>

namespace activedoor::sim {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

std::string Format(const char* format, auto... values) {
  char buffer[256];
  std::snprintf(buffer, sizeof buffer, format, values...);
  return buffer;
}

// The sample where `value` is largest (or smallest, with sign -1).
template <class F>
const TraceSample* Extreme(const RunTrace& trace, F value, double sign = 1.0) {
  const TraceSample* best = nullptr;
  for (const TraceSample& s : trace.samples) {
    if (best == nullptr || sign * value(s) > sign * value(*best)) best = &s;
  }
  return best;
}

// Whether obstacle k of the trace is judged: one of the trace's, rigid, and the named one if a
// name is given.
bool Judged(const RunTrace& trace, int k, const std::string& name) {
  if (k < 0 || static_cast<std::size_t>(k) >= trace.obstacles.size()) return false;
  const TracedObstacle& o = trace.obstacles[static_cast<std::size_t>(k)];
  return o.rigid && (name.empty() || o.name == name);
}

// A trace that names obstacles without their per-step series cannot be judged per obstacle.
bool MissingSeries(const RunTrace& trace, ExpectationResult& r) {
  if (trace.obstacles.empty() || trace.PerObstacle()) return false;
  r.passed = false;
  r.measured = "the trace lacks the per-obstacle gaps and forces";
  return true;
}

// The closest the door came to the rigid obstacles, or to the named obstacle.
ExpectationResult Clearance(const RunTrace& trace, double limit, bool collision_only,
                            const std::string& name) {
  ExpectationResult r;
  const std::string what = name.empty() ? std::string("rigid obstacles") : "'" + name + "'";
  r.expectation = collision_only ? "no contact with " + what
                                 : Format("clearance to %s >= %.3f m", what.c_str(), limit);
  if (!name.empty() && MissingSeries(trace, r)) return r;
  std::optional<std::size_t> only;
  for (std::size_t k = 0; k < trace.obstacles.size() && trace.PerObstacle(); ++k) {
    if (trace.obstacles[k].name == name) only = k;
  }
  const auto gap = [&](std::size_t i) {
    return only ? trace.Gap(i, *only) : trace.samples[i].clearance;
  };
  std::size_t closest = 0;
  for (std::size_t i = 1; i < trace.samples.size(); ++i) {
    if (gap(i) < gap(closest)) closest = i;
  }
  if (trace.samples.empty() || !std::isfinite(gap(closest))) {
    r.measured = "no obstacle in reach";
    r.passed = true;
    return r;
  }
  const TraceSample& s = trace.samples[closest];
  r.measured = Format("closest %.4f m at t = %.3f s (phi = %.4f rad)", gap(closest), s.t, s.angle);
  r.passed = collision_only ? gap(closest) >= 0.0 : gap(closest) >= limit;
  return r;
}

ExpectationResult Latched(const RunTrace& trace, const Expectation& x) {
  ExpectationResult r;
  const bool want = x.value > 0.5;
  r.expectation = Format("door %s from t = %.2f s", want ? "latched" : "not latched", x.by);
  double first_wrong = -1.0;
  for (const TraceSample& s : trace.samples) {
    if (s.t >= x.by && s.latched != want) {
      first_wrong = s.t;
      break;
    }
  }
  r.passed = first_wrong < 0.0 && !trace.samples.empty();
  r.measured = r.passed ? std::string(want ? "latched throughout" : "never latched")
                        : Format("%s at t = %.3f s", want ? "not latched" : "latched", first_wrong);
  return r;
}

ExpectationResult ModeSequence(const RunTrace& trace, const Expectation& x) {
  ExpectationResult r;
  std::string wanted;
  for (const std::string& m : x.modes) wanted += (wanted.empty() ? "" : " -> ") + m;
  r.expectation = "modes in order " + wanted;
  std::string seen;
  std::size_t next = 0;
  for (const ModeChange& c : trace.modes) {
    seen += Format("%s%s@%.3f", seen.empty() ? "" : " -> ", ModeName(c.to), c.t);
    if (next < x.modes.size() && ModeName(c.to) == x.modes[next]) ++next;
  }
  r.passed = next == x.modes.size();
  r.measured = seen.empty() ? "no mode published" : seen;
  return r;
}

// The safe state after a fault: the hal's gate blocks (zero torque, brake) within `value`
// control cycles (the run's step), the drive — one command frame later — is off and braked by
// then plus one step, both stay so, and the door mode reaches SAFE_STATE. When the hal is not in
// step with the world (real time), the world sees it react up to one step late: one more step.
ExpectationResult SafeStateWithin(const RunTrace& trace, const Expectation& x) {
  ExpectationResult r;
  const std::size_t n = trace.samples.size();
  const double step =
      n < 2 ? 0.0 : (trace.samples.back().t - trace.samples.front().t) / static_cast<double>(n - 1);
  const double observation = trace.hal_in_step ? 0.0 : step;
  const double limit = x.value * step + observation;
  r.expectation = Format(
      "gate blocks within %g control cycles (%.4f s%s) of the first fault, drive off one frame "
      "later, then SAFE_STATE",
      x.value, limit, trace.hal_in_step ? "" : ", one step of it to see the hal's reaction");
  if (trace.fault_times.empty() || trace.samples.size() < 2) {
    r.measured = "no fault was injected";
    return r;
  }
  const double fault = trace.fault_times.front();
  double gate = -1.0;
  double off = -1.0;
  double safe_mode = -1.0;
  bool stayed = true;
  bool energised_before = false;  // the fault must hit a door under control to prove anything
  for (const TraceSample& s : trace.samples) {
    if (s.t < fault) {
      energised_before = !s.gate_blocked && s.drive_enabled;
      continue;
    }
    const bool drive_safe = !s.drive_enabled && !s.brake_released && s.drive_torque == 0.0;
    if (s.gate_blocked && gate < 0.0) gate = s.t;
    if (drive_safe && off < 0.0) off = s.t;
    if ((gate >= 0.0 && !s.gate_blocked) || (off >= 0.0 && !drive_safe)) stayed = false;
    if (s.mode == ModeFromName("SAFE_STATE") && safe_mode < 0.0) safe_mode = s.t;
  }
  // The gate's decision shows twice: in actuator_status over DDS and in the drive's safe command
  // on CAN. In real time the CAN frame may arrive a step before the DDS sample; the earlier of
  // the two times the decision. Samples are stamped at the end of their step, so a reaction in
  // the fault's own step shows `step` after it.
  const double decided = gate >= 0.0 && off >= 0.0 ? std::min(gate, off) : gate;
  const double gate_delay = decided - fault - step;
  const double off_delay = off - fault - step;
  // Delays are whole steps in lock-step; in real time the steps jitter: half a step of slack
  // tells the same cycles apart in both.
  const double slack = 0.5 * step;
  r.passed = energised_before && gate >= 0.0 && off >= 0.0 && gate_delay <= limit + slack &&
             off_delay <= limit + step + slack && stayed && safe_mode >= 0.0;
  if (!energised_before) {
    r.measured = "the drive was not energised when the fault came";
  } else if (gate < 0.0 || off < 0.0) {
    r.measured = gate < 0.0 ? "the gate never blocked" : "the drive never went off";
  } else {
    r.measured =
        Format("gate blocked after %.4f s, drive off after %.4f s%s; SAFE_STATE %s", gate_delay,
               off_delay, stayed ? "" : " (but re-energised later)",
               safe_mode < 0 ? "never entered" : Format("after %.4f s", safe_mode - fault).c_str());
  }
  return r;
}

// The run's step [s]: the mean spacing of its samples (0 with fewer than two).
double Step(const RunTrace& trace) {
  const std::size_t n = trace.samples.size();
  return n < 2 ? 0.0
               : (trace.samples.back().t - trace.samples.front().t) / static_cast<double>(n - 1);
}

// kPhiObsReactionDelay, plus what a run's control cycle (its step) takes beyond 1 ms.
double ReactionDelay(const RunTrace& trace) {
  return kPhiObsReactionDelay + std::max(0.0, Step(trace) - kControlCycle);
}

// The phi_obs in force at each sample as the stack may still be acting on it: the largest
// (`upper`) and smallest (`lower`) phi_obs the trace holds within [t - delay, t]. A sample's
// phi_obs <= 0 means none was published yet; a window without one gives +inf for both.
struct PhiObsInForce {
  std::vector<double> upper;
  std::vector<double> lower;
};

PhiObsInForce PhiObsWindow(const RunTrace& trace, double delay) {
  const std::vector<TraceSample>& v = trace.samples;
  PhiObsInForce w{std::vector<double>(v.size(), kInf), std::vector<double>(v.size(), kInf)};
  std::size_t first = 0;
  for (std::size_t i = 0; i < v.size(); ++i) {
    while (v[first].t < v[i].t - delay - 1e-9) ++first;
    double upper = -kInf;
    for (std::size_t j = first; j <= i; ++j) {
      if (v[j].phi_obs <= 0) continue;
      upper = std::max(upper, v[j].phi_obs);
      w.lower[i] = std::min(w.lower[i], v[j].phi_obs);
    }
    if (std::isfinite(upper)) w.upper[i] = upper;
  }
  return w;
}

// The door stays below the phi_obs in force (+ value) at every step.
ExpectationResult WithinPhiObs(const RunTrace& trace, const Expectation& x) {
  ExpectationResult r;
  const double delay = ReactionDelay(trace);
  r.expectation =
      Format("angle <= phi_obs in force (%.3f s reaction delay) + %.4f rad", delay, x.value);
  if (trace.samples.empty()) {
    r.measured = "no samples";
    return r;
  }
  const PhiObsInForce in_force = PhiObsWindow(trace, delay);
  double worst = -kInf;
  std::size_t at = 0;
  for (std::size_t i = 0; i < trace.samples.size(); ++i) {
    const double excess = trace.samples[i].angle - in_force.upper[i];
    if (excess > worst) {
      worst = excess;
      at = i;
    }
  }
  if (!std::isfinite(worst)) {
    r.measured = "no phi_obs published";
    r.passed = true;
    return r;
  }
  const TraceSample& s = trace.samples[at];
  r.measured = Format(
      "closest to or beyond phi_obs by %.4f rad at t = %.3f s (phi = %.4f rad, phi_obs in "
      "force %.4f rad)",
      worst, s.t, s.angle, in_force.upper[at]);
  r.passed = worst <= x.value;
  return r;
}

// An automatic opening stops at the limit in force: the smaller of the last AUTO_OPEN target
// and phi_obs. From the first AUTO_OPEN sample on the door never passes it by more than
// `value`; at the end of the run it lies no more than 1 deg short of the limit the opening
// ended with.
// A change of phi_obs counts only after the reaction delay, in the direction that leaves the
// stack time to follow it (upper bound for overshoot, lower bound for falling short).
ExpectationResult OpeningLimit(const RunTrace& trace, const Expectation& x) {
  ExpectationResult r;
  constexpr double kShort = 0.01745;  // [rad] 1 deg
  const double delay = ReactionDelay(trace);
  r.expectation = Format(
      "automatic opening stops at min(target, phi_obs in force, %.3f s reaction delay), "
      "overshoot <= %.4f rad, at most 1 deg short",
      delay, x.value);
  const int auto_open = ModeFromName("AUTO_OPEN");
  const PhiObsInForce in_force = PhiObsWindow(trace, delay);
  double target = kInf;
  double worst = -kInf;  // largest angle - limit
  std::size_t worst_at = 0;
  double end_limit = kInf;  // the limit when the opening ended (its last AUTO_OPEN sample)
  bool opened = false;
  for (std::size_t i = 0; i < trace.samples.size(); ++i) {
    const TraceSample& s = trace.samples[i];
    if (s.mode == auto_open) {
      opened = true;
      if (std::isfinite(s.target)) target = s.target;
      end_limit = std::min(target, in_force.lower[i]);
    }
    if (!opened) continue;
    const double limit = std::min(target, in_force.upper[i]);
    if (s.angle - limit > worst) {
      worst = s.angle - limit;
      worst_at = i;
    }
  }
  if (!opened || !std::isfinite(worst) || !std::isfinite(end_limit)) {
    r.measured =
        opened ? "neither a target nor phi_obs while opening" : "the door never was in AUTO_OPEN";
    return r;
  }
  const TraceSample& peak = trace.samples[worst_at];
  const double final_angle = trace.samples.back().angle;
  r.passed = worst <= x.value && final_angle >= end_limit - kShort;
  r.measured = Format(
      "largest overshoot %.4f rad = %.2f deg at t = %.3f s (phi = %.4f rad, limit %.4f rad); "
      "final %.4f rad, limit at the end of the opening %.4f rad (target %.4f)",
      worst, worst * 57.29578, peak.t, peak.angle, peak.angle - worst, final_angle, end_limit,
      target);
  return r;
}

ExpectationResult AngleDrift(const RunTrace& trace, const Expectation& x) {
  ExpectationResult r;
  r.expectation = Format("angle stays within %.4f rad of its value at t = %.2f s", x.value, x.by);
  const TraceSample* start = nullptr;
  double worst = 0.0;
  double at = 0.0;
  for (const TraceSample& s : trace.samples) {
    if (s.t < x.by) continue;
    if (start == nullptr) start = &s;
    if (std::abs(s.angle - start->angle) > worst) {
      worst = std::abs(s.angle - start->angle);
      at = s.t;
    }
  }
  if (start == nullptr) {
    r.measured = "the run ended before";
    return r;
  }
  r.passed = worst <= x.value;
  r.measured =
      Format("held at %.4f rad, largest drift %.5f rad at t = %.3f s", start->angle, worst, at);
  return r;
}

std::string Named(const std::string& name) {
  return name.empty() ? std::string("a rigid obstacle") : "'" + name + "'";
}

ExpectationResult MaxImpactSpeed(const RunTrace& trace, const Expectation& x) {
  ExpectationResult r;
  r.expectation =
      Format("door speed when it touches %s <= %.3f rad/s", Named(x.obstacle).c_str(), x.value);
  const Impact* worst = nullptr;
  int count = 0;
  for (const Impact& i : trace.impacts) {
    if (!Judged(trace, i.obstacle, x.obstacle)) continue;
    ++count;
    if (worst == nullptr || i.speed > worst->speed) worst = &i;
  }
  r.passed = worst == nullptr || worst->speed <= x.value;
  r.measured = worst == nullptr
                   ? std::string("never touched")
                   : Format("%d contact(s), fastest %.4f rad/s (%.3f m/s into '%s') at t = %.3f s",
                            count, worst->speed, worst->normal_speed,
                            trace.obstacles[static_cast<std::size_t>(worst->obstacle)].name.c_str(),
                            worst->t);
  return r;
}

// The force on the compliant obstacles (body parts), or on the named one.
ExpectationResult MaxClampingForce(const RunTrace& trace, const Expectation& x) {
  ExpectationResult r;
  r.expectation = x.obstacle.empty()
                      ? Format("clamping force <= %.1f N", x.value)
                      : Format("clamping force <= %.1f N on '%s'", x.value, x.obstacle.c_str());
  if (!x.obstacle.empty() && MissingSeries(trace, r)) return r;
  double f = 0.0;
  double at = 0.0;
  for (std::size_t i = 0; i < trace.samples.size(); ++i) {
    double here = trace.samples[i].clamping_force;
    if (!x.obstacle.empty()) {
      here = 0.0;
      for (std::size_t k = 0; k < trace.obstacles.size(); ++k) {
        if (trace.obstacles[k].name == x.obstacle) here = trace.Force(i, k);
      }
    }
    if (here > f) {
      f = here;
      at = trace.samples[i].t;
    }
  }
  r.measured = f > 0 ? Format("max %.1f N at t = %.3f s", f, at) : std::string("never clamped");
  r.passed = f <= x.value;
  return r;
}

ExpectationResult MaxContactForce(const RunTrace& trace, const Expectation& x) {
  ExpectationResult r;
  r.expectation = Format("contact force of %s <= %.1f N", Named(x.obstacle).c_str(), x.value);
  if (MissingSeries(trace, r)) return r;
  const std::size_t n = trace.obstacles.size();
  double worst = 0.0;
  double at = 0.0;
  std::size_t which = 0;
  for (std::size_t i = 0; i < trace.samples.size(); ++i) {
    for (std::size_t k = 0; k < n; ++k) {
      if (Judged(trace, static_cast<int>(k), x.obstacle) && trace.Force(i, k) > worst) {
        worst = trace.Force(i, k);
        at = trace.samples[i].t;
        which = k;
      }
    }
  }
  r.passed = worst <= x.value;
  r.measured = worst > 0 ? Format("max %.1f N from '%s' at t = %.3f s", worst,
                                  trace.obstacles[which].name.c_str(), at)
                         : std::string("never touched");
  return r;
}

}  // namespace

bool LatchingSpeed(const RunTrace& trace, double& speed, double& t) {
  for (std::size_t i = 1; i < trace.samples.size(); ++i) {
    if (trace.samples[i].latched && !trace.samples[i - 1].latched) {
      speed = -trace.samples[i - 1].velocity;
      t = trace.samples[i].t;
      return true;
    }
  }
  return false;
}

runtime::Expected<std::vector<ExpectationResult>> Evaluate(const Scenario& scenario,
                                                           const RunTrace& trace) {
  if (scenario.door.kind != DoorKind::kSwing) {
    return runtime::Error{scenario.file + ": door type " + ToString(scenario.door.kind) +
                          ": the run's trace holds a swing door; this runner cannot judge "
                          "its expectations (final_joints needs the two-DOF joints)"};
  }
  std::vector<ExpectationResult> results;
  const TraceSample last = trace.samples.empty() ? TraceSample{} : trace.samples.back();
  for (const Expectation& x : scenario.expectations) {
    ExpectationResult r;
    switch (x.kind) {
      case ExpectationKind::kNoCollision:
        r = Clearance(trace, 0.0, true, x.obstacle);
        break;
      case ExpectationKind::kMinClearance:
        r = Clearance(trace, x.value, false, x.obstacle);
        break;
      case ExpectationKind::kFinalAngle:
        r.expectation = Format("final angle in [%.3f, %.3f] rad", x.min, x.max);
        r.measured = Format("%.4f rad at t = %.3f s", last.angle, last.t);
        r.passed = !trace.samples.empty() && last.angle >= x.min && last.angle <= x.max;
        break;
      case ExpectationKind::kFinalJoints:
        // The loader gives final_joints to two-DOF doors only, refused above.
        return runtime::Error{scenario.file +
                              ": final_joints: a two-DOF expectation on a swing door"};
      case ExpectationKind::kLatched:
        r = Latched(trace, x);
        break;
      case ExpectationKind::kMaxClampingForce:
        r = MaxClampingForce(trace, x);
        break;
      case ExpectationKind::kMaxSpeed: {
        r.expectation = Format("|speed| <= %.3f rad/s", x.value);
        const TraceSample* s =
            Extreme(trace, [](const TraceSample& v) { return std::abs(v.velocity); });
        const double v = s ? std::abs(s->velocity) : 0.0;
        r.measured = Format("max %.4f rad/s at t = %.3f s", v, s ? s->t : 0.0);
        r.passed = v <= x.value;
        break;
      }
      case ExpectationKind::kMaxAngle: {
        r.expectation = Format("angle <= %.4f rad", x.value);
        const TraceSample* s = Extreme(trace, [](const TraceSample& v) { return v.angle; });
        const double a = s ? s->angle : -kInf;
        r.measured = Format("max %.4f rad at t = %.3f s", a, s ? s->t : 0.0);
        r.passed = a <= x.value;
        break;
      }
      case ExpectationKind::kModeSequence:
        r = ModeSequence(trace, x);
        break;
      case ExpectationKind::kLatchSpeed: {
        r.expectation = Format("latches closing at [%.3f, %.3f] rad/s", x.min, x.max);
        double v = 0.0;
        double t = 0.0;
        if (LatchingSpeed(trace, v, t)) {
          r.measured = Format("latched at %.4f rad/s, t = %.3f s", v, t);
          r.passed = v >= x.min && v <= x.max;
        } else {
          r.measured = "never latched";
        }
        break;
      }
      case ExpectationKind::kSafeStateWithin:
        r = SafeStateWithin(trace, x);
        break;
      case ExpectationKind::kOpeningLimit:
        r = OpeningLimit(trace, x);
        break;
      case ExpectationKind::kReachesSpeed: {
        r.expectation = Format("|speed| reaches %.3f rad/s", x.value);
        const TraceSample* s =
            Extreme(trace, [](const TraceSample& v) { return std::abs(v.velocity); });
        const double v = s ? std::abs(s->velocity) : 0.0;
        r.measured = Format("peak %.4f rad/s at t = %.3f s (phi = %.4f rad)", v, s ? s->t : 0.0,
                            s ? s->angle : 0.0);
        r.passed = v >= x.value;
        break;
      }
      case ExpectationKind::kAngleDrift:
        r = AngleDrift(trace, x);
        break;
      case ExpectationKind::kWithinPhiObs:
        r = WithinPhiObs(trace, x);
        break;
      case ExpectationKind::kMaxImpactSpeed:
        r = MaxImpactSpeed(trace, x);
        break;
      case ExpectationKind::kMaxContactForce:
        r = MaxContactForce(trace, x);
        break;
    }
    results.push_back(std::move(r));
  }
  return results;
}

}  // namespace activedoor::sim
