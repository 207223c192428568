#include "activedoor/can/e2e_checker.h"

#include "activedoor/can/e2e_protector.h"

namespace activedoor::can {
namespace {

bool IsOk(E2eStatus s) { return s == E2eStatus::kOk || s == E2eStatus::kOkSomeLost; }
bool IsError(E2eStatus s) {
  return s == E2eStatus::kError || s == E2eStatus::kWrongSequence || s == E2eStatus::kNoNewData;
}

}  // namespace

const char* ToString(E2eStatus status) {
  switch (status) {
    case E2eStatus::kOk:
      return "OK";
    case E2eStatus::kOkSomeLost:
      return "OK_SOME_LOST";
    case E2eStatus::kRepeated:
      return "REPEATED";
    case E2eStatus::kWrongSequence:
      return "WRONG_SEQUENCE";
    case E2eStatus::kError:
      return "ERROR";
    case E2eStatus::kNoNewData:
      return "NO_NEW_DATA";
  }
  return "?";
}

const char* ToString(E2eState state) {
  switch (state) {
    case E2eState::kNoData:
      return "NODATA";
    case E2eState::kInit:
      return "INIT";
    case E2eState::kValid:
      return "VALID";
    case E2eState::kInvalid:
      return "INVALID";
  }
  return "?";
}

Status E2eCheckerConfig::Validate() const {
  auto fail = [](const std::string& what) { return Error{"E2E checker config: " + what}; };
  const int modulo = E2eCounterModulo(profile);
  if (max_delta_counter < 1 || max_delta_counter >= modulo) {
    return fail("max_delta_counter must be 1.." + std::to_string(modulo - 1) + " for " +
                ToString(profile) + ", is " + std::to_string(max_delta_counter));
  }
  if (timeout_ns <= 0) return fail("timeout_ns must be > 0");
  if (window_size < 1 || window_size > kMaxWindow) {
    return fail("window_size must be 1.." + std::to_string(kMaxWindow) + ", is " +
                std::to_string(window_size));
  }
  if (min_ok_init < 1 || min_ok_init > window_size)
    return fail("min_ok_init must be 1..window_size");
  if (min_ok_valid < 1 || min_ok_valid > window_size)
    return fail("min_ok_valid must be 1..window_size");
  if (min_ok_invalid < 1 || min_ok_invalid > window_size) {
    return fail("min_ok_invalid must be 1..window_size");
  }
  if (max_error_valid >= window_size || max_error_init >= window_size ||
      max_error_invalid >= window_size) {
    return fail("max_error_* must be below window_size");
  }
  // Entering VALID with fewer OKs than VALID needs would fall straight back to INVALID.
  if (min_ok_init < min_ok_valid) return fail("min_ok_init must be >= min_ok_valid");
  if (min_ok_invalid < min_ok_valid) return fail("min_ok_invalid must be >= min_ok_valid");
  return Status::Ok();
}

Expected<E2eCheckerConfig> E2eConfigFor(const Message& message, int timeout_cycles) {
  if (Status layout = ValidateE2eLayout(message); !layout) return Error{layout.message()};
  if (!message.cycle_time_ms) {
    return Error{message.name + " (" + Where(message) + "): no GenMsgCycleTime for the timeout"};
  }
  Expected<E2eProfile> profile = E2eProfileOf(message);
  if (!profile) return Error{profile.message()};
  E2eCheckerConfig config;
  config.profile = *profile;
  config.data_id = *message.e2e_data_id;
  config.timeout_ns = *message.cycle_time_ms * timeout_cycles * 1'000'000;
  struct Field {
    const char* attribute;
    std::uint8_t E2eCheckerConfig::*member;
  };
  static constexpr Field kFields[] = {
      {"E2EMaxDeltaCounter", &E2eCheckerConfig::max_delta_counter},
      {"E2EWindowSize", &E2eCheckerConfig::window_size},
      {"E2EMinOkStateInit", &E2eCheckerConfig::min_ok_init},
      {"E2EMaxErrorStateInit", &E2eCheckerConfig::max_error_init},
      {"E2EMinOkStateValid", &E2eCheckerConfig::min_ok_valid},
      {"E2EMaxErrorStateValid", &E2eCheckerConfig::max_error_valid},
      {"E2EMinOkStateInvalid", &E2eCheckerConfig::min_ok_invalid},
      {"E2EMaxErrorStateInvalid", &E2eCheckerConfig::max_error_invalid},
  };
  const std::string what = message.name + " (" + Where(message) + ")";
  for (const Field& field : kFields) {
    const Attribute* attribute = message.FindAttribute(field.attribute);
    if (attribute == nullptr) continue;
    const std::optional<std::int64_t> value = AttributeInt(attribute);
    if (!value || *value < 0 || *value > 255) {
      return Error{what + ": attribute " + field.attribute + " must be an integer 0..255"};
    }
    config.*field.member = static_cast<std::uint8_t>(*value);
  }
  if (Status valid = config.Validate(); !valid) return Error{what + ": " + valid.message()};
  return config;
}

E2eChecker::E2eChecker(const E2eCheckerConfig& config) : config_(config) {}

Expected<E2eChecker> E2eChecker::Create(const E2eCheckerConfig& config) {
  if (Status valid = config.Validate(); !valid) return Error{valid.message()};
  return E2eChecker(config);
}

void E2eChecker::Reset() {
  state_ = E2eState::kNoData;
  last_counter_.reset();
  last_fresh_ns_.reset();
  last_timeout_report_ns_.reset();
  window_fill_ = 0;
  window_next_ = 0;
}

E2eStatus E2eChecker::Classify(std::span<const std::uint8_t> payload, std::uint8_t& lost) {
  lost = 0;
  const E2eProfile profile = config_.profile;
  if (payload.size() < E2eHeaderSize(profile)) return E2eStatus::kError;
  const std::uint8_t counter = E2eReadCounter(profile, payload);
  const int modulo = E2eCounterModulo(profile);
  if (counter >= modulo) return E2eStatus::kError;  // P01's counter 15
  if (E2eReadCrc(profile, payload) != E2eComputeCrc(profile, config_.data_id, payload)) {
    return E2eStatus::kError;
  }
  if (!last_counter_) {
    last_counter_ = counter;
    return E2eStatus::kOk;  // first frame: nothing to compare with
  }
  const auto delta = static_cast<std::uint8_t>((counter + modulo - *last_counter_) % modulo);
  if (delta == 0) return E2eStatus::kRepeated;
  last_counter_ = counter;
  lost = static_cast<std::uint8_t>(delta - 1);
  if (delta == 1) return E2eStatus::kOk;
  if (delta <= config_.max_delta_counter) return E2eStatus::kOkSomeLost;
  return E2eStatus::kWrongSequence;
}

void E2eChecker::Record(E2eStatus status) {
  switch (status) {
    case E2eStatus::kOk:
      ++counters_.ok;
      break;
    case E2eStatus::kOkSomeLost:
      ++counters_.ok_some_lost;
      break;
    case E2eStatus::kRepeated:
      ++counters_.repeated;
      break;
    case E2eStatus::kWrongSequence:
      ++counters_.wrong_sequence;
      break;
    case E2eStatus::kError:
      ++counters_.error;
      break;
    case E2eStatus::kNoNewData:
      ++counters_.no_new_data;
      break;
  }
}

void E2eChecker::Advance(E2eStatus status) {
  if (state_ == E2eState::kNoData) {
    if (status == E2eStatus::kError || status == E2eStatus::kNoNewData) return;
    state_ = E2eState::kInit;
    window_fill_ = 0;
    window_next_ = 0;
  }
  window_[window_next_] = status;
  window_next_ = static_cast<std::uint8_t>((window_next_ + 1) % config_.window_size);
  if (window_fill_ < config_.window_size) ++window_fill_;
  int ok = 0, errors = 0;
  for (std::uint8_t i = 0; i < window_fill_; ++i) {
    ok += IsOk(window_[i]) ? 1 : 0;
    errors += IsError(window_[i]) ? 1 : 0;
  }
  switch (state_) {
    case E2eState::kNoData:
      break;
    case E2eState::kInit:
      if (errors > config_.max_error_init) {
        state_ = E2eState::kInvalid;
      } else if (ok >= config_.min_ok_init) {
        state_ = E2eState::kValid;
      }
      break;
    case E2eState::kValid:
      if (errors > config_.max_error_valid || ok < config_.min_ok_valid)
        state_ = E2eState::kInvalid;
      break;
    case E2eState::kInvalid:
      if (errors <= config_.max_error_invalid && ok >= config_.min_ok_invalid) {
        state_ = E2eState::kValid;
      }
      break;
  }
}

E2eResult E2eChecker::Check(std::span<const std::uint8_t> payload, std::int64_t now_ns) {
  E2eResult result;
  result.status = Classify(payload, result.lost_frames);
  if (IsOk(result.status)) {
    last_fresh_ns_ = now_ns;
    last_timeout_report_ns_.reset();
  }
  Record(result.status);
  counters_.lost_frames += result.lost_frames;
  Advance(result.status);
  result.state = state_;
  result.released = state_ == E2eState::kValid && IsOk(result.status);
  if (result.released) ++counters_.released;
  return result;
}

E2eResult E2eChecker::Judge(E2eStatus status) {
  E2eResult result;
  result.status = status;
  Record(status);
  Advance(status);
  result.state = state_;
  return result;
}

E2eResult E2eChecker::RejectMalformed() { return Judge(E2eStatus::kError); }

std::optional<E2eResult> E2eChecker::Poll(std::int64_t now_ns) {
  if (!last_fresh_ns_) return std::nullopt;  // NODATA until a first frame: nothing to miss
  if (now_ns - *last_fresh_ns_ <= config_.timeout_ns) return std::nullopt;
  if (last_timeout_report_ns_ && now_ns - *last_timeout_report_ns_ < config_.timeout_ns) {
    return std::nullopt;
  }
  last_timeout_report_ns_ = now_ns;
  return Judge(E2eStatus::kNoNewData);
}

}  // namespace activedoor::can
