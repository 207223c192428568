// Door state estimation: the EKF against the classic baseline on the same recorded swing.
//
// Record: the simulator's detailed 1-DOF door (detent, friction, ventilation) guided by the
// virtual hand (5 Hz force bandwidth, up to 1.5 rad/s) through 1.0 -> 0.3 -> 0.9 -> 0.45 rad,
// 8 s at 1 kHz, sensors with their noise (potentiometer 3.06e-8 rad^2 + 0.06 deg steps,
// encoder 480 counts/motor turn behind a 100:1 gear, accelerometer 5.63e-5 m^2/s^4 with 20 Hz
// bandwidth), car inclined by 5 deg roll, read by the inclination sensor (0.1 deg noise, 10 Hz)
// and low-passed as door.state_estimation does.
// Baseline: finite difference of the potentiometer, then a 3rd-order Butterworth low-pass
// (bilinear transform with pre-warping, designed below); its cut-off is swept and the one with
// the smallest RMS error is the baseline.
// Prints RMS velocity error of both, their ratio, the lag of each (the time shift of the truth
// that minimises the RMS error), and the EKF's cost per update (median/p99/max). Since the EKF
// also has the encoder (8x finer than the potentiometer), it prints the like-for-like pairs
// too: the Butterworth on the encoder's difference, and the EKF without the encoder.
//
//   state_estimation_bench [--repeats N] [--sweep]   (--sweep: also the process-noise sweep)
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <numbers>
#include <utility>
#include <vector>

#include "activedoor/state_estimation/door_ekf.h"
#include "activedoor/state_estimation/inclination_filter.h"
#include "simulated_swing.h"

namespace {

using activedoor::door_model::SwingDoorModel;
using activedoor::state_estimation::DoorEkf;
using activedoor::state_estimation::DoorEkfParams;
using activedoor::state_estimation::InclinationFilter;
using activedoor::state_estimation::test_support::MatchingEkfParams;
using activedoor::state_estimation::test_support::SimulateSwing;
using activedoor::state_estimation::test_support::SwingSample;
using activedoor::state_estimation::test_support::SwingSpec;

constexpr double kDt = 1e-3;
constexpr std::size_t kSettle = 500;  // [samples] errors count from 0.5 s on

// y = b0 x + b1 x1 + b2 x2 - a1 y1 - a2 y2 (direct form I; a0 normalised to 1).
struct Biquad {
  double b0 = 0, b1 = 0, b2 = 0, a1 = 0, a2 = 0;
  double x1 = 0, x2 = 0, y1 = 0, y2 = 0;
  double Step(double x) {
    const double y = b0 * x + b1 * x1 + b2 * x2 - a1 * y1 - a2 * y2;
    x2 = x1;
    x1 = x;
    y2 = y1;
    y1 = y;
    return y;
  }
};

// 3rd-order Butterworth low-pass: analog prototype 1/((s + 1)(s^2 + s + 1)) scaled to the
// pre-warped cut-off wc = 2 fs tan(pi fc / fs), bilinear s = 2 fs (1 - z^-1)/(1 + z^-1); one
// first-order and one second-order section.
class Butterworth3 {
 public:
  Butterworth3(double cutoff_hz, double sample_hz) {
    const double k = 2.0 * sample_hz;
    const double wc = k * std::tan(std::numbers::pi * cutoff_hz / sample_hz);
    first_.b0 = first_.b1 = wc / (k + wc);
    first_.a1 = (wc - k) / (k + wc);
    const double a0 = k * k + wc * k + wc * wc;
    second_.b0 = wc * wc / a0;
    second_.b1 = 2.0 * second_.b0;
    second_.b2 = second_.b0;
    second_.a1 = 2.0 * (wc * wc - k * k) / a0;
    second_.a2 = (k * k - wc * k + wc * wc) / a0;
  }
  double Step(double x) { return second_.Step(first_.Step(x)); }

 private:
  Biquad first_;
  Biquad second_;
};

struct Accuracy {
  double rms = 0.0;  // [rad/s] against the truth at the same instant
  double lag = 0.0;  // [s] shift of the truth that minimises the RMS error
  double rms_at_lag = 0.0;
};

double RmsShifted(const std::vector<double>& est, const std::vector<SwingSample>& rec,
                  double shift) {
  // Compare est[k] with the truth at t_k - shift (linear interpolation).
  const double steps = shift / kDt;
  const auto whole = static_cast<std::size_t>(std::floor(steps));
  const double frac = steps - static_cast<double>(whole);
  double sum = 0.0;
  std::size_t n = 0;
  for (std::size_t k = kSettle + whole + 1; k < est.size(); ++k) {
    const double truth =
        (1.0 - frac) * rec[k - whole].velocity + frac * rec[k - whole - 1].velocity;
    sum += (est[k] - truth) * (est[k] - truth);
    ++n;
  }
  return std::sqrt(sum / static_cast<double>(n));
}

Accuracy Assess(const std::vector<double>& est, const std::vector<SwingSample>& rec) {
  Accuracy a;
  a.rms = RmsShifted(est, rec, 0.0);
  a.rms_at_lag = a.rms;
  for (double shift = -0.01; shift <= 0.1; shift += 1e-4) {
    const double r = RmsShifted(est, rec, shift);
    if (r < a.rms_at_lag) {
      a.rms_at_lag = r;
      a.lag = shift;
    }
  }
  return a;
}

// measured_inclination: the inclination sensor's 10 Hz reading through door.state_estimation's
// low-pass (0.5 s), as behind the hal; else the true inclination.
std::vector<double> EkfVelocity(const std::vector<SwingSample>& rec, const DoorEkfParams& p,
                                bool measured_inclination = true) {
  DoorEkf ekf(p, SwingDoorModel{});
  InclinationFilter inclination(0.5);
  std::vector<double> v;
  v.reserve(rec.size());
  for (const SwingSample& s : rec) {
    auto z = s.measurement;
    if (measured_inclination) {
      inclination.Update(s.stamp_ns, s.inclination_reading);
      z.inclination = inclination.value();
    }
    ekf.Step(s.stamp_ns, z);
    v.push_back(ekf.velocity());
  }
  return v;
}

// Finite difference of the potentiometer (or, for comparison, the encoder) through the
// Butterworth; the door starts at rest, so the filter starts from zero.
std::vector<double> ButterworthVelocity(const std::vector<SwingSample>& rec, double cutoff,
                                        bool encoder = false) {
  Butterworth3 filter(cutoff, 1.0 / kDt);
  std::vector<double> v;
  v.reserve(rec.size());
  const auto angle = [encoder](const SwingSample& s) {
    return encoder ? *s.measurement.encoder : *s.measurement.potentiometer;
  };
  double previous = angle(rec.front());
  for (const SwingSample& s : rec) {
    v.push_back(filter.Step((angle(s) - previous) / kDt));
    previous = angle(s);
  }
  return v;
}

// The cut-off of the list with the smallest RMS error, and its figures.
std::pair<double, Accuracy> BestButterworth(const std::vector<SwingSample>& rec, bool encoder,
                                            bool print) {
  double best_cutoff = 0.0;
  Accuracy best{1e9, 0, 0};
  for (double fc : {5.0, 7.5, 10.0, 12.5, 15.0, 20.0, 25.0, 30.0, 40.0, 60.0, 80.0}) {
    const Accuracy a = Assess(ButterworthVelocity(rec, fc, encoder), rec);
    if (print) {
      std::printf("  cut-off %5.1f Hz: rms %.4f rad/s, lag %4.1f ms (rms %.4f rad/s at that lag)\n",
                  fc, a.rms, a.lag * 1e3, a.rms_at_lag);
    }
    if (a.rms < best.rms) {
      best = a;
      best_cutoff = fc;
    }
  }
  return {best_cutoff, best};
}

struct Cost {
  double median, p99, max;
};

Cost TimeEkf(const std::vector<SwingSample>& rec, int repeats) {
  std::vector<double> ns;
  ns.reserve(rec.size() * static_cast<std::size_t>(repeats));
  volatile double sink = 0.0;
  for (int r = 0; r < repeats; ++r) {
    DoorEkf ekf(MatchingEkfParams(), SwingDoorModel{});
    for (const SwingSample& s : rec) {
      const auto t0 = std::chrono::steady_clock::now();
      ekf.Step(s.stamp_ns, s.measurement);
      const auto t1 = std::chrono::steady_clock::now();
      sink = sink + ekf.velocity();
      ns.push_back(std::chrono::duration<double, std::nano>(t1 - t0).count());
    }
  }
  std::sort(ns.begin(), ns.end());
  const auto at = [&](double q) {
    return ns[static_cast<std::size_t>(q * static_cast<double>(ns.size() - 1))];
  };
  return {at(0.5), at(0.99), ns.back()};
}

}  // namespace

int main(int argc, char** argv) {
  int repeats = 20;
  bool sweep = false;
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--repeats") == 0 && i + 1 < argc) {
      repeats = std::max(1, std::atoi(argv[++i]));
    }
    if (std::strcmp(argv[i], "--sweep") == 0) sweep = true;
  }
  SwingSpec spec;
  spec.roll = 5.0 * std::numbers::pi / 180.0;
  spec.duration = 8.0;
  const std::vector<SwingSample> rec = SimulateSwing(spec);
  double peak = 0.0;
  for (const SwingSample& s : rec) peak = std::max(peak, std::abs(s.velocity));
  std::printf(
      "door state estimation: %zu samples at 1 kHz, user swing up to %.2f rad/s, "
      "car rolled 5 deg\n\n",
      rec.size(), peak);

  std::printf("baseline: potentiometer finite difference + 3rd-order Butterworth\n");
  const auto [best_cutoff, best] = BestButterworth(rec, false, true);
  if (sweep) {
    // A harsher record for the trade-off: a 40 N m push slams the door into its end stop.
    SwingSpec slam = spec;
    slam.constant_user_torque = 40.0;
    slam.duration = 3.0;
    const std::vector<SwingSample> slam_rec = SimulateSwing(slam);
    std::printf(
        "\nEKF process noise sweep (jerk spectral density q): swing | slam into end stop\n");
    for (double q : {1e1, 1e2, 3e2, 1e3, 2e3, 5e3, 1e4, 3e4, 1e5, 1e6}) {
      DoorEkfParams p = MatchingEkfParams();
      p.jerk_spectral_density = q;
      const Accuracy a = Assess(EkfVelocity(rec, p), rec);
      const Accuracy b = Assess(EkfVelocity(slam_rec, p), slam_rec);
      std::printf(
          "  q %8.0f rad^2/s^5: rms %.5f rad/s, lag %4.1f ms | rms %.5f rad/s, lag %4.1f ms\n", q,
          a.rms, a.lag * 1e3, b.rms, b.lag * 1e3);
    }
  }
  const DoorEkfParams params = MatchingEkfParams();
  const Accuracy ekf = Assess(EkfVelocity(rec, params), rec);
  const Accuracy ekf_true = Assess(EkfVelocity(rec, params, false), rec);
  std::printf("\nvelocity error against ground truth (from 0.5 s on)\n");
  std::printf("  Butterworth %4.1f Hz (best cut-off): rms %.5f rad/s, lag %4.1f ms\n", best_cutoff,
              best.rms, best.lag * 1e3);
  std::printf("  EKF (q = %.0f rad^2/s^5):           rms %.5f rad/s, lag %4.1f ms\n",
              params.jerk_spectral_density, ekf.rms, ekf.lag * 1e3);
  std::printf(
      "  (EKF given the true inclination instead of the sensor's: rms %.5f rad/s, "
      "lag %4.1f ms)\n",
      ekf_true.rms, ekf_true.lag * 1e3);
  std::printf("  ratio EKF / Butterworth: %.3f (target <= 0.333), EKF lag target < 5 ms\n",
              ekf.rms / best.rms);
  // The comparison above gives the EKF the encoder, 8x finer than the potentiometer. For a
  // fair view: the baseline on the encoder, and the EKF without it.
  const auto [encoder_cutoff, encoder_baseline] = BestButterworth(rec, true, false);
  std::vector<SwingSample> without_encoder = rec;
  for (SwingSample& s : without_encoder) s.measurement.encoder.reset();
  const Accuracy ekf_no_encoder = Assess(EkfVelocity(without_encoder, params), rec);
  std::printf("  same sensors on both sides:\n");
  std::printf(
      "    encoder difference + Butterworth %4.1f Hz: rms %.5f rad/s, lag %4.1f ms; "
      "ratio EKF / it %.3f\n",
      encoder_cutoff, encoder_baseline.rms, encoder_baseline.lag * 1e3,
      ekf.rms / encoder_baseline.rms);
  std::printf(
      "    EKF on potentiometer + accelerometer only: rms %.5f rad/s, lag %4.1f ms; "
      "ratio to the potentiometer baseline %.3f\n",
      ekf_no_encoder.rms, ekf_no_encoder.lag * 1e3, ekf_no_encoder.rms / best.rms);

  const Cost c = TimeEkf(rec, repeats);
  std::printf(
      "\nEKF cost per update (%d x %zu updates, one thread): median %.0f ns  p99 %.0f ns  "
      "max %.0f ns\n",
      repeats, rec.size(), c.median, c.p99, c.max);
  return 0;
}
