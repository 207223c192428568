// The door's sensor node: DoorSensor_Fast (1 ms: hinge angle, accelerometer, touch) and
// DoorSensor_Slow (100 ms: inclination), typed and packed by the codecs generated from the
// signal database (hal/door.dbc; Create checks the database given has that layout). The
// encoders (with E2E protection) serve simulated ECUs and tests; the hal decodes, after its
// ProtectedReceiver released the frame.
#pragma once

#include <cstddef>
#include <vector>

#include "activedoor/can/codec.h"
#include "activedoor/can/database.h"
#include "activedoor/can/e2e_protector.h"
#include "activedoor/can/frame.h"
#include "activedoor/can/status.h"

namespace activedoor::devices {

struct SensorNodeFast {
  bool touch = false;
  bool angle_valid = false;  // the node's own plausibility flag for the hinge angle
  bool accel_valid = false;
  double hinge_angle = 0.0;  // [rad] -0.5..2.5
  double accel = 0.0;        // [m/s^2]
  double sample_age = 0.0;   // [us] age of the sample when the frame was sent
};

struct SensorNodeSlow {
  bool inclination_valid = false;
  double pitch = 0.0;        // [deg]
  double roll = 0.0;         // [deg]
  double temperature = 0.0;  // [degC]
};

// Codec of DoorSensor_Fast. `db` must outlive it.
class SensorNodeFastCodec {
 public:
  static can::Expected<SensorNodeFastCodec> Create(const can::Database& db);
  // Encoded and E2E-protected (advances the alive counter).
  can::Expected<can::Frame> Encode(const SensorNodeFast& value);
  can::Status Decode(const can::Frame& frame, SensorNodeFast& out);
  const can::Message& message() const { return *message_; }

 private:
  SensorNodeFastCodec(const can::Message& message, std::uint16_t data_id)
      : message_(&message), protector_(can::E2eProtectorFor(message, data_id)) {}
  const can::Message* message_;
  can::E2eProtector protector_;
};

// Codec of DoorSensor_Slow. `db` must outlive it.
class SensorNodeSlowCodec {
 public:
  static can::Expected<SensorNodeSlowCodec> Create(const can::Database& db);
  can::Expected<can::Frame> Encode(const SensorNodeSlow& value);
  can::Status Decode(const can::Frame& frame, SensorNodeSlow& out);
  const can::Message& message() const { return *message_; }

 private:
  SensorNodeSlowCodec(const can::Message& message, std::uint16_t data_id)
      : message_(&message), protector_(can::E2eProtectorFor(message, data_id)) {}
  const can::Message* message_;
  can::E2eProtector protector_;
};

}  // namespace activedoor::devices
