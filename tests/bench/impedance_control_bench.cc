// Cost of one cycle of the full impedance law (ImpedanceController::Step: feed-forward, door
// stop, synthetic damping, notch, locking support, scheme, limit, expected motor current) for
// each of the four schemes. The inputs replay a door swinging between the lock zone and an
// obstacle with rests in between, so every module of the impedance is exercised. Prints
// median, p99 and max of single steps and the ratio of each scheme's median to the open-loop
// law's, measured in the same run. A benchmark reports, it does not assert.
//
//   impedance_control_bench [--steps N]
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <vector>

#include "activedoor/impedance_control/impedance_controller.h"

namespace {

using activedoor::impedance_control::ControllerInput;
using activedoor::impedance_control::FindUserProfile;
using activedoor::impedance_control::ImpedanceController;
using activedoor::impedance_control::ImpedanceControllerParams;
using activedoor::impedance_control::Scheme;

constexpr double kDt = 1e-3;

struct Figures {
  double median_ns, p99_ns, max_ns;
};

// 4 s swing 0.05 .. 0.95 rad, 1 s rest, repeated; obstacle at 0.9 rad, 5 deg roll.
std::vector<ControllerInput> Inputs(int steps) {
  std::vector<ControllerInput> in(static_cast<std::size_t>(steps));
  for (int i = 0; i < steps; ++i) {
    const double t = std::fmod(i * kDt, 5.0);
    const double w = 2.0 * 3.14159265358979 / 4.0;
    const bool rest = t >= 4.0;
    ControllerInput& x = in[static_cast<std::size_t>(i)];
    x.state.position = rest ? 0.5 : 0.5 - 0.45 * std::cos(w * t);
    x.state.velocity = rest ? 0.0 : 0.45 * w * std::sin(w * t);
    x.state.acceleration = rest ? 0.0 : 0.45 * w * w * std::cos(w * t);
    x.state.inclination = {.pitch = 0.0, .roll = 5.0 * 3.14159265358979 / 180.0};
    x.obstacle_position = 0.9;
    x.external_torque = rest ? 0.0 : 10.0 * std::sin(w * t);
    x.measured_actuator_torque = 0.0;
    x.dt = kDt;
  }
  return in;
}

Figures Time(Scheme scheme, const std::vector<ControllerInput>& inputs) {
  ImpedanceControllerParams params;
  params.scheme = scheme;
  const activedoor::door_model::SwingDoorModel model;
  ImpedanceController controller(model, params, *FindUserProfile("default"));
  std::vector<double> ns(inputs.size());
  double sink = 0.0;
  double previous = 0.0;
  for (std::size_t i = 0; i < inputs.size(); ++i) {
    ControllerInput in = inputs[i];
    in.measured_actuator_torque = previous;
    const auto t0 = std::chrono::steady_clock::now();
    const double torque = controller.Step(in).torque;
    const auto t1 = std::chrono::steady_clock::now();
    ns[i] = std::chrono::duration<double, std::nano>(t1 - t0).count();
    previous = torque;
    sink += torque;
  }
  if (sink == 12345.678) std::puts("");  // keep the work observable
  std::sort(ns.begin(), ns.end());
  const auto at = [&](double q) {
    return ns[static_cast<std::size_t>(q * static_cast<double>(ns.size() - 1))];
  };
  return {at(0.5), at(0.99), ns.back()};
}

}  // namespace

int main(int argc, char** argv) {
  int steps = 200000;
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--steps") == 0 && i + 1 < argc) {
      steps = std::max(1000, std::atoi(argv[++i]));
    } else {
      std::fprintf(stderr, "usage: %s [--steps N]\n", argv[0]);
      return 2;
    }
  }
  const std::vector<ControllerInput> inputs = Inputs(steps);
  std::printf("impedance law, one 1 kHz cycle, %d steps (clock read ~20 ns included)\n", steps);
  const Figures base = Time(Scheme::kOpenLoopForce, inputs);
  for (Scheme s : {Scheme::kOpenLoopForce, Scheme::kForceFeedbackPd,
                   Scheme::kPositionBasedForceFeedback, Scheme::kPositionBasedForceObserver}) {
    const Figures f = s == Scheme::kOpenLoopForce ? base : Time(s, inputs);
    std::printf("%-32s median %6.0f ns  p99 %6.0f ns  max %8.0f ns  median / open loop %.2f\n",
                ToString(s), f.median_ns, f.p99_ns, f.max_ns, f.median_ns / base.median_ns);
  }
  return 0;
}
