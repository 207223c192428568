// One drive of the door: the encoder of its DriveN_Command and the channel of its
// DriveN_Feedback (fault 3/4 when invalid). Check() adds the drive's own verdict, fault 5/6:
// the drive reports a fault (flag or code, named by the database's value table), or its valid
// feedback does not decode (nothing it says can be read: it counts as faulted). Either blocks
// the gate; the fault clears with the next valid feedback that reports none.
#pragma once

#include <cstdint>

#include "activedoor/devices/drive.h"
#include "activedoor/hal/device_channel.h"
#include "activedoor/hal/health_sink.h"

namespace activedoor::hal {

struct DriveChannel {
  using Feedback = CodecChannel<devices::DriveFeedbackDecoder, devices::DriveFeedback>;

  // Errors: the codecs' or the receiver's (see AddChannel); adds the feedback to `table`.
  static can::Expected<DriveChannel> Add(ChannelTable& table, const can::Database& db, int joint,
                                         std::uint32_t feedback_fault, std::uint32_t drive_fault,
                                         std::int64_t timeout_ns, Feedback::Handlers handlers);
  // Once per cycle, after the feedback channel's Watch.
  void Check(std::int64_t now_ns, HealthSink& health);

  devices::DriveCommandEncoder encoder;
  Feedback* feedback = nullptr;
  std::uint32_t fault_code = 0;     // 5/6: the drive's own fault
  bool faulted = false;             // this cycle
  std::uint32_t reported_code = 0;  // the code it reports this cycle, 0: none
};

}  // namespace activedoor::hal
