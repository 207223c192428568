// Plant step cost: how much faster than real time the simulator's plants run on one core.
// Prints median, p99 and max of single 1 kHz steps and the real-time factor (simulated time
// per unit of wall time, from the mean). A benchmark reports, it does not assert.
//
//   plant_bench [--steps N] [--params DIR]
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <functional>
#include <string>
#include <vector>

#include "activedoor/sim/door_geometry.h"
#include "activedoor/sim/runner/door_clearance.h"
#include "activedoor/sim/spindle_actuator.h"
#include "activedoor/sim/swing_door_plant.h"
#include "activedoor/sim/two_dof_door_plant.h"
#include "activedoor/sim/user/virtual_hand.h"

namespace {

using activedoor::sim::HandOutput;
using activedoor::sim::LoadSpindleParams;
using activedoor::sim::LoadSwingDoorParams;
using activedoor::sim::LoadTwoDofDoorParams;
using activedoor::sim::SpindleActuator;
using activedoor::sim::SwingDoorPlant;
using activedoor::sim::TwoDofDoorPlant;
using activedoor::sim::TwoDofInput;
using activedoor::sim::VirtualHand;

constexpr double kDt = 1e-3;  // 1 kHz plant step

struct Figures {
  double median_ns, p99_ns, max_ns, mean_ns;
};

// Times `steps` calls of `step` one by one (the clock read costs ~20 ns and is included).
Figures Time(int steps, const std::function<void(int)>& step) {
  std::vector<double> ns(static_cast<std::size_t>(steps));
  for (int i = 0; i < steps; ++i) {
    const auto t0 = std::chrono::steady_clock::now();
    step(i);
    const auto t1 = std::chrono::steady_clock::now();
    ns[static_cast<std::size_t>(i)] = std::chrono::duration<double, std::nano>(t1 - t0).count();
  }
  double sum = 0.0;
  for (double v : ns) sum += v;
  std::sort(ns.begin(), ns.end());
  const auto at = [&](double q) {
    return ns[static_cast<std::size_t>(q * static_cast<double>(ns.size() - 1))];
  };
  return {at(0.5), at(0.99), ns.back(), sum / static_cast<double>(ns.size())};
}

void Print(const char* name, const Figures& f) {
  std::printf("%-34s median %7.0f ns  p99 %7.0f ns  max %8.0f ns  real-time factor %7.0fx\n", name,
              f.median_ns, f.p99_ns, f.max_ns, kDt * 1e9 / f.mean_ns);
}

// A hand swings the door between 0.2 and 1.0 rad (through the detent), so the plant is
// mostly sliding, the expensive case.
Figures SwingDoor(const std::string& dir, int steps, bool spindle) {
  auto params = LoadSwingDoorParams(dir + "/swing_door_bmw3_like.yaml");
  if (!params) {
    std::fprintf(stderr, "%s\n", params.message().c_str());
    std::exit(1);
  }
  std::unique_ptr<activedoor::sim::DoorActuator> actuator;
  if (spindle) {
    auto sp = LoadSpindleParams(dir + "/spindle_actuator.yaml");
    if (!sp) std::exit(1);
    actuator = std::move(*SpindleActuator::Create(*sp));
  }
  auto plant = SwingDoorPlant::Create(*params, std::move(actuator));
  auto hand = VirtualHand::Create({});
  if (!plant || !hand) std::exit(1);
  plant->Reset({0.2, 0.0, false});
  double target = 1.0;
  return Time(steps, [&](int) {
    if (hand->mode() == VirtualHand::Mode::kIdle) {
      hand->MoveTo(target);
      target = target > 0.5 ? 0.2 : 1.0;
    }
    const HandOutput out = hand->Update(kDt, plant->state().angle, plant->state().velocity);
    plant->Step(kDt, {out.torque, spindle ? 2.0 : 0.0});
  });
}

// The hand pushes the door towards 0.7 and back to 0.2 rad with the wall of d2_1_wall.yaml in the
// way (first touch near 0.46 rad): every step measures the gap to the wall (the world's clearance
// table) and the plant integrates the contact when the door can reach it, as sim.scenario does.
Figures SwingDoorAgainstWall(const std::string& dir, int steps, int& contact_steps) {
  auto params = LoadSwingDoorParams(dir + "/swing_door_bmw3_like.yaml");
  auto geometry = activedoor::sim::DoorGeometry::Load(dir + "/door_geometry_bmw6.yaml");
  if (!params || !geometry) std::exit(1);
  activedoor::sim::Obstacle wall;
  wall.name = "wall";
  wall.center = {1.5, -1.583, 0.9};
  wall.size = {5.0, 0.2, 2.5};
  activedoor::sim::SwingDoorClearance clearance(*geometry, *params, {wall});
  clearance.Tabulate(-0.05, 1.3);
  auto plant = SwingDoorPlant::Create(*params);
  auto hand = VirtualHand::Create({});
  if (!plant || !hand) std::exit(1);
  plant->Reset({0.2, 0.0, false});
  std::vector<activedoor::sim::DoorContact> contacts;
  return Time(steps, [&](int i) {
    // The wall stops the door short of 0.7 rad, so the hand gets a new target every 2 s.
    if (i % 2000 == 0) hand->MoveTo((i / 2000) % 2 == 0 ? 0.7 : 0.2);
    const auto& st = plant->state();
    const HandOutput out = hand->Update(kDt, st.angle, st.velocity);
    contacts.clear();
    for (const auto& g : clearance.GapsWithin(st.angle, clearance.StepReach(st.velocity, kDt))) {
      contacts.push_back({.gap = g.gap, .material = {.stiffness = 1e6, .dissipation = 1.0}});
    }
    if (!contacts.empty()) ++contact_steps;
    plant->Step(kDt, {out.torque, 0.0}, contacts);
  });
}

Figures TwoDof(const std::string& file, int steps) {
  auto params = LoadTwoDofDoorParams(file);
  if (!params) {
    std::fprintf(stderr, "%s\n", params.message().c_str());
    std::exit(1);
  }
  auto plant = TwoDofDoorPlant::Create(*params);
  if (!plant) std::exit(1);
  plant->Reset({});
  TwoDofInput in;
  return Time(steps, [&](int i) {
    const double s = (i / 2000) % 2 == 0 ? 1.0 : -1.0;  // drive out and back every 2 s
    in.actuator_command = {20.0 * s, -10.0 * s};
    plant->Step(kDt, in);
  });
}

}  // namespace

int main(int argc, char** argv) {
  int steps = 200000;
  std::string dir = ACTIVEDOOR_SIM_PARAMS_DIR;
  for (int i = 1; i + 1 < argc; i += 2) {
    if (std::strcmp(argv[i], "--steps") == 0) steps = std::max(1000, std::atoi(argv[i + 1]));
    if (std::strcmp(argv[i], "--params") == 0) dir = argv[i + 1];
  }
  std::printf("plant step cost, %d steps of %.0f ms each, one thread\n", steps, kDt * 1e3);
  const Figures passive = SwingDoor(dir, steps, false);
  Print("1-DOF door (passive, hand-driven)", passive);
  int contact_steps = 0;
  const Figures wall = SwingDoorAgainstWall(dir, steps, contact_steps);
  Print("1-DOF door + contact with a wall", wall);
  std::printf("%-34s %.0f %% of the steps near or in contact; mean step %.2fx the passive door's\n",
              "", 100.0 * contact_steps / steps, wall.mean_ns / passive.mean_ns);
  Print("1-DOF door + spindle actuator", SwingDoor(dir, steps, true));
  Print("two-link door (tld_reference)", TwoDof(dir + "/tld_reference.yaml", steps));
  Print("pivotable sliding door", TwoDof(dir + "/psd_reference.yaml", steps));
  return 0;
}
