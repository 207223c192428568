// state_machine: the cost of one control cycle of the door's discrete state control.
//   DoorModeLogic::Step    signal derivation + table lookup + outputs, on a door that opens,
//                          is touched, stops, is let go and closes again, over and over
//   table lookup           DoorStateMachine::Find of the table's last row (the longest scan)
//   lock-step 1 ms tick    a publisher of door_estimate + sensor_frame with and without
//                          door.state_machine subscribed; the difference is the component's
//                          share (callbacks, evaluation, publish-on-change)
// Prints median, p99 and max per call; a benchmark reports, it does not assert.
//
//   state_machine_bench [--cycles N]
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <functional>
#include <vector>

#include "activedoor/runtime/executor.h"
#include "activedoor/runtime/lockstep.h"
#include "activedoor/state_machine/door_state_machine_component.h"
#include "simple_door.h"

namespace {

using namespace activedoor;
using namespace std::chrono_literals;
using state_machine::testing::SimpleDoor;

struct Figures {
  double median_ns, p99_ns, max_ns;
};

Figures Time(int n, const std::function<void()>& call) {
  std::vector<double> ns(static_cast<std::size_t>(n));
  for (auto& v : ns) {
    const auto t0 = std::chrono::steady_clock::now();
    call();
    const auto t1 = std::chrono::steady_clock::now();
    v = std::chrono::duration<double, std::nano>(t1 - t0).count();
  }
  std::sort(ns.begin(), ns.end());
  return {ns[ns.size() / 2],
          ns[static_cast<std::size_t>(0.99 * static_cast<double>(ns.size() - 1))], ns.back()};
}

void Print(const char* name, const Figures& f) {
  std::printf("%-44s median %7.0f ns  p99 %7.0f ns  max %8.0f ns\n", name, f.median_ns, f.p99_ns,
              f.max_ns);
}

// Steps the mode logic through open, touch, hand mode, let go, close: every branch of a cycle.
Figures LogicStep(int cycles) {
  SimpleDoor door({}, 0.3);
  int phase_step = 0;
  return Time(cycles, [&] {
    ++phase_step;
    using state_machine::Mode;
    using state_machine::Request;
    switch (door.mode()) {
      case Mode::kReady:
        door.Request(door.in.position > 0.6 ? Request::kAutoClose : Request::kAutoOpen);
        door.in.touch = false;
        break;
      case Mode::kAutoOpen:
        if (phase_step % 700 == 0) door.in.touch = true;
        break;
      case Mode::kHandMode:
        door.in.touch = false;
        break;
      default:
        break;
    }
    door.Step();
  });
}

Figures TableLookup(int cycles) {
  const state_machine::GuardContext context;
  const state_machine::Transition* found = nullptr;
  Figures f = Time(cycles, [&] {
    found = state_machine::DoorStateMachine::Find(state_machine::Mode::kSafeState,
                                                  state_machine::Signal::kReset, context);
  });
  if (found == nullptr) std::exit(1);
  return f;
}

class EstimatePublisher final : public runtime::Component {
 public:
  explicit EstimatePublisher(runtime::ComponentContext c) : Component(std::move(c)) {}

 private:
  void Tick() {
    msg::SensorFrame f;
    f.latch_state(msg::LATCH_OPEN);
    (void)frame_.Publish(f);
    msg::DoorEstimate e;
    e.position({0.5});
    e.velocity({0.0});
    e.valid(true);
    (void)estimate_.Publish(e);
  }
  runtime::Output<msg::SensorFrame> frame_{*this, "sensor_frame", "control"};
  runtime::Output<msg::DoorEstimate> estimate_{*this, "door_estimate", "control"};
  runtime::Timer tick_{*this, "tick", 1ms, [this] { Tick(); }};
};

Figures LockstepTick(int cycles, bool with_state_machine) {
  runtime::LockstepLoop loop;
  runtime::LockstepTransport transport{loop};
  runtime::Executor executor(loop, transport, runtime::QosTable::Defaults(), "bench_ecu");
  auto add = [&](auto component) {
    if (!executor.Add(std::move(component), {})) std::exit(1);
  };
  add(std::make_unique<EstimatePublisher>(executor.MakeContext("feeder", "front_left", {}, 1)));
  if (with_state_machine) {
    add(std::make_unique<state_machine::DoorStateMachineComponent>(
        executor.MakeContext("state_machine", "front_left", {}, 1)));
  }
  if (!executor.ActivateAll()) std::exit(1);
  loop.RunFor(500ms);  // out of SAFE_STATE
  return Time(cycles, [&] { loop.RunFor(1ms); });
}

}  // namespace

int main(int argc, char** argv) {
  int cycles = 200000;
  for (int i = 1; i + 1 < argc; ++i) {
    if (std::strcmp(argv[i], "--cycles") == 0) cycles = std::atoi(argv[i + 1]);
  }
  runtime::Logger::SetMinLevel(runtime::Logger::Level::kWarn);
  Print("DoorModeLogic::Step", LogicStep(cycles));
  Print("table lookup (last row)", TableLookup(cycles));
  const Figures base = LockstepTick(cycles / 4, false);
  const Figures with = LockstepTick(cycles / 4, true);
  Print("lock-step 1 ms tick, publisher only", base);
  Print("lock-step 1 ms tick, + door.state_machine", with);
  std::printf("door.state_machine share of a tick (median): %.0f ns\n",
              with.median_ns - base.median_ns);
  return 0;
}
