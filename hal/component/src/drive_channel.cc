#include "activedoor/hal/drive_channel.h"

namespace activedoor::hal {

std::optional<DriveChannel> DriveChannel::Add(ChannelTable& table, const can::Database& db,
                                              int joint,
                                              std::pair<std::uint32_t, std::uint32_t> faults,
                                              std::int64_t timeout_ns,
                                              Feedback::Handlers handlers) {
  auto encoder = devices::DriveCommandEncoder::Create(db, joint);
  if (!encoder) {
    table.Fail(encoder.message());
    return std::nullopt;
  }
  Feedback* feedback = table.Add<devices::DriveFeedback>(
      devices::DriveFeedbackDecoder::Create(db, joint),
      {.fault_code = faults.first, .effect = "; drives in safe state", .timeout_ns = timeout_ns},
      std::move(handlers));
  if (feedback == nullptr) return std::nullopt;
  return DriveChannel{
      .encoder = std::move(*encoder), .feedback = feedback, .fault_code = faults.second};
}

void DriveChannel::Check(std::int64_t now_ns, HealthSink& health) {
  const devices::DriveFeedback& fb = feedback->value();
  const bool valid = feedback->valid(now_ns);
  const bool undecodable = valid && !feedback->usable(now_ns);
  faulted = undecodable || (valid && (fb.fault || fb.fault_code != 0));
  reported_code = faulted && !undecodable ? fb.fault_code : 0;
  const can::Message& m = feedback->message();
  if (undecodable) {
    health.Report(fault_code, Describe(m) + ": feedback " + feedback->reject_cause() + " (" +
                                  feedback->reject_detail() + "): drive treated as faulted");
  } else if (faulted) {
    // DriveN_Feedback's DriveNFb_FaultCode names its codes in its value table.
    const auto* signal = m.FindSignal(m.name.substr(0, m.name.find('_')) + "Fb_FaultCode");
    const auto* label = signal ? signal->FindLabel(fb.fault_code) : nullptr;
    health.Report(fault_code, Describe(m) + ": drive reports fault code " +
                                  std::to_string(fb.fault_code) +
                                  (label ? " (" + label->label + ")" : std::string()));
  } else if (valid) {
    health.Clear(fault_code);
  }
}

DrivesState Summarize(const std::vector<DriveChannel>& drives, std::int64_t now_ns) {
  DrivesState s{.usable = !drives.empty()};
  for (const DriveChannel& d : drives) {
    s.feedback.push_back(d.feedback->value());
    s.valid = s.valid && d.feedback->valid(now_ns);
    s.usable = s.usable && d.feedback->usable(now_ns);
    s.faulted = s.faulted || d.faulted;
    if (s.fault_code == 0) s.fault_code = d.reported_code;
  }
  return s;
}

}  // namespace activedoor::hal
