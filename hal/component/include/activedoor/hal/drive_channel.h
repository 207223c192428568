// One drive of the door: the encoder of its DriveN_Command and the channel of its
// DriveN_Feedback (fault 3/4 when invalid). Check() adds the drive's own verdict, fault 5/6:
// the drive reports a fault (flag or code, named by the database's value table), or its valid
// feedback does not decode (nothing it says can be read: it counts as faulted). Either blocks
// the gate; the fault clears with the next valid feedback that reports none.
#pragma once

#include <cstdint>
#include <optional>
#include <utility>
#include <vector>

#include "activedoor/devices/drive.h"
#include "activedoor/hal/device_channel.h"
#include "activedoor/hal/health_sink.h"

namespace activedoor::hal {

struct DriveChannel {
  using Feedback = CodecChannel<devices::DriveFeedbackDecoder, devices::DriveFeedback>;

  // Adds the feedback of drive `joint` (1..) to `table` (fault `faults.first` while invalid,
  // `faults.second` the drive's own). nullopt when a codec or the receiver cannot be made (the
  // error in table.status()).
  static std::optional<DriveChannel> Add(ChannelTable& table, const can::Database& db, int joint,
                                         std::pair<std::uint32_t, std::uint32_t> faults,
                                         std::int64_t timeout_ns, Feedback::Handlers handlers);
  // Once per cycle, after the feedback channel's Watch.
  void Check(std::int64_t now_ns, HealthSink& health);

  devices::DriveCommandEncoder encoder;
  Feedback* feedback = nullptr;
  std::uint32_t fault_code = 0;     // the drive's own fault
  bool faulted = false;             // this cycle
  std::uint32_t reported_code = 0;  // the code it reports this cycle, 0: none
};

// The drives together this cycle: what the gate and the topics need of them.
struct DrivesState {
  std::vector<devices::DriveFeedback> feedback{};  // per joint, the newest values
  bool valid = true;                               // every feedback E2E VALID and fresh
  bool usable = false;                             // ... and decoded (false without drives)
  bool faulted = false;                            // a drive's own fault
  std::uint32_t fault_code = 0;                    // the first drive's reported code, 0: none
};
DrivesState Summarize(const std::vector<DriveChannel>& drives, std::int64_t now_ns);

}  // namespace activedoor::hal
