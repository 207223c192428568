// The simulated door lock: latch position from the plant, with a speed window for the main
// latch, release and cinch actuators. Plain C++ on simulated time; DoorEcuSimulator steps it
// and puts its state on CAN (DoorLock_Status) and its requests come from DoorLock_Command.
//
// The plant (SwingDoorPlant) catches the door whenever it reaches the latch angle while
// closing, at any speed, and holds it there until Unlatch(). The lock model decides what that
// catch means, from the closing speed v = -phi_dot of the last step before the catch (at most
// one step, 1 ms, earlier; the packing decelerates the door by ~0.02 rad/s in that time):
//   v <  min_latch_speed            only the pre-latch (first stage) engages: PRE_LATCH. The
//                                   door is held at the latch angle (the few mm between the
//                                   two stages are not modelled); a Cinch pulls it home.
//   min_latch_speed <= v            the main latch engages: MAIN_LATCH
//   v >  max_latch_speed            also MAIN_LATCH, but a slam (noise, wear; thesis 5.2.4.3
//                                   "locking support"): counted in slams()
// Release (not while locked): RELEASING for release_time, then the plant is unlatched and the
// packing pushes the door off the latch: OPEN. Cinch at PRE_LATCH: CINCHING for cinch_time,
// then MAIN_LATCH. Lock / Unlock set the lock flag (a locked lock ignores Release). A door the
// plant does not hold is OPEN.
#pragma once

#include <cstdint>
#include <optional>

#include "activedoor/devices/door_lock.h"
#include "activedoor/runtime/result.h"

namespace activedoor::sim::ecus {

struct DoorLockParams {
  double min_latch_speed = 0.1;               // [rad/s] slower: pre-latch only
  double max_latch_speed = 0.6;               // [rad/s] faster: slam
  std::int64_t release_time_ns = 80'000'000;  // pawl opening by the release actuator
  std::int64_t cinch_time_ns = 800'000'000;   // cinch drive, pre-latch -> main latch
  // Ok, or an error naming the field, its value and the rule.
  runtime::Status Validate() const;
};

enum class LatchOutcome { kMainLatch, kPreLatch, kSlam };
const char* ToString(LatchOutcome outcome);

// One catch of the door by the lock.
struct LatchEvent {
  std::int64_t t_ns = 0;
  double speed = 0.0;  // [rad/s] closing speed, positive
  LatchOutcome outcome = LatchOutcome::kMainLatch;
};

class DoorLockModel {
 public:
  explicit DoorLockModel(const DoorLockParams& params, bool initially_latched = false);

  // What the plant wants the simulator to do to it after this step.
  struct Effect {
    bool unlatch = false;  // call SwingDoorPlant::Unlatch()
  };
  // One step at `now_ns`: `request` is the lock command in force, `latched` whether the plant
  // holds the door after its step, `closing_speed` [rad/s] = -phi_dot before that step.
  Effect Step(std::int64_t now_ns, devices::LockRequestCode request, bool latched,
              double closing_speed);

  devices::LatchPosition latch() const { return latch_; }
  bool locked() const { return locked_; }
  const std::optional<LatchEvent>& last_latch() const { return last_latch_; }
  std::uint32_t slams() const { return slams_; }
  const DoorLockParams& params() const { return params_; }

 private:
  DoorLockParams params_;
  devices::LatchPosition latch_;
  bool locked_ = false;
  bool was_latched_;
  std::int64_t busy_until_ns_ = 0;  // end of RELEASING / CINCHING
  std::optional<LatchEvent> last_latch_;
  std::uint32_t slams_ = 0;
};

}  // namespace activedoor::sim::ecus
