// Per-frame cost of the CAN receive path, E2E check + decode, for the 1 kHz frames
// DoorSensor_Fast (12 bytes, 8 signals) and Drive1_Feedback (16 bytes, 12 signals): by the
// generic codec of the signal database (Decode), by the codecs generated from it at build time
// (activedoor/can/door_codec.h, what hal/devices uses) and, as the baseline, by hand-written
// decoders of the same frames with the same E2E check. Also the sender side (encode +
// protect) of Drive1_Command, generic and generated. Each frame is timed on its own with the
// steady clock; the cost of an empty timed region is printed too (it is in every figure).
//
//   can_codec_bench [--frames N]
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "activedoor/can/codec.h"
#include "activedoor/can/dbc_parser.h"
#include "activedoor/can/door_codec.h"
#include "activedoor/can/e2e_checker.h"
#include "activedoor/can/e2e_protector.h"

namespace {

using namespace activedoor::can;
using Clock = std::chrono::steady_clock;

struct Stats {
  double median = 0, p99 = 0, max = 0;
};

Stats Summarize(std::vector<double>& ns) {
  std::sort(ns.begin(), ns.end());
  Stats s;
  s.median = ns[ns.size() / 2];
  s.p99 = ns[std::min(ns.size() - 1, ns.size() * 99 / 100)];
  s.max = ns.back();
  return s;
}

void Print(const char* label, const Stats& s, const Stats* baseline = nullptr) {
  std::printf("%-48s median %7.1f ns  p99 %7.1f ns  max %9.1f ns", label, s.median, s.p99, s.max);
  if (baseline != nullptr)
    std::printf("  (median x%.2f of hand-written)", s.median / baseline->median);
  std::printf("\n");
}

// Frames of `message` with in-sequence E2E counters (a multiple of both counter ranges, 15
// and 256, so the sequence stays unbroken when the benchmark wraps around).
std::vector<Frame> MakeFrames(const Message& message) {
  E2eProtector protector = E2eProtectorFor(message, *message.e2e_data_id);
  std::vector<Frame> frames;
  for (int i = 0; i < 3840; ++i) {
    std::vector<double> values(message.signals.size());
    for (std::size_t k = 0; k < values.size(); ++k) {
      const Signal& s = message.signals[k];
      const double u = static_cast<double>((i * 37 + static_cast<int>(k) * 11) % 100) / 100.0;
      values[k] = s.value_labels.empty() ? s.minimum + u * (s.maximum - s.minimum)
                                         : static_cast<double>(s.value_labels[0].raw);
      if (s.value_type == ValueType::kInteger) {
        values[k] = std::clamp(std::round((values[k] - s.offset) / s.factor) * s.factor + s.offset,
                               s.minimum, s.maximum);
      }
    }
    Expected<Frame> frame = Encode(message, values);
    if (!frame) {
      std::fprintf(stderr, "%s\n", frame.message().c_str());
      std::exit(1);
    }
    if (!protector.Protect(*frame)) std::exit(1);
    frames.push_back(*frame);
  }
  return frames;
}

// Hand-written Drive1_Feedback decoder: the fixed layout of hal/door.dbc, no checks but E2E.
struct Feedback {
  bool enabled, brake_released, fault, ready;
  double encoder, current, force, speed, temperature, fault_code;
};

inline std::int16_t I16(const std::uint8_t* p) {
  return static_cast<std::int16_t>(p[0] | (p[1] << 8));
}

inline Feedback DecodeFeedbackByHand(const Frame& f) {
  Feedback out;
  // Bytes 0..2 are the E2E Profile 5 header; the flags are the high nibble of byte 3.
  out.enabled = f.data[3] & 0x10;
  out.brake_released = f.data[3] & 0x20;
  out.fault = f.data[3] & 0x40;
  out.ready = f.data[3] & 0x80;
  std::int32_t encoder;
  std::memcpy(&encoder, &f.data[4], 4);
  out.encoder = encoder;
  out.current = I16(&f.data[8]) * 0.001;
  out.force = I16(&f.data[10]) * 0.1;
  out.speed = I16(&f.data[12]);
  out.temperature = f.data[14] - 40.0;
  out.fault_code = f.data[15];
  return out;
}

// Hand-written DoorSensor_Fast decoder, same rules.
struct SensorFast {
  bool touch, angle_valid, accel_valid;
  double angle, accel, age;
};

inline SensorFast DecodeSensorByHand(const Frame& f) {
  SensorFast out;
  out.touch = f.data[3] & 0x10;
  out.angle_valid = f.data[3] & 0x20;
  out.accel_valid = f.data[3] & 0x40;
  out.angle = (f.data[4] | (f.data[5] << 8)) * 0.0001 - 0.5;
  out.accel = I16(&f.data[6]) * 0.0005;
  out.age = f.data[8] * 10.0;
  return out;
}

template <class Body>
Stats Measure(int iterations, Body&& body) {
  std::vector<double> ns(static_cast<std::size_t>(iterations));
  for (int i = 0; i < iterations; ++i) {
    const auto start = Clock::now();
    body(i);
    const auto stop = Clock::now();
    ns[static_cast<std::size_t>(i)] =
        std::chrono::duration<double, std::nano>(stop - start).count();
  }
  return Summarize(ns);
}

volatile double g_sink = 0;

}  // namespace

int main(int argc, char** argv) {
  int iterations = 200'000;
  for (int i = 1; i + 1 < argc; ++i) {
    if (std::strcmp(argv[i], "--frames") == 0) iterations = std::atoi(argv[++i]);
  }
  Expected<Database> db = LoadDbc(ACTIVEDOOR_DOOR_DBC);
  if (!db) {
    std::fprintf(stderr, "%s\n", db.message().c_str());
    return 1;
  }
  const Message& sensor = *db->FindMessage("DoorSensor_Fast");
  const Message& feedback = *db->FindMessage("Drive1_Feedback");
  const Message& command = *db->FindMessage("Drive1_Command");
  const std::vector<Frame> sensor_frames = MakeFrames(sensor);
  const std::vector<Frame> feedback_frames = MakeFrames(feedback);
  const std::size_t n = sensor_frames.size();

  std::printf("can_codec_bench: %d frames per case, hal/door.dbc\n", iterations);
  const Stats empty = Measure(iterations, [](int) {});
  Print("empty timed region (clock overhead)", empty);

  auto receive_path = [&](const Message& message, const std::vector<Frame>& frames) {
    E2eChecker checker(*E2eConfigFor(message));
    DecodedMessage decoded;
    std::int64_t now = 0;
    int rejected = 0;
    const Stats s = Measure(iterations, [&](int i) {
      const Frame& f = frames[static_cast<std::size_t>(i) % n];
      now += 1'000'000;
      const E2eResult r = checker.Check({f.data.data(), f.size}, now);
      if (r.released) {
        if (!Decode(message, f, decoded)) ++rejected;
        g_sink = decoded.values[2];
      }
    });
    if (rejected != 0 || checker.counters().ok + 0 < static_cast<std::uint64_t>(iterations)) {
      std::fprintf(stderr, "unexpected: %d rejected, %llu ok\n", rejected,
                   static_cast<unsigned long long>(checker.counters().ok));
    }
    return s;
  };

  const Stats sensor_stats = receive_path(sensor, sensor_frames);
  const Stats feedback_stats = receive_path(feedback, feedback_frames);

  // The receive path with a given decoder `decode(frame) -> bool accepted`, E2E first.
  auto measure_path = [&](const Message& message, const std::vector<Frame>& frames, auto&& decode) {
    E2eChecker checker(*E2eConfigFor(message));
    std::int64_t now = 0;
    int rejected = 0;
    const Stats s = Measure(iterations, [&](int i) {
      const Frame& f = frames[static_cast<std::size_t>(i) % n];
      now += 1'000'000;
      if (checker.Check({f.data.data(), f.size}, now).released && !decode(f)) ++rejected;
    });
    if (rejected != 0) std::fprintf(stderr, "unexpected: %d rejected\n", rejected);
    return s;
  };

  const Stats hand = measure_path(feedback, feedback_frames, [](const Frame& f) {
    g_sink = DecodeFeedbackByHand(f).force;
    return true;
  });
  const Stats hand_sensor = measure_path(sensor, sensor_frames, [](const Frame& f) {
    g_sink = DecodeSensorByHand(f).angle;
    return true;
  });
  door::DoorSensorFast sensor_out;
  const Stats generated_sensor = measure_path(sensor, sensor_frames, [&](const Frame& f) {
    const bool ok = static_cast<bool>(door::Unpack(f, sensor_out));
    g_sink = sensor_out.hinge_angle;
    return ok;
  });
  door::Drive1Feedback feedback_out;
  const Stats generated_feedback = measure_path(feedback, feedback_frames, [&](const Frame& f) {
    const bool ok = static_cast<bool>(door::Unpack(f, feedback_out));
    g_sink = feedback_out.actuator_force;
    return ok;
  });

  E2eProtector protector = E2eProtectorFor(command, *command.e2e_data_id);
  std::vector<double> values(command.signals.size(), 0.0);
  values[*command.SignalIndex("Drive1Cmd_Mode")] = 2;
  values[*command.SignalIndex("Drive1Cmd_Enable")] = 1;
  const std::size_t force = *command.SignalIndex("Drive1Cmd_ForceSetpoint");
  const Stats send = Measure(iterations, [&](int i) {
    values[force] = static_cast<double>(i % 1000) - 500.0;
    Expected<Frame> frame = Encode(command, values);
    if (frame && protector.Protect(*frame)) g_sink = frame->data[0];
  });
  E2eProtector generated_protector = E2eProtectorFor(command, *command.e2e_data_id);
  door::Drive1Command generated_command;
  generated_command.mode = door::Drive1Command::Mode::kForce;
  generated_command.enable = true;
  Frame generated_frame;
  const Stats generated_send = Measure(iterations, [&](int i) {
    generated_command.force_setpoint = static_cast<double>(i % 1000) - 500.0;
    if (door::Pack(generated_command, generated_frame) &&
        generated_protector.Protect(generated_frame)) {
      g_sink = generated_frame.data[0];
    }
  });

  Print("hand-written decode + E2E, DoorSensor_Fast", hand_sensor);
  Print("hand-written decode + E2E, Drive1_Feedback", hand);
  Print("E2E check + decode, DoorSensor_Fast (8 B)", sensor_stats, &hand_sensor);
  Print("E2E check + decode, Drive1_Feedback (16 B)", feedback_stats, &hand);
  Print("E2E check + generated Unpack, DoorSensor_Fast", generated_sensor, &hand_sensor);
  Print("E2E check + generated Unpack, Drive1_Feedback", generated_feedback, &hand);
  Print("encode + E2E protect, Drive1_Command (8 B)", send);
  Print("generated Pack + E2E protect, Drive1_Command", generated_send);
  return 0;
}
