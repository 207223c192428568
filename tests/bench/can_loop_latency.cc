// End-to-end latency of the door's control path on a (v)can interface:
//   DoorSensor_Fast on CAN -> hal.door_hal (drain, E2E, decode) -> sensor_frame over DDS ->
//   a trivial controller -> actuator_command over DDS -> hal (safety gate) -> Drive1_Command
// on CAN. Three processes: this one plays the sensor node and drive 1 on --interface
// (DoorSensor_Fast + Drive1_Feedback every 1 ms) and measures; it starts itself as the hal
// (`--role hal`: hal.door_hal on the interface, Fast DDS) and as the controller
// (`--role controller`: Fast DDS only).
//
// A sample is a step of the hinge angle to 0.5 + k mrad (k = 1..40, never the previous one);
// the controller answers every sensor_frame with torque = 1000 (phi - 0.5) Nm, so the first
// Drive1_Command carrying k Nm closes the loop. Latency = its arrival here - the send of the
// first frame with step k, both on this process's steady clock. It includes the hal's wait for
// its next 1 ms cycle on both passes (0..1 ms each), as on the car.
//
//   can_loop_latency [--interface vcan0] [--samples N] [--domain D] [--sensor-timeout MS]
// Needs the interface up as CAN FD (tools/vcan-sandbox does that). Prints median/p99/max; exit
// 1 only if the loop never closed.
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "activedoor/can/dbc_parser.h"
#include "activedoor/can/socket_can_bus.h"
#include "activedoor/devices/drive.h"
#include "activedoor/devices/sensor_node.h"
#include "activedoor/hal/door_hal.h"
#include "activedoor/msg/actuator.h"
#include "activedoor/msg/door_mode.h"
#include "activedoor/msg/sensor_frame.h"
#include "activedoor/runtime/executor.h"
#include "activedoor/runtime/fastdds_transport.h"
#include "activedoor/runtime/ports.h"
#include "activedoor/runtime/realtime_loop.h"
#include "latency_common.h"

namespace activedoor::bench {
namespace {

using namespace std::chrono_literals;
using Clock = std::chrono::steady_clock;

constexpr double kBaseAngle = 0.5;      // [rad]
constexpr double kAnglePerStep = 1e-3;  // [rad] per step k
constexpr int kSteps = 40;
constexpr auto kRunLimit = std::chrono::minutes(10);  // children; the parent kills them first

struct Options {
  std::string interface = "vcan0";
  int samples = 2000;
  int domain = 84;
  double sensor_timeout_ms = 50.0;  // loose: a loaded host or UML must not trip the gate
  std::string role;
};

// The trivial controller: one actuator_command per sensor_frame, and the door mode that lets
// motion control through.
class LoopController final : public runtime::Component {
 public:
  explicit LoopController(runtime::ComponentContext c) : Component(std::move(c)) {}

 private:
  void OnFrame(const msg::SensorFrame& f) {
    if (!mode_sent_) PublishMode();
    if (f.joint_angle().empty() || (f.valid_mask() & 1u) == 0) return;  // potentiometer
    command_.mode(msg::ACTUATOR_MODE_TORQUE);
    command_.source(msg::COMMAND_SOURCE_MOTION_CONTROL);
    command_.torque({std::round((f.joint_angle()[0] - kBaseAngle) / kAnglePerStep)});
    command_.input_stamp_ns(f.header().stamp_ns());
    (void)command_out_.Publish(command_);
  }
  void PublishMode() {
    msg::DoorMode m;
    m.state(msg::MODE_AUTO_OPEN);
    m.active_law(msg::LAW_MOTION_CONTROL);
    mode_sent_ = mode_out_.Publish(m).ok();
  }
  runtime::Input<msg::SensorFrame> frames_{*this, "sensor_frame", "control",
                                           [this](const msg::SensorFrame& f) { OnFrame(f); }};
  runtime::Output<msg::ActuatorCommand> command_out_{*this, "actuator_command", "control"};
  runtime::Output<msg::DoorMode> mode_out_{*this, "door_mode", "state"};
  runtime::Timer heartbeat_{*this, "mode", 100ms, [this] { PublishMode(); }};
  msg::ActuatorCommand command_;
  bool mode_sent_ = false;
};

int RunChild(const Options& o) {
  auto transport = runtime::CreateFastDdsTransport({o.domain, "can_loop_" + o.role});
  if (!transport) {
    std::cerr << o.role << ": " << transport.message() << "\n";
    return 1;
  }
  runtime::RealtimeLoop loop;
  runtime::Executor executor(loop, **transport, runtime::QosTable::Defaults(), "can_loop");
  runtime::Status added;
  if (o.role == "hal") {
    added = executor.Add(std::make_unique<hal::DoorHal>(executor.MakeContext("hal", "bench")),
                         {{"can_interface", o.interface},
                          {"door_lock", "false"},
                          {"sensor_timeout", std::to_string(o.sensor_timeout_ms)},
                          {"command_timeout", "100"},
                          {"torque_limit", "100"},
                          {"rate_limit", "1000000"}});
  } else {
    added =
        executor.Add(std::make_unique<LoopController>(executor.MakeContext("controller", "bench")));
  }
  if (!added || !executor.ActivateAll()) {
    std::cerr << o.role << ": " << (added ? "activation failed" : added.message()) << "\n";
    return 1;
  }
  loop.Run(kRunLimit);
  executor.ShutdownAll();
  return 0;
}

bool UnderUml() {
  std::ifstream cpuinfo("/proc/cpuinfo");
  std::string line;
  while (std::getline(cpuinfo, line)) {
    if (line.find("User Mode Linux") != std::string::npos) return true;
  }
  return false;
}

double Us(Clock::duration d) { return std::chrono::duration<double, std::micro>(d).count(); }

int Measure(const Options& o) {
  auto db = can::LoadDbc(ACTIVEDOOR_DOOR_DBC);
  if (!db) {
    std::cerr << db.message() << "\n";
    return 1;
  }
  auto bus = can::SocketCanBus::Open(o.interface);
  if (!bus) {
    std::cerr << "can_loop_latency: " << bus.message() << " (run inside tools/vcan-sandbox)\n";
    return 1;
  }
  auto fast = devices::SensorNodeFastCodec::Create(*db);
  auto feedback = devices::DriveFeedbackEncoder::Create(*db, 1);
  auto command = devices::DriveCommandDecoder::Create(*db, 1);
  if (!fast || !feedback || !command) return 1;

  const std::vector<std::string> common = {"--interface",      o.interface,
                                           "--domain",         std::to_string(o.domain),
                                           "--sensor-timeout", std::to_string(o.sensor_timeout_ms)};
  auto with_role = [&](const char* role) {
    std::vector<std::string> args = common;
    args.insert(args.end(), {"--role", role});
    return args;
  };
  ChildProcess hal_process = ChildProcess::SpawnSelf(with_role("hal"));
  ChildProcess controller_process = ChildProcess::SpawnSelf(with_role("controller"));

  std::vector<double> latencies_us;
  int lost = 0;
  int k = 1;
  Clock::time_point step_sent{};  // first frame of step k
  bool step_new = true;           // step k's first frame not sent yet
  bool closed_once = false;       // the loop answered at all (after discovery)
  const auto start = Clock::now();
  const auto give_up = start + std::chrono::minutes(4);
  RatePacer pacer(1ms);
  devices::DriveFeedback fb{
      .enabled = true, .brake_released = true, .ready = true, .temperature = 30.0};
  while (static_cast<int>(latencies_us.size()) < o.samples && Clock::now() < give_up) {
    pacer.Wait();
    auto s = fast->Encode(
        {.angle_valid = true, .accel_valid = true, .hinge_angle = kBaseAngle + kAnglePerStep * k});
    auto f = feedback->Encode(fb);
    if (!s || !f) return 1;
    (void)(*bus).Send(*s);
    if (step_new) {
      step_sent = Clock::now();
      step_new = false;
    }
    (void)(*bus).Send(*f);

    while (true) {
      auto r = (*bus).Receive();
      if (!r || !*r) break;
      const can::Frame& frame = (*r)->frame;
      if ((*r)->is_error() || frame.id != command->message().id) continue;
      devices::DriveCommand c;
      if (!command->Decode(frame, c) || !c.enable || std::abs(c.torque - k) > 0.005) continue;
      const auto now = Clock::now();
      if (closed_once) latencies_us.push_back(Us(now - step_sent));
      closed_once = true;  // the first answer includes discovery: not a sample
      k = k % kSteps + 1;
      step_new = true;
      break;
    }
    if (closed_once && !step_new && Clock::now() - step_sent > 500ms) {
      ++lost;
      k = k % kSteps + 1;
      step_new = true;
    }
  }
  if (latencies_us.empty()) {
    std::cerr << "can_loop_latency: the loop never closed within 4 minutes\n";
    return 1;
  }
  const int measured = static_cast<int>(latencies_us.size());
  const LatencyStats stats = Summarize(latencies_us);
  std::cout << "CAN -> hal -> DDS -> controller -> DDS -> hal -> CAN on "
            << o.interface << (UnderUml() ? " (inside User-Mode Linux)" : " (native)") << "\n";
  PrintStats(std::cout, "sensor frame to actuator frame", measured, stats);
  std::cout << "steps without an answer within 500 ms: " << lost << "\n";
  return 0;
}

}  // namespace
}  // namespace activedoor::bench

int main(int argc, char** argv) {
  activedoor::bench::Options o;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string arg = argv[i];
    if (arg == "--interface")
      o.interface = argv[i + 1];
    else if (arg == "--samples")
      o.samples = std::atoi(argv[i + 1]);
    else if (arg == "--domain")
      o.domain = std::atoi(argv[i + 1]);
    else if (arg == "--sensor-timeout")
      o.sensor_timeout_ms = std::atof(argv[i + 1]);
    else if (arg == "--role")
      o.role = argv[i + 1];
    else {
      std::cerr << "usage: " << argv[0]
                << " [--interface I] [--samples N] [--domain D] [--sensor-timeout MS]\n";
      return 2;
    }
  }
  if (o.samples < 1 || o.domain < 0 || o.domain > 231 || !(o.sensor_timeout_ms >= 1.0)) {
    std::cerr << "--samples >= 1, --domain 0..231, --sensor-timeout >= 1 ms\n";
    return 2;
  }
  if (!o.role.empty()) return activedoor::bench::RunChild(o);
  return activedoor::bench::Measure(o);
}
