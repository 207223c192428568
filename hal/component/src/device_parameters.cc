#include "activedoor/hal/device_parameters.h"

namespace activedoor::hal {

DeviceParameters::DeviceParameters(runtime::Component& owner)
    : joints_(owner, {.name = "joints",
                      .default_value = std::int64_t{1},
                      .min = 1.0,
                      .max = 2.0,
                      .description = "actuated joints (drives) of the door"}),
      // Stale sensor data must reach the safe state within 2 control cycles: with 1 ms frames
      // a 1.5 ms timeout holds the last value over one lost frame and blocks on the second.
      sensor_timeout_ms_(owner, {.name = "sensor_timeout",
                                 .unit = "ms",
                                 .default_value = 1.5,
                                 .min = 0.1,
                                 .max = 1000.0,
                                 .description = "DoorSensor_Fast and DriveN_Feedback older than "
                                                "this are stale: zero torque, brake, fault; at "
                                                "least their cycle time"}),
      slow_timeout_cycles_(
          owner, {.name = "slow_frame_timeout_cycles",
                  .default_value = std::int64_t{3},
                  .min = 1.0,
                  .max = 100.0,
                  .description = "DoorSensor_Slow, DoorLock_Status, RemoteControl_Buttons and "
                                 "Ultrasonic_Distance are stale after this many of their cycle "
                                 "times (20 or 100 ms)"}),
      door_lock_(owner, {.name = "door_lock",
                         .default_value = true,
                         .description = "a door lock is on the bus: no DoorLock_Status after "
                                        "start-up is a fault"}),
      ultrasonic_(owner, {.name = "ultrasonic",
                          .default_value = true,
                          .description = "decode Ultrasonic_Distance and publish "
                                         "ultrasonic_ranges (optional device: no fault while it "
                                         "never sent); false: its frames are ignored"}) {}

}  // namespace activedoor::hal
