// The drive ECUs (Drive1/Drive2): the torque command the hal sends every 1 ms and the
// feedback each drive returns every 1 ms, as typed values packed by the codecs generated from
// the signal database (hal/door.dbc) with E2E protection on the command. Create checks that the
// database given has the layout the codecs were generated from.
#pragma once

#include <cstdint>
#include <vector>

#include "activedoor/can/codec.h"
#include "activedoor/can/database.h"
#include "activedoor/can/e2e_protector.h"
#include "activedoor/can/frame.h"
#include "activedoor/can/status.h"

namespace activedoor::devices {

// DriveN_Command, always in torque mode (multiplexor Mode = 3).
struct DriveCommand {
  bool enable = false;         // output stage on
  bool brake_release = false;  // false: holding brake engaged
  bool fault_reset = false;
  double torque = 0.0;  // [Nm] setpoint, -150..150
};

// DriveN_Feedback.
struct DriveFeedback {
  bool enabled = false;
  bool brake_released = false;
  bool fault = false;
  bool ready = false;
  std::int32_t encoder_count = 0;  // [count]
  double motor_current = 0.0;      // [A]
  double actuator_force = 0.0;     // [N]
  double motor_speed = 0.0;        // [rpm]
  double temperature = 0.0;        // [degC]
  std::uint32_t fault_code = 0;    // VAL_ of DriveN_Fb_FaultCode, 0 = none
};

// Encodes and E2E-protects DriveN_Command frames; keeps the alive counter.
class DriveCommandEncoder {
 public:
  // `joint` 1 or 2 selects Drive1_Command / Drive2_Command. Errors name the missing message
  // or signal. `db` must outlive the encoder.
  static can::Expected<DriveCommandEncoder> Create(const can::Database& db, int joint);
  // A protected frame, or an error naming the signal and value out of range.
  can::Expected<can::Frame> Encode(const DriveCommand& command);
  const can::Message& message() const { return *message_; }

 private:
  DriveCommandEncoder(const can::Message& message, std::uint16_t data_id, int joint)
      : message_(&message), protector_(can::E2eProtectorFor(message, data_id)), joint_(joint) {}
  const can::Message* message_;
  can::E2eProtector protector_;
  int joint_;
};

// Decodes DriveN_Command frames (simulated drive ECUs, tests). No E2E check: see
// ProtectedReceiver.
class DriveCommandDecoder {
 public:
  static can::Expected<DriveCommandDecoder> Create(const can::Database& db, int joint);
  // Errors: wrong frame, raw values out of range, a mode other than torque.
  can::Status Decode(const can::Frame& frame, DriveCommand& out);
  const can::Message& message() const { return *message_; }

 private:
  DriveCommandDecoder(const can::Message& message, int joint) : message_(&message), joint_(joint) {}
  const can::Message* message_;
  int joint_;
};

// Decodes DriveN_Feedback frames. No E2E check: see ProtectedReceiver.
class DriveFeedbackDecoder {
 public:
  static can::Expected<DriveFeedbackDecoder> Create(const can::Database& db, int joint);
  can::Status Decode(const can::Frame& frame, DriveFeedback& out);
  const can::Message& message() const { return *message_; }

 private:
  DriveFeedbackDecoder(const can::Message& message, int joint)
      : message_(&message), joint_(joint) {}
  const can::Message* message_;
  int joint_;
};

// Encodes and protects DriveN_Feedback frames (simulated drive ECUs, tests).
class DriveFeedbackEncoder {
 public:
  static can::Expected<DriveFeedbackEncoder> Create(const can::Database& db, int joint);
  can::Expected<can::Frame> Encode(const DriveFeedback& feedback);
  const can::Message& message() const { return *message_; }

 private:
  DriveFeedbackEncoder(const can::Message& message, std::uint16_t data_id, int joint)
      : message_(&message), protector_(can::E2eProtectorFor(message, data_id)), joint_(joint) {}
  const can::Message* message_;
  can::E2eProtector protector_;
  int joint_;
};

}  // namespace activedoor::devices
