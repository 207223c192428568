// The rate at which the collision-free bound phi_obs moves. A moving obstacle (a person walking
// beside the door, 3.3.1: static or pedestrian-speed objects) makes the collision check publish
// a new phi_obs every refresh (100 ms in the simulator), in steps of a few mrad that carry its
// angular resolution (2 mrad). The rate is the slope between the first and the last step within
// `window`: over 0.5 s the steps' 2 mrad of quantisation make +-4 mrad/s. With fewer than
// kMinSteps steps in the window the bound counts as standing (rate 0): two steps alone would
// give the quantisation of one step as the rate (+-25 % at 0.1 rad/s).
#pragma once

#include <array>
#include <cstddef>

namespace activedoor::motion_control {

class BoundRateEstimator {
 public:
  static constexpr std::size_t kMinSteps = 3;
  static constexpr std::size_t kCapacity = 32;

  explicit BoundRateEstimator(double window = 0.5) : window_(window) {}

  // The bound [rad] at `time` [s], once per control cycle; a non-finite bound (no obstacle)
  // forgets the history. A change of the value is a step.
  void Update(double time, double bound);
  void Reset();

  // [rad/s] the slope over the steps within the window; 0 with fewer than kMinSteps.
  double rate() const { return rate_; }
  // [s] mean time between the steps within the window; 0 with fewer than kMinSteps.
  double refresh_interval() const { return interval_; }
  double window() const { return window_; }

 private:
  struct Step {
    double time = 0.0;
    double bound = 0.0;
  };
  const Step& At(std::size_t i) const { return steps_[(first_ + i) % kCapacity]; }
  void Recompute();

  double window_;  // [s]
  bool have_value_ = false;
  double value_ = 0.0;  // [rad] the bound as last seen
  std::array<Step, kCapacity> steps_{};
  std::size_t first_ = 0;
  std::size_t count_ = 0;
  double rate_ = 0.0;
  double interval_ = 0.0;
};

}  // namespace activedoor::motion_control
