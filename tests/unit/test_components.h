// Small components for the runtime's tests: a periodic publisher and a recording subscriber.
#pragma once

#include <atomic>
#include <chrono>
#include <random>
#include <vector>

#include "activedoor/msg/actuator.h"
#include "activedoor/msg/door_mode.h"
#include "activedoor/msg/sensor_frame.h"
#include "activedoor/runtime/executor.h"
#include "activedoor/runtime/lockstep.h"
#include "activedoor/runtime/ports.h"

namespace activedoor::testing {

using namespace std::chrono_literals;

// Publishes a frame every `period` whose angle is a random walk drawn from the component's
// seeded generator, so outputs depend on the seed and on nothing else.
class Talker final : public runtime::Component {
 public:
  explicit Talker(runtime::ComponentContext c, std::string qos_class = "control")
      : Component(std::move(c)), out_(*this, "sensor_frame", std::move(qos_class)) {}

  runtime::Parameter<std::int64_t> period_ms{*this,
                                             {.name = "period_ms",
                                              .unit = "ms",
                                              .default_value = std::int64_t{10},
                                              .min = 1.0,
                                              .max = 1000.0,
                                              .description = "period"}};
  runtime::Parameter<bool> flag{
      *this, {.name = "flag", .default_value = false, .description = "a boolean"}};
  runtime::Parameter<std::string> label{
      *this, {.name = "label", .default_value = std::string("x"), .description = "a string"}};
  int ticks = 0;

 private:
  runtime::Status OnConfigure() override {
    tick_.set_period(std::chrono::milliseconds(period_ms.value()));
    return {};
  }
  void Tick() {
    ++ticks;
    angle_ += std::normal_distribution<double>(0.0, 0.01)(random());
    frame_.joint_angle({angle_});
    (void)out_.Publish(frame_);
  }
  runtime::Output<msg::SensorFrame> out_;
  runtime::Timer tick_{*this, "tick", 10ms, [this] { Tick(); }};
  msg::SensorFrame frame_;
  double angle_ = 0.0;
};

class Listener final : public runtime::Component {
 public:
  explicit Listener(runtime::ComponentContext c, std::string qos_class = "control")
      : Component(std::move(c)),
        in_(*this, "sensor_frame", std::move(qos_class), [this](const msg::SensorFrame& f) {
          received.push_back(f);
          ++received_count;
        }) {
    in_.set_on_deadline_missed([this] { ++deadline_callbacks; });
    in_.set_on_writer_lost([this] { ++writer_lost_callbacks; });
  }
  std::vector<msg::SensorFrame> received;
  std::atomic<int> received_count{0};  // readable from other threads while running
  int deadline_callbacks = 0;
  int writer_lost_callbacks = 0;
  const runtime::Input<msg::SensorFrame>& input() const { return in_; }

 private:
  runtime::Input<msg::SensorFrame> in_;
};

// Stands in for the state machine and motion control in front of a hal: every millisecond a
// door_mode (`mode`; motion control is its law unless SAFE_STATE) and a torque command of
// `torque` [N m] from motion control.
class HalDriver final : public runtime::Component {
 public:
  explicit HalDriver(runtime::ComponentContext c) : Component(std::move(c)) {}
  double torque = 0.0;
  msg::DoorModeState mode = msg::MODE_AUTO_OPEN;
  msg::LockRequest lock_request = msg::LOCK_REQUEST_NONE;

 private:
  void Tick() {
    msg::DoorMode m;
    m.state(mode);
    m.active_law(mode == msg::MODE_SAFE_STATE ? msg::LAW_NONE : msg::LAW_MOTION_CONTROL);
    m.lock_request(lock_request);
    (void)mode_.Publish(m);
    msg::ActuatorCommand c;
    c.mode(msg::ACTUATOR_MODE_TORQUE);
    c.source(msg::COMMAND_SOURCE_MOTION_CONTROL);
    c.torque({torque});
    (void)command_.Publish(c);
  }
  runtime::Output<msg::ActuatorCommand> command_{*this, "actuator_command", "control"};
  runtime::Output<msg::DoorMode> mode_{*this, "door_mode", "state"};
  runtime::Timer tick_{*this, "tick", 1ms, [this] { Tick(); }};
};

// One lock-step world: loop, transport and executor.
struct LockstepWorld {
  runtime::LockstepLoop loop;
  runtime::LockstepTransport transport{loop};
  runtime::Executor executor;
  std::string door = "front_left";  // the door of the components Add creates next
  explicit LockstepWorld(runtime::QosTable qos = runtime::QosTable::Defaults())
      : executor(loop, transport, std::move(qos), "test_ecu") {}

  template <class C, class... Args>
  C& Add(const std::string& name, const runtime::ParameterMap& params = {}, std::uint64_t seed = 1,
         Args&&... args) {
    auto c = std::make_unique<C>(executor.MakeContext(name, door, {}, seed),
                                 std::forward<Args>(args)...);
    C& ref = *c;
    runtime::Status s = executor.Add(std::move(c), params);
    if (!s) throw std::runtime_error(s.message());
    return ref;
  }
};

}  // namespace activedoor::testing
