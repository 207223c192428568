#include "activedoor/sim/runner/scenario_world.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <utility>

#include "activedoor/obstacle_detection/ultrasonic_array.h"
#include "activedoor/sim/door_pose.h"
#include "activedoor/sim/ecus/bus_exchange.h"
#include "activedoor/sim/runner/run_report.h"
#include "activedoor/sim/scenarios/scenario_loader.h"

namespace activedoor::sim {
namespace {

// A moving obstacle's true phi_obs is recomputed every kPhiObsRefresh (expectations.h, whose
// phi_obs checks rely on it).
constexpr double kMovingObstacleRefresh = kPhiObsRefresh;
constexpr double kTrueObstaclesPeriod = 0.02;  // [s] as often as the ultrasonic array reports
constexpr double kPressTime = 0.1;             // [s] a brief press of a remote-key button
constexpr double kUltrasonicPeriod = 0.02;     // [s] a new measurement per Ultrasonic_Distance

double Seconds(std::int64_t ns) { return static_cast<double>(ns) * 1e-9; }

}  // namespace

ScenarioWorld::ScenarioWorld(runtime::ComponentContext context) : Component(std::move(context)) {}

void ScenarioWorld::OnMode(const msg::DoorMode& m) {
  const int mode = static_cast<int>(m.state());
  if (mode == mode_) return;
  trace_.modes.push_back(
      {.t = start_ns_ ? Seconds(Now().count() - *start_ns_) : 0.0, .from = mode_, .to = mode});
  mode_ = mode;
}

ScenarioWorld::~ScenarioWorld() = default;

runtime::Status ScenarioWorld::OnConfigure() {
  if (scenario_path_.value().empty()) {
    return runtime::Error{"parameter scenario: required (the scenario YAML file)"};
  }
  const std::string dir = params_dir_.value().empty() ? std::string(ACTIVEDOOR_DEFAULT_PARAMS_DIR)
                                                      : params_dir_.value();
  auto scenario = LoadScenario(scenario_path_.value(), dir);
  if (!scenario) return runtime::Error{"parameter scenario: " + scenario.message()};
  if (scenario->door.kind != DoorKind::kSwing) {
    return runtime::Error{"parameter scenario: " + scenario_path_.value() + ": door type " +
                          ToString(scenario->door.kind) +
                          ": this simulator runs the 1-DOF swing door only"};
  }
  scenario_.emplace(std::move(*scenario));
  auto door = LoadSwingDoorParams(scenario_->door.params_path);
  if (!door) return runtime::Error{"scenario door.params: " + door.message()};
  door_.emplace(std::move(*door));

  phi_obs_ = max_opening_.value();
  ground_truth_obstacles_ = ground_truth_param_.value() || scenario_->ground_truth_obstacles;
  next_true_obstacles_t_ = -1e9;
  clearance_.reset();
  trace_.obstacles.clear();
  for (const Obstacle& o : scenario_->obstacles) {
    trace_.obstacles.push_back({.name = o.name, .rigid = o.stiffness == 0});
  }
  obstacle_gaps_.assign(scenario_->obstacles.size(), std::numeric_limits<double>::infinity());
  obstacle_forces_.assign(scenario_->obstacles.size(), 0.0);
  std::optional<DoorGeometry> geometry;
  if (!scenario_->door.geometry_path.empty()) {
    auto loaded = DoorGeometry::Load(scenario_->door.geometry_path);
    if (!loaded) return runtime::Error{"scenario door.geometry: " + loaded.message()};
    geometry.emplace(std::move(*loaded));
    // The body is rigid and the door swings past it: a hull that passes into a body box on the
    // way from the latch to the end stop is a wrong geometry or hinge, not a scene to simulate.
    if (const auto overlap =
            FindBodyOverlap(*geometry, *door_, door_->latch.angle, door_->end_stop.max_angle)) {
      return runtime::Error{"scenario door.geometry: " + scenario_->door.geometry_path +
                            ": the door passes into body box '" + overlap->box + "' at " +
                            std::to_string(overlap->angle) + " rad (with door.params " +
                            scenario_->door.params_path + ")"};
    }
  }
  if (!scenario_->obstacles.empty()) {
    if (!geometry) {
      return runtime::Error{"parameter scenario: " + scenario_->file +
                            ": obstacles need door.geometry (the door hull)"};
    }
    clearance_.emplace(*geometry, *door_, scenario_->obstacles);
    // The door never leaves [-0.05, max_opening + 0.1] rad (packing and end stop). The table
    // also serves the sweep for phi_obs, so the door is checked once per angle.
    clearance_->Tabulate(-0.05, max_opening_.value() + 0.1);
    phi_obs_ = clearance_->FirstContact(0.0, max_opening_.value(), collision_margin_.value());
  }

  auto hand = VirtualHand::Create({});
  if (!hand) return hand.status();
  hand_.emplace(std::move(*hand));

  auto db = can_bus_.LoadDatabase();
  if (!db) return db.status();
  ecus::DoorEcuConfig config;
  config.door = *door_;
  config.inclination = scenario_->vehicle;
  config.initial_angle = scenario_->door.initial_angle;
  config.initially_latched = scenario_->door.initially_latched;
  config.drive_fitted = !scenario_->door.passive;
  config.seed = scenario_->seed;
  if (step_.value() > 0) scenario_->step = step_.value();
  config.step_ns = static_cast<std::int64_t>(std::llround(scenario_->step * 1e9));
  // The drive's safe torque off waits for at least three missing command frames.
  config.command_timeout_ns = std::max(config.command_timeout_ns, 3 * config.step_ns);
  auto simulator = ecus::DoorEcuSimulator::Create(std::move(*db), config);
  if (!simulator) return runtime::Error{simulator.message()};
  simulator_.emplace(std::move(*simulator));
  cycle_.set_period(std::chrono::nanoseconds(config.step_ns));

  auto bus = can_bus_.OpenBus(&inproc_);
  if (!bus) return bus.status();
  bus_ = std::move(*bus);
  trace_.hal_in_step = inproc_ != nullptr;
  return {};
}

void ScenarioWorld::PressButtons(double t) {
  if (t >= 0.0 && !profile_sent_ && !scenario_->profile.empty()) {
    profile_sent_ = true;
    // The profile of manual operation goes out as a user_command; the buttons go over CAN.
    msg::UserCommand c;
    c.request(msg::REQUEST_NONE);
    c.input(msg::INPUT_SIMULATED_USER);
    c.profile().name(scenario_->profile);
    (void)user_command_.Publish(c);
  }
  const auto& commands = scenario_->commands;
  for (; next_command_ < commands.size() && commands[next_command_].at <= t; ++next_command_) {
    const sim::Command& c = commands[next_command_];
    // AO, AC and EMERGENCY are pressed briefly; APO and APC are held for their duration.
    presses_.push_back({c.signal, c.at + (c.duration > 0 ? c.duration : kPressTime)});
  }
  devices::RemoteButtons buttons{.source = devices::ButtonSource::kRemoteKey};
  for (const Press& p : presses_) {
    if (t >= p.until) continue;
    switch (p.signal) {
      case DoorSignal::kAutoOpen:
        buttons.auto_open = true;
        break;
      case DoorSignal::kAutoClose:
        buttons.auto_close = true;
        break;
      case DoorSignal::kAutoPushOpen:
        buttons.push_open = true;
        break;
      case DoorSignal::kAutoPushClose:
        buttons.push_close = true;
        break;
      case DoorSignal::kEmergency:
        buttons.emergency = true;
        break;
    }
  }
  std::erase_if(presses_, [t](const Press& p) { return t >= p.until; });
  if (!buttons_sent_ || !(buttons == buttons_)) {
    simulator_->SetButtons(buttons);
    buttons_ = buttons;
    buttons_sent_ = true;
  }
}

void ScenarioWorld::ApplyScript(double t) {
  const auto& actions = scenario_->user;
  for (; next_action_ < actions.size() && actions[next_action_].at <= t; ++next_action_) {
    const UserAction& a = actions[next_action_];
    switch (a.kind) {
      case UserActionKind::kPush:
        (void)hand_->Push(a.force, a.release_angle, a.lever);  // the loader checked the lever
        break;
      case UserActionKind::kMoveTo:
        (void)hand_->MoveTo(a.target, a.lever);
        break;
      case UserActionKind::kRelease:
        hand_->Release();
        break;
      case UserActionKind::kTouch:
        touch_until_ = a.at + a.duration;
        break;
      case UserActionKind::kProfile: {
        auto profile = ForceProfile::Create(a.keys);
        if (profile) scripted_.Add({.start = a.at, .lever = a.lever, .profile = *profile});
        break;
      }
    }
  }
  const auto& faults = scenario_->faults;
  for (; next_fault_ < faults.size() && faults[next_fault_].at <= t; ++next_fault_) {
    trace_.fault_times.push_back(t);
    logger().Info(std::string("injecting fault ") + ToString(faults[next_fault_].kind));
    InjectFault(faults[next_fault_].kind);
  }
}

void ScenarioWorld::InjectFault(FaultKind kind) {
  simulator_->SetSensorNodeFault(kind == FaultKind::kSensorSilent ? ecus::SensorNodeFault::kSilent
                                                                  : ecus::SensorNodeFault::kBadCrc);
}

// Ground truth for the judge: phi_obs of the true obstacles (the trace's phi_obs, which the
// expectations hold the door to). The door's own collision check (perception.collision) sees
// only what the sensors report.
void ScenarioWorld::RefreshPhiObs(double t) {
  if (!clearance_ || !clearance_->has_moving_obstacles()) return;
  if (t - last_obstacles_t_ < kMovingObstacleRefresh) return;
  phi_obs_ = clearance_->FirstContact(0.0, max_opening_.value(), collision_margin_.value());
  last_obstacles_t_ = t;
}

// --ground-truth-obstacles: the true primitives (moved to time t) as an obstacle_set of source
// SOURCE_SIMULATION, ids 1001.., for comparisons with sensing and for what the array cannot
// see. A scenario's cylinder stands on its base centre; the message's is centred.
void ScenarioWorld::PublishTrueObstacles(double t) {
  if (t < next_true_obstacles_t_) return;
  next_true_obstacles_t_ = t + kTrueObstaclesPeriod - 0.5 * scenario_->step;
  std::vector<msg::Obstacle> out;
  for (std::size_t i = 0; i < scenario_->obstacles.size(); ++i) {
    const Obstacle& o = scenario_->obstacles[i];
    Eigen::Vector3d center = o.center + o.velocity * std::max(t, 0.0);
    msg::Obstacle m;
    m.id(static_cast<std::uint32_t>(1001 + i));
    Eigen::Quaterniond q = Eigen::Quaterniond::Identity();
    switch (o.shape) {
      case ObstacleShape::kBox:
        m.shape(msg::SHAPE_BOX);
        m.size().x(o.size.x());
        m.size().y(o.size.y());
        m.size().z(o.size.z());
        q = Eigen::Quaterniond(o.rotation);
        break;
      case ObstacleShape::kSphere:
        m.shape(msg::SHAPE_SPHERE);
        m.size().x(o.radius);
        break;
      case ObstacleShape::kCylinder:
        m.shape(msg::SHAPE_CYLINDER);
        m.size().x(o.radius);
        m.size().z(o.height);
        center.z() += 0.5 * o.height;
        break;
    }
    m.pose().position().x(center.x());
    m.pose().position().y(center.y());
    m.pose().position().z(center.z());
    m.pose().orientation().w(q.w());
    m.pose().orientation().x(q.x());
    m.pose().orientation().y(q.y());
    m.pose().orientation().z(q.z());
    m.confidence(1.0F);
    m.source(msg::SOURCE_SIMULATION);
    out.push_back(m);
  }
  msg::ObstacleSet set;
  set.obstacles(std::move(out));
  (void)true_obstacles_.Publish(set);
}

void ScenarioWorld::MeasureUltrasonic(double t, double angle) {
  if (t < next_ultrasonic_t_) return;
  next_ultrasonic_t_ = t + kUltrasonicPeriod - 0.5 * scenario_->step;
  const DoorPose pose = SwingDoorPose(*door_, angle);
  devices::UltrasonicDistances d;
  for (std::size_t i = 0; i < devices::kUltrasonicChannels; ++i) {
    const auto& p = obstacle_detection::kDefaultUltrasonicMounts[i].position;
    const Eigen::Vector3d mount = pose.ToCar(Eigen::Vector3d(p[0], p[1], p[2]));
    double nearest = std::numeric_limits<double>::infinity();
    for (Obstacle o : scenario_->obstacles) {
      if (o.stiffness > 0) continue;  // body parts: see clamping_warning
      o.center += o.velocity * std::max(t, 0.0);
      nearest = std::min(nearest, SignedDistance(o, mount));
    }
    if (nearest <= devices::kUltrasonicMaxRange) d.distance[i] = std::max(nearest, 0.0);
  }
  simulator_->SetUltrasonicDistances(d);
}

void ScenarioWorld::ExchangeFrames(std::int64_t now) {
  ecus::ExchangeFrames(*bus_, can_bus_.interface(), *simulator_, now, received_,
                       [this](ecus::ExchangeError e, std::string message) {
                         ReportFault(e == ecus::ExchangeError::kBus ? kFaultBus : kFaultEncode,
                                     std::move(message));
                       });
}

void ScenarioWorld::Cycle() {
  const std::int64_t now = Now().count();
  if (inproc_ != nullptr) inproc_->set_now(now);
  if (!start_ns_) start_ns_ = now + static_cast<std::int64_t>(std::llround(start_delay_ * 1e9));
  const double t = Seconds(now - *start_ns_);
  const double dt = scenario_->step;
  const SwingDoorState& door = simulator_->plant().state();
  if (t < 0.0) {  // before the scenario starts: the door ECUs run, nobody touches the door
    if (!buttons_sent_) PressButtons(-1.0);  // the remote control's receiver is on from the start
    SetContacts(dt, door.angle, door.velocity);  // obstacles are solid from the first step
    MeasureUltrasonic(t, door.angle);
    if (ground_truth_obstacles_) PublishTrueObstacles(t);
    ExchangeFrames(now);
    return;
  }

  PressButtons(t);
  ApplyScript(t);
  if (clearance_) clearance_->MoveObstacles(t);

  // The user's hand, scripted forces and touches.
  const HandOutput hand = hand_->Update(dt, door.angle, door.velocity);
  if (hand.gave_up) {
    char line[200];
    std::snprintf(line, sizeof line,
                  "t = %.3f s: move_to %.4f rad timed out: the door settled at %.4f rad, the "
                  "hand lets go",
                  t, hand_->target(), door.angle);
    logger().Warn(line);
    trace_.notes.emplace_back(line);
  }
  hand_force_ = std::abs(hand.force) + scripted_.ContactForce(t) +
                (t < touch_until_ ? touch_force_.value() : 0.0);
  user_torque_ = hand.torque + scripted_.Torque(t);
  simulator_->SetUserContact({.torque = user_torque_, .contact_force = hand_force_});
  const double velocity_before = door.velocity;
  SetContacts(dt, door.angle, door.velocity);

  MeasureUltrasonic(t, door.angle);
  ExchangeFrames(now);  // the plant steps
  MeasureContacts(t, velocity_before);
  RefreshPhiObs(t);
  if (ground_truth_obstacles_) PublishTrueObstacles(t);
  Record(t, simulator_->drive());
}

// Every obstacle the door can reach within this step, rigid or compliant, becomes a contact of
// the plant: rigid ones with the world's contact material, body parts with their stiffness
// and no damping (a spring, as the clamping force limits assume).
void ScenarioWorld::SetContacts(double dt, double angle, double velocity) {
  std::vector<DoorContact> contacts;
  contact_gaps_.clear();
  if (clearance_) {
    for (const ObstacleGap& g :
         clearance_->GapsWithin(angle, clearance_->StepReach(velocity, dt))) {
      const Obstacle& o = scenario_->obstacles[static_cast<std::size_t>(g.obstacle)];
      const ContactMaterial material =
          o.stiffness > 0 ? ContactMaterial{.stiffness = o.stiffness, .dissipation = 0.0}
                          : ContactMaterial{.stiffness = contact_stiffness_.value(),
                                            .dissipation = contact_dissipation_.value()};
      contacts.push_back({.gap = g.gap, .material = material});
      contact_gaps_.push_back(g);
    }
  }
  simulator_->SetObstacleContacts(std::move(contacts));
}

// The forces of this step's contacts, the gaps after it, and the impacts it began.
void ScenarioWorld::MeasureContacts(double t, double velocity_before) {
  const std::size_t n = scenario_->obstacles.size();
  // The plant's forces are those of the contacts SetContacts gave it, in that order. A contact
  // with a force whose obstacle had none in the step before is an impact.
  const std::vector<double>& forces = simulator_->plant().contact_forces();
  const bool paired = forces.size() == contact_gaps_.size();
  for (std::size_t i = 0; i < contact_gaps_.size() && paired; ++i) {
    const ObstacleGap& g = contact_gaps_[i];
    if (forces[i] > 0 && obstacle_forces_[static_cast<std::size_t>(g.obstacle)] == 0) {
      trace_.impacts.push_back({.obstacle = g.obstacle,
                                .t = t + scenario_->step,
                                .speed = std::abs(velocity_before),
                                .normal_speed = std::abs(velocity_before * g.gap.slope)});
    }
  }
  obstacle_forces_.assign(n, 0.0);
  for (std::size_t i = 0; i < contact_gaps_.size() && paired; ++i) {
    obstacle_forces_[static_cast<std::size_t>(contact_gaps_[i].obstacle)] = forces[i];
  }
  obstacle_torque_ = simulator_->plant().torques().contact;
  clamping_force_ = obstacle_force_ = 0.0;
  rigid_clearance_ = std::numeric_limits<double>::infinity();
  obstacle_gaps_.assign(n, std::numeric_limits<double>::infinity());
  if (!clearance_) return;
  const std::vector<Clearance> each = clearance_->Each(simulator_->plant().state().angle);
  for (std::size_t k = 0; k < n; ++k) {
    obstacle_gaps_[k] = each[k].distance;
    if (scenario_->obstacles[k].stiffness == 0) {
      rigid_clearance_ = std::min(rigid_clearance_, each[k].distance);
      obstacle_force_ = std::max(obstacle_force_, obstacle_forces_[k]);
    } else {
      clamping_force_ = std::max(clamping_force_, obstacle_forces_[k]);
    }
  }
}

void ScenarioWorld::Record(double t, const ecus::DriveOutput& drive) {
  const SwingDoorPlant& plant = simulator_->plant();
  TraceSample s;
  s.t = t + scenario_->step;  // the state after this step
  s.angle = plant.state().angle;
  s.velocity = plant.state().velocity;
  s.acceleration = plant.acceleration();
  s.latched = plant.state().latched;
  s.user_torque = user_torque_;
  s.contact_force = hand_force_;
  s.obstacle_torque = obstacle_torque_;
  s.clamping_force = clamping_force_;
  s.obstacle_force = obstacle_force_;
  s.drive_torque = drive.torque;
  s.drive_enabled = drive.enabled;
  s.brake_released = drive.brake_released;
  s.gravity_torque = plant.torques().gravity;
  if (const msg::ActuatorStatus* a = actuator_status_.latest()) {
    const msg::GateDecision d = a->gate_decision();
    s.gate_blocked = d == msg::GATE_BLOCKED_MODE || d == msg::GATE_BLOCKED_STALE_INPUT ||
                     d == msg::GATE_BLOCKED_E2E || d == msg::GATE_BLOCKED_FAULT;
  }
  if (const msg::DoorEstimate* e = estimate_.latest(); e != nullptr && !e->position().empty()) {
    s.estimate_angle = e->position()[0];
    s.estimate_velocity = e->velocity().empty() ? 0.0 : e->velocity()[0];
    s.external_torque = e->external_torque().empty() ? 0.0 : e->external_torque()[0];
  } else {
    s.estimate_angle = s.estimate_velocity = s.external_torque = NAN;
  }
  s.mode = mode_;
  if (const msg::DoorMode* m = door_mode_.latest(); m != nullptr && !m->target_position().empty()) {
    s.target = m->target_position()[0];
  }
  s.phi_obs = phi_obs_;
  s.clearance = rigid_clearance_;
  trace_.samples.push_back(s);
  trace_.obstacle_gaps.insert(trace_.obstacle_gaps.end(), obstacle_gaps_.begin(),
                              obstacle_gaps_.end());
  trace_.obstacle_forces.insert(trace_.obstacle_forces.end(), obstacle_forces_.begin(),
                                obstacle_forces_.end());
}

runtime::Status ScenarioWorld::OnDeactivate() {
  if (!scenario_) return {};
  auto results = Evaluate(*scenario_, trace_);
  if (!results) return results.status();
  results_ = std::move(*results);
  if (run_dir_.value().empty()) return {};
  const double simulated = trace_.samples.empty() ? 0.0 : trace_.samples.back().t;
  return WriteRunReport(run_dir_.value(), *scenario_, trace_, results_,
                        {.simulated_s = simulated, .wall_s = wall_s_, .mode = run_mode_});
}

}  // namespace activedoor::sim
