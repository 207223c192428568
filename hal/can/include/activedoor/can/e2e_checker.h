// Receiver side of the E2E protection (see e2e_protector.h): a per-frame check and the
// AUTOSAR-style state machine over a window of recent results, which releases data only
// while VALID. Time is passed in; nothing reads a clock.
//
// Per-frame status (Check), for the message's profile (e2e_protector.h):
//   kError          CRC wrong (corruption, masquerade / wrong data ID), P01 counter 15, short
//                   frame, or a malformed frame (RejectMalformed)
//   kRepeated       same counter as the last accepted frame (repetition, stuck sender)
//   kOk             counter advanced by 1
//   kOkSomeLost     counter advanced by 2..max_delta_counter: that many-1 frames were lost
//   kWrongSequence  counter advanced by more (loss beyond tolerance, insertion, reordering)
// and from Poll:
//   kNoNewData      no fresh frame (kOk / kOkSomeLost) for longer than timeout_ns
//                   (loss, delay, a silent sender); reported once per timeout period
//
// State machine (window of the last window_size results):
//   NODATA  -> INIT     on the first frame that is not kError
//   INIT    -> VALID    when ok >= min_ok_init and errors <= max_error_init
//           -> INVALID  when errors > max_error_init
//   VALID   -> INVALID  when ok < min_ok_valid or errors > max_error_valid
//   INVALID -> VALID    when ok >= min_ok_invalid and errors <= max_error_invalid
//   "ok" counts kOk and kOkSomeLost; "errors" count kError, kWrongSequence and kNoNewData;
//   kRepeated is neither, so sustained repetition starves the ok count.
// A frame's data is released only when the state after it is VALID and its own status is
// kOk or kOkSomeLost.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <span>

#include "activedoor/can/database.h"
#include "activedoor/can/e2e_protector.h"
#include "activedoor/can/status.h"

namespace activedoor::can {

enum class E2eStatus { kOk, kOkSomeLost, kRepeated, kWrongSequence, kError, kNoNewData };
enum class E2eState { kNoData, kInit, kValid, kInvalid };

const char* ToString(E2eStatus status);
const char* ToString(E2eState state);

struct E2eCheckerConfig {
  E2eProfile profile = E2eProfile::kP01;
  std::uint16_t data_id = 0;
  std::uint8_t max_delta_counter = 2;   // counter step accepted as kOk/kOkSomeLost (1..modulo-1)
  std::int64_t timeout_ns = 3'000'000;  // max age of the last fresh frame
  std::uint8_t window_size = 8;         // 1..kMaxWindow
  std::uint8_t min_ok_init = 4;         // >= min_ok_valid, so VALID holds once reached
  std::uint8_t max_error_init = 0;
  std::uint8_t min_ok_valid = 4;
  std::uint8_t max_error_valid = 1;
  std::uint8_t min_ok_invalid = 6;
  std::uint8_t max_error_invalid = 0;

  static constexpr std::uint8_t kMaxWindow = 32;

  // Checks the numbers fit together; errors name the field.
  Status Validate() const;
};

// A checker configuration for a protected message of the database: its profile and data ID, a
// timeout of
// `timeout_cycles` cycle times, and the state machine's numbers from the message attributes
// (BA_DEF_ BO_ with BA_DEF_DEF_ defaults in the DBC; a field without attribute keeps the
// default above):
//   E2EMaxDeltaCounter    max_delta_counter    E2EWindowSize          window_size
//   E2EMinOkStateInit     min_ok_init          E2EMaxErrorStateInit   max_error_init
//   E2EMinOkStateValid    min_ok_valid         E2EMaxErrorStateValid  max_error_valid
//   E2EMinOkStateInvalid  min_ok_invalid       E2EMaxErrorStateInvalid max_error_invalid
// Errors name the message, file:line and the attribute: not protected, no cycle time, a value
// outside 0..255, or numbers that do not fit together (E2eCheckerConfig::Validate).
Expected<E2eCheckerConfig> E2eConfigFor(const Message& message, int timeout_cycles = 3);

struct E2eResult {
  E2eStatus status = E2eStatus::kNoNewData;
  E2eState state = E2eState::kNoData;
  bool released = false;         // the frame's data may be used
  std::uint8_t lost_frames = 0;  // for kOkSomeLost / kWrongSequence: counter step - 1
};

struct E2eCounters {
  std::uint64_t ok = 0, ok_some_lost = 0, repeated = 0, wrong_sequence = 0, error = 0,
                no_new_data = 0, lost_frames = 0, released = 0;
};

class E2eChecker {
 public:
  // `config` must be valid (see E2eCheckerConfig::Validate); Create checks it.
  explicit E2eChecker(const E2eCheckerConfig& config);
  static Expected<E2eChecker> Create(const E2eCheckerConfig& config);

  // One received frame payload at `now_ns`.
  E2eResult Check(std::span<const std::uint8_t> payload, std::int64_t now_ns);

  // A frame that cannot carry this message at all (wrong CAN/CAN FD format, wrong length),
  // found before its E2E fields are read: counts as kError, like a wrong CRC, so a stream of
  // malformed frames never reaches VALID and drives VALID to INVALID.
  E2eResult RejectMalformed();

  // Call every receive cycle: reports kNoNewData (and feeds the state machine) when the last
  // fresh frame is older than the timeout; nullopt otherwise.
  std::optional<E2eResult> Poll(std::int64_t now_ns);

  // Back to NODATA, e.g. after the sender was restarted.
  void Reset();

  E2eState state() const { return state_; }
  const E2eCounters& counters() const { return counters_; }
  const E2eCheckerConfig& config() const { return config_; }

 private:
  E2eStatus Classify(std::span<const std::uint8_t> payload, std::uint8_t& lost);
  void Record(E2eStatus status);
  void Advance(E2eStatus status);
  // Counts and advances by a status that carries no data (malformed frame, timeout).
  E2eResult Judge(E2eStatus status);

  E2eCheckerConfig config_;
  E2eState state_ = E2eState::kNoData;
  std::optional<std::uint8_t> last_counter_;
  std::optional<std::int64_t> last_fresh_ns_;  // last kOk / kOkSomeLost frame
  std::optional<std::int64_t> last_timeout_report_ns_;
  std::array<E2eStatus, E2eCheckerConfig::kMaxWindow> window_{};
  std::uint8_t window_fill_ = 0;
  std::uint8_t window_next_ = 0;
  E2eCounters counters_;
};

}  // namespace activedoor::can
