#include "activedoor/sim/ecus/door_lock_model.h"

#include <cmath>
#include <string>

namespace activedoor::sim::ecus {

using devices::LatchPosition;
using devices::LockRequestCode;

runtime::Status DoorLockParams::Validate() const {
  if (!(min_latch_speed >= 0.0) || !std::isfinite(min_latch_speed)) {
    return runtime::Error{"door lock: min_latch_speed must be >= 0 rad/s, is " +
                          std::to_string(min_latch_speed)};
  }
  if (!(max_latch_speed > min_latch_speed) || !std::isfinite(max_latch_speed)) {
    return runtime::Error{"door lock: max_latch_speed must be > min_latch_speed (" +
                          std::to_string(min_latch_speed) + " rad/s), is " +
                          std::to_string(max_latch_speed)};
  }
  if (release_time_ns < 0 || cinch_time_ns < 0) {
    return runtime::Error{"door lock: release_time_ns and cinch_time_ns must be >= 0"};
  }
  return {};
}

const char* ToString(LatchOutcome outcome) {
  switch (outcome) {
    case LatchOutcome::kMainLatch:
      return "main latch";
    case LatchOutcome::kPreLatch:
      return "pre-latch only (too slow)";
    case LatchOutcome::kSlam:
      return "main latch, slammed (too fast)";
  }
  return "?";
}

DoorLockModel::DoorLockModel(const DoorLockParams& params, bool initially_latched)
    : params_(params),
      latch_(initially_latched ? LatchPosition::kMainLatch : LatchPosition::kOpen),
      was_latched_(initially_latched) {}

DoorLockModel::Effect DoorLockModel::Step(std::int64_t now_ns, LockRequestCode request,
                                          bool latched, double closing_speed) {
  Effect effect;
  if (request == LockRequestCode::kLock) locked_ = true;
  if (request == LockRequestCode::kUnlock) locked_ = false;

  if (latched && !was_latched_) {  // the plant caught the door in this step
    LatchEvent e{.t_ns = now_ns, .speed = closing_speed, .outcome = LatchOutcome::kMainLatch};
    if (closing_speed < params_.min_latch_speed) {
      e.outcome = LatchOutcome::kPreLatch;
    } else if (closing_speed > params_.max_latch_speed) {
      e.outcome = LatchOutcome::kSlam;
      ++slams_;
    }
    last_latch_ = e;
    latch_ =
        e.outcome == LatchOutcome::kPreLatch ? LatchPosition::kPreLatch : LatchPosition::kMainLatch;
  }
  was_latched_ = latched;

  switch (latch_) {
    case LatchPosition::kPreLatch:
    case LatchPosition::kMainLatch:
      if (!latched) {
        latch_ = LatchPosition::kOpen;  // released behind the lock's back (test, scenario)
      } else if (request == LockRequestCode::kRelease && !locked_) {
        latch_ = LatchPosition::kReleasing;
        busy_until_ns_ = now_ns + params_.release_time_ns;
      } else if (request == LockRequestCode::kCinch && latch_ == LatchPosition::kPreLatch) {
        latch_ = LatchPosition::kCinching;
        busy_until_ns_ = now_ns + params_.cinch_time_ns;
      }
      break;
    case LatchPosition::kReleasing:
      if (now_ns >= busy_until_ns_) {
        effect.unlatch = latched;
        was_latched_ = false;
        latch_ = LatchPosition::kOpen;
      }
      break;
    case LatchPosition::kCinching:
      if (!latched) {
        latch_ = LatchPosition::kOpen;
      } else if (now_ns >= busy_until_ns_) {
        latch_ = LatchPosition::kMainLatch;
      }
      break;
    case LatchPosition::kOpen:
    case LatchPosition::kFault:
      break;
  }
  return effect;
}

}  // namespace activedoor::sim::ecus
