// sim.scenario: the world a scenario describes, around the door's control stack. It owns the
// simulated door ECUs (DoorEcuSimulator on a CAN bus, as sim.door_ecus) and, around them,
// what the scenario scripts: the user's hand and touches, the remote control's buttons, the
// obstacles and injected faults. The obstacles reach the door only through its sensors (the
// ultrasonic array below; perception.collision turns obstacle_set into collision_state and
// clamping_warning); the world keeps them as ground truth to judge the expectations (the
// trace's phi_obs and clearances). With `ground_truth_obstacles` (activedoor sim
// --ground-truth-obstacles, or a scenario's simulation.ground_truth_obstacles) it also
// publishes the true primitives as obstacle_set, source SOURCE_SIMULATION, every 20 ms. The
// scenario's commands are presses of the remote control's buttons (RemoteControl_Buttons on the CAN
// bus, decoded by the hal); a scenario's user profile goes out on user_command. It records the run
// (RunTrace) and, on deactivation, checks the scenario's expectations and writes the run folder
// when `run_dir` is set.
//
// Obstacles are solid: every step, each obstacle the door can reach within the step becomes a
// contact of the plant (door_contact.h), its gap linearised about the door's angle — rigid
// ones with the contact_stiffness / contact_dissipation material, body parts as springs of
// their stiffness. The trace records every obstacle's gap and force and each contact's start.
//
// The ultrasonic array (Ultrasonic_Distance, via the simulator, every 20 ms from the first
// cycle): each channel's distance is the Euclidean distance from its mount point (obstacle
// detection's default mounts, obstacle_detection/ultrasonic_array.h, placed with SwingDoorPose
// at the true angle) to
// the nearest rigid obstacle surface (SignedDistance, obstacles moved to time t). That stands
// in for "the nearest echo within the sensor's cone": it ignores the cone (an obstacle beside
// or behind the sensor echoes too) and the body boxes. Beyond 4.0 m, inside an obstacle below
// 0 m -> 0, or without obstacles: no echo.
//
// Faults: 1 CAN send/receive error, 2 frame encode error.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "activedoor/can/can_bus.h"
#include "activedoor/can/in_process_bus.h"
#include "activedoor/devices/remote_control.h"
#include "activedoor/hal/can_bus_parameters.h"
#include "activedoor/msg/actuator.h"
#include "activedoor/msg/door_estimate.h"
#include "activedoor/msg/door_mode.h"
#include "activedoor/msg/obstacle_set.h"
#include "activedoor/msg/user_command.h"
#include "activedoor/runtime/ports.h"
#include "activedoor/sim/ecus/door_ecu_simulator.h"
#include "activedoor/sim/runner/door_clearance.h"
#include "activedoor/sim/runner/expectations.h"
#include "activedoor/sim/runner/run_trace.h"
#include "activedoor/sim/scenarios/scenario.h"
#include "activedoor/sim/user/scripted_user.h"
#include "activedoor/sim/user/virtual_hand.h"

namespace activedoor::sim {

class ScenarioWorld final : public runtime::Component {
 public:
  explicit ScenarioWorld(runtime::ComponentContext context);
  ~ScenarioWorld() override;
  ScenarioWorld(const ScenarioWorld&) = delete;
  ScenarioWorld& operator=(const ScenarioWorld&) = delete;
  ScenarioWorld(ScenarioWorld&&) = delete;
  ScenarioWorld& operator=(ScenarioWorld&&) = delete;

  enum FaultCode : std::uint32_t { kFaultBus = 1, kFaultEncode = 2 };

  const Scenario& scenario() const { return *scenario_; }
  const RunTrace& trace() const { return trace_; }
  // Filled when the component is deactivated (the end of the run).
  const std::vector<ExpectationResult>& results() const { return results_; }
  const ecus::DoorEcuSimulator* simulator() const { return simulator_ ? &*simulator_ : nullptr; }
  // Wall-clock seconds the run took, for the report (set by the caller before deactivation).
  void set_wall_time(double seconds, std::string mode) {
    wall_s_ = seconds;
    run_mode_ = std::move(mode);
  }

 private:
  runtime::Status OnConfigure() override;
  runtime::Status OnDeactivate() override;
  void Cycle();
  void OnMode(const msg::DoorMode& mode);
  void ApplyScript(double t);
  void InjectFault(FaultKind kind);
  void PressButtons(double t);
  void RefreshPhiObs(double t);
  void PublishTrueObstacles(double t);
  void ExchangeFrames(std::int64_t now);
  void MeasureUltrasonic(double t, double angle);
  void SetContacts(double dt, double angle, double velocity);
  void MeasureContacts(double t, double velocity_before);
  void Record(double t, const ecus::DriveOutput& drive);

  hal::CanBusParameters can_bus_{*this};
  runtime::Parameter<std::string> scenario_path_{*this,
                                                 {.name = "scenario",
                                                  .default_value = std::string(""),
                                                  .description = "scenario YAML file (required)"}};
  runtime::Parameter<std::string> params_dir_{
      *this,
      {.name = "params_dir",
       .default_value = std::string(""),
       .description = "directory of the scenario's parameter files; empty: the source tree's "
                      "sim/params"}};
  runtime::Parameter<std::string> run_dir_{
      *this,
      {.name = "run_dir",
       .default_value = std::string(""),
       .description = "run folder written at the end (trace, summary, plots); empty: none"}};
  runtime::Parameter<double> max_opening_{
      *this,
      {.name = "max_opening",
       .unit = "rad",
       .default_value = 1.2,
       .min = 0.1,
       .max = 1.5,
       .description = "largest opening of the door, phi_obs without obstacles"}};
  runtime::Parameter<double> collision_margin_{
      *this,
      {.name = "collision_margin",
       .unit = "m",
       .default_value = 0.03,
       .min = 0.0,
       .max = 0.5,
       .description = "clearance kept from rigid obstacles when computing phi_obs"}};
  runtime::Parameter<bool> ground_truth_param_{
      *this,
      {.name = "ground_truth_obstacles",
       .default_value = false,
       .description = "also publish the true obstacles as obstacle_set (source SIMULATION): "
                      "for comparisons with sensing, not a sensor"}};
  runtime::Parameter<double> start_delay_{
      *this,
      {.name = "start_delay",
       .unit = "s",
       .default_value = 0.0,
       .min = 0.0,
       .max = 60.0,
       .description = "the door ECUs run this long before the scenario's time 0 (lets separate "
                      "processes discover each other and the stack settle)"}};
  runtime::Parameter<double> step_{
      *this,
      {.name = "step",
       .unit = "s",
       .default_value = 0.0,
       .min = 0.0,
       .max = 0.02,
       .description = "period of the simulated door ECUs (plant step and frames); 0: the "
                      "scenario's step. Real-time rigs too slow for 1 kHz run the door slower"}};
  runtime::Parameter<double> contact_stiffness_{
      *this,
      {.name = "contact_stiffness",
       .unit = "N/m",
       .default_value = 1e6,
       .min = 1e3,
       .max = kMaxContactStiffness,
       .description = "stiffness k of the door's contact with a rigid obstacle (Hunt-Crossley, "
                      "door_contact.h); 1e6: a door edge on a post stops from 2 m/s within 1 cm"}};
  runtime::Parameter<double> contact_dissipation_{
      *this,
      {.name = "contact_dissipation",
       .unit = "s/m",
       .default_value = 1.0,
       .min = 0.0,
       .max = 10.0,
       .description = "Hunt-Crossley damping alpha of rigid contact; the restitution depends on "
                      "alpha v only: 0.75, 0.59, 0.41, 0.31 at alpha v = 0.5, 1, 2, 3"}};
  runtime::Parameter<double> touch_force_{
      *this,
      {.name = "touch_force",
       .unit = "N",
       .default_value = 5.0,
       .min = 0.0,
       .max = 90.0,
       .description = "contact force of a scripted touch (no torque)"}};

  runtime::Output<msg::UserCommand> user_command_{*this, "user_command", "command"};
  runtime::Output<msg::ObstacleSet> true_obstacles_{*this, "obstacle_set", "control"};
  runtime::Input<msg::DoorMode> door_mode_{*this, "door_mode", "state",
                                           [this](const msg::DoorMode& m) { OnMode(m); }};
  runtime::Input<msg::DoorEstimate> estimate_{*this, "door_estimate", "control"};
  runtime::Input<msg::ActuatorStatus> actuator_status_{*this, "actuator_status", "control"};
  runtime::Timer cycle_{*this, "cycle", std::chrono::milliseconds(1), [this] { Cycle(); }};

  std::optional<Scenario> scenario_;
  std::optional<SwingDoorParams> door_;
  std::optional<SwingDoorClearance> clearance_;
  std::optional<ecus::DoorEcuSimulator> simulator_;
  std::optional<VirtualHand> hand_;
  ScriptedUser scripted_;
  std::unique_ptr<can::CanBus> bus_;
  can::InProcessBus* inproc_ = nullptr;
  std::vector<can::Frame> received_;

  std::optional<std::int64_t> start_ns_;
  std::size_t next_action_ = 0;
  std::size_t next_command_ = 0;
  std::size_t next_fault_ = 0;
  struct Press {
    DoorSignal signal;
    double until;  // [s]
  };
  std::vector<Press> presses_;
  devices::RemoteButtons buttons_;
  bool buttons_sent_ = false;
  bool profile_sent_ = false;
  double touch_until_ = -1.0;
  double phi_obs_ = 0.0;
  double last_obstacles_t_ = -1.0;
  double next_true_obstacles_t_ = -1e9;
  bool ground_truth_obstacles_ = false;
  double next_ultrasonic_t_ = -1e9;
  std::vector<ObstacleGap> contact_gaps_;  // of each contact given to the plant this step
  std::vector<double> obstacle_forces_;    // [N] per obstacle, this step
  std::vector<double> obstacle_gaps_;      // [m] per obstacle, after this step
  double obstacle_force_ = 0.0;
  double clamping_force_ = 0.0;
  double obstacle_torque_ = 0.0;
  double hand_force_ = 0.0;
  double user_torque_ = 0.0;
  double rigid_clearance_ = 0.0;
  int mode_ = -1;
  RunTrace trace_;
  std::vector<ExpectationResult> results_;
  double wall_s_ = 0.0;
  std::string run_mode_ = "lock-step";
};

}  // namespace activedoor::sim
