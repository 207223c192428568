// perception.obstacle_detection: the door's obstacle primitives from its ultrasonic array.
// On every ultrasonic_ranges sample it publishes one obstacle_set (echo_spheres.h): a
// SHAPE_SPHERE per channel with an echo (source SOURCE_ULTRASONIC, id = channel 1..4), in the
// car frame of thesis Tab. B.1 at the door angle of the newest sensor_frame (its potentiometer,
// SENSOR_POTENTIOMETER valid, received within angle_timeout). The set is empty while the ranges
// are invalid (the hal lost the array: it then sends them every 20 ms), the array reports Blind
// or Fault, or no valid door angle is at hand. The mounts, the hinge axis and the cone are
// parameters (ultrasonic_array.h); a malformed one is a configure error naming it.
#pragma once

#include <optional>
#include <string>

#include "activedoor/msg/obstacle_set.h"
#include "activedoor/msg/sensor_frame.h"
#include "activedoor/msg/ultrasonic_ranges.h"
#include "activedoor/obstacle_detection/ultrasonic_array.h"
#include "activedoor/runtime/ports.h"

namespace activedoor::obstacle_detection {

class ObstacleDetection final : public runtime::Component {
 public:
  explicit ObstacleDetection(runtime::ComponentContext context);

 private:
  runtime::Status OnConfigure() override;
  void OnRanges(const msg::UltrasonicRanges& ranges);
  std::optional<double> DoorAngle() const;

  runtime::Parameter<std::string> mounts_{
      *this,
      {.name = "ultrasonic_mounts",
       .unit = "m",
       .default_value = DefaultUltrasonicMountsText(),
       .description = "x y z of channels 1..4 in the door frame (origin lower hinge point, car "
                      "axes with the door closed), 12 numbers"}};
  runtime::Parameter<std::string> axes_{
      *this,
      {.name = "ultrasonic_axes",
       .default_value = DefaultUltrasonicAxesText(),
       .description = "look direction of channels 1..4 in the door frame, 12 numbers"}};
  runtime::Parameter<std::string> hinge_axis_{
      *this,
      {.name = "hinge_axis",
       .unit = "m",
       .default_value = DefaultHingeAxisText(),
       .description = "lower and upper hinge point in the car frame (Tab. B.1), 6 numbers"}};
  runtime::Parameter<double> half_angle_{
      *this,
      {.name = "ultrasonic_cone_half_angle",
       .unit = "rad",
       .default_value = UltrasonicCone{}.half_angle,
       .min = 0.01,
       .max = 1.4,
       .description = "half opening angle of a sensor's cone: sphere radius d tan(angle)"}};
  runtime::Parameter<double> min_radius_{
      *this,
      {.name = "ultrasonic_min_radius",
       .unit = "m",
       .default_value = UltrasonicCone{}.min_radius,
       .min = 0.0,
       .max = 1.0,
       .description = "smallest radius of an ultrasonic obstacle sphere"}};
  runtime::Parameter<double> max_radius_{
      *this,
      {.name = "ultrasonic_max_radius",
       .unit = "m",
       .default_value = UltrasonicCone{}.max_radius,
       .min = 0.0,
       .max = 2.0,
       .description = "largest radius of an ultrasonic obstacle sphere"}};
  // One ultrasonic frame period: at the door's ~1 rad/s an angle this old places the tip's
  // sensor 2.5 cm off, within the spheres' own cone-sized uncertainty.
  runtime::Parameter<double> angle_timeout_ms_{
      *this,
      {.name = "angle_timeout",
       .unit = "ms",
       .default_value = 20.0,
       .min = 0.1,
       .max = 1000.0,
       .description = "a sensor_frame older than this gives no door angle: the set is empty"}};

  runtime::Input<msg::UltrasonicRanges> ranges_{
      *this, "ultrasonic_ranges", "control",
      [this](const msg::UltrasonicRanges& r) { OnRanges(r); }};
  runtime::Input<msg::SensorFrame> sensor_frame_{*this, "sensor_frame", "control"};
  runtime::Output<msg::ObstacleSet> obstacle_set_{*this, "obstacle_set", "control"};

  std::optional<UltrasonicArrayGeometry> geometry_;
  msg::ObstacleSet sample_;
};

}  // namespace activedoor::obstacle_detection
