#include "simulated_swing.h"

#include <cmath>
#include <numbers>
#include <stdexcept>

#include "activedoor/sim/sensors/swing_door_sensors.h"
#include "activedoor/sim/swing_door_plant.h"
#include "activedoor/sim/user/virtual_hand.h"

namespace activedoor::state_estimation::test_support {

double EncoderStep() { return 2.0 * std::numbers::pi / (kCountsPerRev * kGearRatio); }

double EncoderAngle(double angle) {
  const double counts = std::floor(kGearRatio * angle / (2.0 * std::numbers::pi / kCountsPerRev));
  return (counts + 0.5) * EncoderStep();
}

DoorEkfParams MatchingEkfParams() {
  const sim::SwingDoorSensorParams sensors;
  DoorEkfParams p;
  p.potentiometer_variance = sensors.potentiometer.variance;
  p.potentiometer_resolution = sensors.potentiometer.resolution;
  p.encoder_resolution = EncoderStep();
  p.accelerometer_variance = sensors.accelerometer.variance;
  p.accelerometer_resolution = sensors.accelerometer.resolution;
  p.accelerometer_bandwidth = sensors.accelerometer.bandwidth;
  return p;
}

std::vector<SwingSample> SimulateSwing(const SwingSpec& spec) {
  auto params = sim::LoadSwingDoorParams(std::string(ACTIVEDOOR_SIM_PARAMS_DIR) +
                                         "/swing_door_bmw3_like.yaml");
  if (!params) throw std::runtime_error(params.message());
  if (!spec.detent) {
    for (double& t : params->detent.torque_opening) t = 0.0;
    for (double& t : params->detent.torque_closing) t = 0.0;
  }
  auto plant = sim::SwingDoorPlant::Create(*params);
  if (!plant) throw std::runtime_error(plant.message());
  plant->SetVehicleInclination({.pitch = spec.pitch, .roll = spec.roll});
  plant->Reset({.angle = spec.initial_angle, .velocity = 0.0, .latched = false});
  auto hand = sim::VirtualHand::Create({});
  if (!hand) throw std::runtime_error(hand.message());
  sim::SwingDoorSensors sensors({}, spec.seed);

  constexpr double kDt = 1e-3;
  const auto steps = static_cast<std::size_t>(std::lround(spec.duration / kDt));
  std::vector<SwingSample> out;
  out.reserve(steps);
  std::size_t next_target = 0;
  door_model::Inclination inclination_reading;
  double idle_for = spec.pause - 0.2;  // the first move starts after 0.2 s at rest
  for (std::size_t i = 0; i < steps; ++i) {
    double torque = spec.constant_user_torque;
    double contact = 0.0;
    if (spec.constant_user_torque == 0.0) {
      if (hand->mode() == sim::VirtualHand::Mode::kIdle) {
        idle_for += kDt;
        if (idle_for >= spec.pause && next_target < spec.targets.size()) {
          hand->MoveTo(spec.targets[next_target++]);
          idle_for = 0.0;
        }
      }
      const sim::HandOutput h = hand->Update(kDt, plant->state().angle, plant->state().velocity);
      torque = h.torque;
      contact = std::abs(h.force);
    }
    plant->Step(kDt, {.user_torque = torque, .actuator_command = 0.0});
    const sim::SwingDoorReadings r = sensors.Sample(kDt, *plant, contact);
    SwingSample s;
    s.stamp_ns = static_cast<std::int64_t>(i + 1) * 1'000'000;
    s.angle = plant->state().angle;
    s.velocity = plant->state().velocity;
    s.acceleration = plant->acceleration();
    s.user_torque = torque;
    s.measurement.potentiometer = r.potentiometer;
    s.measurement.encoder = EncoderAngle(plant->state().angle);
    s.measurement.accelerometer = r.acceleration;
    s.measurement.inclination = {.pitch = spec.pitch, .roll = spec.roll};
    if (i % 100 == 0) {  // the sensor node's 10 Hz slow frame
      inclination_reading = {.pitch = r.inclination.pitch, .roll = r.inclination.roll};
    }
    s.inclination_reading = inclination_reading;
    out.push_back(s);
  }
  return out;
}

}  // namespace activedoor::state_estimation::test_support
