#include "activedoor/sim/scenarios/scenario_loader.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <limits>
#include <numbers>
#include <optional>
#include <sstream>
#include <string_view>

#include "activedoor/config/document.h"
#include "activedoor/sim/door_contact.h"
#include "activedoor/sim/door_geometry.h"
#include "activedoor/sim/semi_active_damper.h"
#include "activedoor/sim/spindle_params.h"
#include "activedoor/sim/swing_door_params.h"
#include "activedoor/sim/two_dof_params.h"

namespace activedoor::sim {
namespace {

using config::Node;
using config::Quantity;

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kDeg = std::numbers::pi / 180.0;
constexpr double kPi = std::numbers::pi;

// The ranges of the scenario schema (README.md). Times within the run are bounded by its
// duration where it is known.
constexpr Quantity kDuration = Quantity::In("s", 1e-3, 3600.0);  // an hour is a long scene
constexpr Quantity kStep = Quantity::In("s", 1e-5, 1e-2);        // 10 us .. the 100 Hz rig
constexpr std::int64_t kMaxSeed = 1'000'000'000'000'000;
constexpr Quantity kDoorAngle = Quantity::In("rad", -0.1, 2.0);      // closed .. past any stop
constexpr Quantity kInclination = Quantity::In("deg", -30.0, 30.0);  // steeper than any road
// A scene is the car and what stands around it: walls, posts, a car parked beside.
constexpr Quantity kScenePoint = Quantity::In("m", -20.0, 20.0);
constexpr Quantity kObstacleEdge = Quantity::Positive("m", 20.0);
constexpr Quantity kObstacleRadius = Quantity::In("m", 1e-3, 10.0);
constexpr Quantity kObstacleHeight = Quantity::In("m", 1e-3, 20.0);
constexpr Quantity kBoxAngle = Quantity::In("deg", -360.0, 360.0);
// Pedestrian speed at most (3.3.1: objects static or moving slowly).
constexpr double kMaxObstacleSpeed = 2.0;
constexpr Quantity kObstacleVelocity = Quantity::In("m/s", -kMaxObstacleSpeed, kMaxObstacleSpeed);
// A body part is softer than the rigid contact, whose stiffness the plant resolves.
constexpr Quantity kBodyStiffness = Quantity::In("N/m", 0.0, kMaxContactStiffness);
constexpr Quantity kLever = Quantity::In("m", 0.05, 2.0);
constexpr Quantity kHandForce = Quantity::In("N", -90.0, 90.0);    // a hand's force, 4.2.1.1
constexpr Quantity kProfileTime = Quantity::In("s", 0.0, 3600.0);  // relative to `at`
constexpr Quantity kHoldTime = Quantity::In("s", 0.0, 1e3);
// Joint goals and bounds of a two-DOF door: rad for a swinging joint, m for the slider.
constexpr Quantity kJoint = Quantity::In("", -2.0 * kPi, 2.0 * kPi);

// Walks the document; every problem lands in the document's list.
class Parser {
 public:
  explicit Parser(std::string params_dir) : params_dir_(std::move(params_dir)) {}

  static double Number(const Node& n, const Quantity& q, double fallback, bool required) {
    if (required) n.Require();
    return n.Number(q).value_or(fallback);
  }

  static std::string Text(const Node& n, bool required, const std::string& fallback = "") {
    if (required) n.Require();
    return n.Text().value_or(fallback);
  }

  static std::vector<double> Numbers(const Node& n, const Quantity& q, std::size_t size,
                                     bool required) {
    if (required) n.Require();
    return n.Numbers(q, size, size).value_or(std::vector<double>{});
  }

  static Eigen::Vector3d Vec3(const Node& n, const Quantity& q, bool required,
                              const Eigen::Vector3d& fallback = Eigen::Vector3d::Zero()) {
    const std::vector<double> v = Numbers(n, q, 3, required);
    return v.size() == 3 ? Eigen::Vector3d(v[0], v[1], v[2]) : fallback;
  }

  // A file under the parameter directory that the given loader accepts.
  template <class Loader>
  std::string ParamFile(const Node& n, bool required, Loader load) const {
    const std::string name = Text(n, required);
    if (name.empty()) return "";
    const std::string full = (std::filesystem::path(params_dir_) / name).string();
    if (!std::filesystem::exists(full)) {
      n.Fail("no such file in " + params_dir_);
      return "";
    }
    const runtime::Status s = load(full);
    if (!s) n.Fail("does not load:\n" + s.message());
    return full;
  }

 private:
  std::string params_dir_;
};

// How far from the hinge axis a hand can grip a swing door, and what says so.
struct LeverLimit {
  double max = kInf;  // [m]
  std::string basis;  // for the message
};

// The farthest hull vertex from the hinge axis (door frame: origin on the axis, axes those of
// the car with the door closed) or, without a geometry, the outer handle lever of the parameter
// set: r_max of thesis 4.2.1.1, the largest hinge-to-hand distance it assumes.
LeverLimit SwingLeverLimit(const SwingDoorParams& door, const std::optional<DoorGeometry>& hull) {
  std::ostringstream basis;
  if (!hull) {
    basis << "without door.geometry the door reaches as far as its outer handle, "
          << door.outer_handle_lever << " m (door.params)";
    return {door.outer_handle_lever, basis.str()};
  }
  const double reach = hull->MaxLever((door.hinge_upper - door.hinge_lower).normalized());
  basis << "the door hull's farthest point is " << reach
        << " m from the hinge axis (door.geometry)";
  return {reach, basis.str()};
}

LeverLimit ParseDoor(const Parser& p, const Node& n, Scenario& s) {
  if (!n.ExpectMap({"type", "params", "actuator", "geometry", "initial"})) return {};
  ScenarioDoor& d = s.door;
  std::optional<SwingDoorParams> swing;
  std::optional<DoorGeometry> geometry;
  const std::string type = Parser::Text(n["type"], true);
  if (type == "swing") {
    d.kind = DoorKind::kSwing;
    d.params_path = p.ParamFile(n["params"], true, [&swing](const std::string& f) {
      auto params = LoadSwingDoorParams(f);
      if (params) swing = *params;
      return params.status();
    });
    const std::string actuator = Parser::Text(n["actuator"], false);
    d.passive = actuator == "none";
    if (!actuator.empty() && !d.passive) {
      d.actuator_path = p.ParamFile(n["actuator"], false, [](const std::string& f) {
        auto spindle = LoadSpindleParams(f);
        if (spindle) return runtime::Status::Ok();
        auto damper = LoadSemiActiveDamperParams(f);
        if (damper) return runtime::Status::Ok();
        return runtime::Status(runtime::Error{"neither a spindle (" + spindle.message() +
                                              ") nor a damper (" + damper.message() + ")"});
      });
    }
  } else if (type == "two_link" || type == "pivotable_sliding") {
    d.kind = type == "two_link" ? DoorKind::kTwoLink : DoorKind::kPivotableSliding;
    const bool want_tld = d.kind == DoorKind::kTwoLink;
    d.params_path = p.ParamFile(n["params"], true, [want_tld](const std::string& f) {
      auto params = LoadTwoDofDoorParams(f);
      if (!params) return params.status();
      if ((params->type == TwoDofDoorType::kTwoLink) != want_tld) {
        return runtime::Status(runtime::Error{"parameter set is for the other door type"});
      }
      return runtime::Status::Ok();
    });
    if (n["actuator"].present()) {
      n["actuator"].Fail(
          "only swing doors take an actuator file (two-DOF drives are in their params)");
    }
  } else if (!type.empty()) {
    n["type"].Fail("expected swing, two_link or pivotable_sliding");
  }
  d.geometry_path = p.ParamFile(n["geometry"], false, [&geometry](const std::string& f) {
    auto loaded = DoorGeometry::Load(f);
    if (loaded) geometry = *loaded;
    return loaded.status();
  });
  const Node initial = n["initial"];
  if (initial.present()) {
    if (d.kind == DoorKind::kSwing) {
      if (initial.ExpectMap({"angle", "latched"})) {
        d.initial_angle = Parser::Number(initial["angle"], kDoorAngle, 0.0, false);
        d.initially_latched = initial["latched"].Flag().value_or(false);
        if (d.initially_latched && d.initial_angle != 0.0) {
          initial["latched"].Fail("a latched door has angle 0");
        }
      }
    } else if (initial.ExpectMap({"joints"})) {
      const std::vector<double> q = Parser::Numbers(initial["joints"], kJoint, 2, true);
      if (q.size() == 2) d.initial_joints = {q[0], q[1]};
    }
  }
  return swing ? SwingLeverLimit(*swing, geometry) : LeverLimit{};
}

void ParseVehicle(const Node& n, Scenario& s) {
  if (!n.present() || !n.ExpectMap({"pitch_deg", "roll_deg"})) return;
  s.vehicle.pitch = kDeg * Parser::Number(n["pitch_deg"], kInclination, 0.0, false);
  s.vehicle.roll = kDeg * Parser::Number(n["roll_deg"], kInclination, 0.0, false);
}

void ParseObstacles(const Node& n, Scenario& s) {
  if (!n.present() || !n.ExpectList()) return;
  for (const Node& o : n.Children()) {
    if (!o.ExpectMap({"name", "type", "center", "size", "rpy_deg", "radius", "height", "velocity",
                      "stiffness"})) {
      continue;
    }
    Obstacle ob;
    ob.name = Parser::Text(o["name"], true);
    const std::string type = Parser::Text(o["type"], true);
    ob.center = Parser::Vec3(o["center"], kScenePoint, true);
    ob.velocity = Parser::Vec3(o["velocity"], kObstacleVelocity, false);
    ob.stiffness = Parser::Number(o["stiffness"], kBodyStiffness, 0.0, false);
    if (type == "box") {
      ob.shape = ObstacleShape::kBox;
      ob.size = Parser::Vec3(o["size"], kObstacleEdge, true);
      const Eigen::Vector3d rpy = kDeg * Parser::Vec3(o["rpy_deg"], kBoxAngle, false);
      ob.rotation = OrientedBox::FromRollPitchYaw(rpy.x(), rpy.y(), rpy.z());
    } else if (type == "sphere" || type == "cylinder") {
      ob.shape = type == "sphere" ? ObstacleShape::kSphere : ObstacleShape::kCylinder;
      ob.radius = Parser::Number(o["radius"], kObstacleRadius, 0.0, true);
      if (ob.shape == ObstacleShape::kCylinder) {
        ob.height = Parser::Number(o["height"], kObstacleHeight, 0.0, true);
      }
    } else if (!type.empty()) {
      o["type"].Fail("expected box, sphere or cylinder");
    }
    if (ob.velocity.norm() > kMaxObstacleSpeed) o["velocity"].Fail("faster than 2 m/s");
    for (const Obstacle& other : s.obstacles) {
      if (other.name == ob.name && !ob.name.empty()) o["name"].Fail("duplicate obstacle name");
    }
    s.obstacles.push_back(ob);
  }
}

void ParseUser(const Node& n, const LeverLimit& reach, Scenario& s) {
  if (!n.present() || !n.ExpectList()) return;
  const bool swing = s.door.kind == DoorKind::kSwing;
  const Quantity during_run = Quantity::In("s", 0.0, s.duration);
  for (const Node& u : n.Children()) {
    if (!u.ExpectMap(
            {"at", "action", "lever", "force", "release_angle", "target", "duration", "keys"})) {
      continue;
    }
    UserAction a;
    a.at = Parser::Number(u["at"], during_run, 0.0, true);
    a.lever = Parser::Number(u["lever"], kLever, UserAction{}.lever, false);
    const std::string action = Parser::Text(u["action"], true);
    const bool swing_only = action == "push" || action == "move_to";
    if (swing_only && !swing) {
      u["action"].Fail("push and move_to drive the virtual hand of a swing door; use a profile");
    }
    // The hand grips the door somewhere on it: not beyond the farthest point from the hinge.
    const bool gripped = swing && (swing_only || action == "profile");
    const Node lever = u["lever"];
    if (lever.present() && !gripped && !action.empty()) {
      lever.Fail("only push, move_to and a swing door's profile act at a lever");
    } else if (gripped && a.lever > reach.max) {
      std::ostringstream value;
      value << a.lever << (lever.present() ? "" : " (default)");
      lever.Fail(value.str(), "longer than the door: " + reach.basis);  // absent: the entry's line
    }
    if (action == "push") {
      a.kind = UserActionKind::kPush;
      a.force = Parser::Number(u["force"], kHandForce, 0.0, true);
      a.release_angle = Parser::Number(u["release_angle"], kDoorAngle, 0.0, true);
    } else if (action == "move_to") {
      a.kind = UserActionKind::kMoveTo;
      a.target = Parser::Number(u["target"], Quantity::In("rad", 0.0, 2.0), 0.0, true);
    } else if (action == "release") {
      a.kind = UserActionKind::kRelease;
    } else if (action == "touch") {
      a.kind = UserActionKind::kTouch;
      a.duration = Parser::Number(u["duration"], kHoldTime, 0.0, true);
    } else if (action == "profile") {
      a.kind = UserActionKind::kProfile;
      const Node keys = u["keys"];
      const std::size_t width = swing ? 2 : 3;
      if (!keys.IsList() || keys.size() == 0) {
        keys.Fail(swing ? "expected a list of [t, F]" : "expected a list of [t, f_x, f_y]");
        continue;
      }
      for (const Node& key : keys.Children()) {
        if (!key.IsList() || key.size() != width) {
          key.Fail(swing ? "expected [t, F]" : "expected [t, f_x, f_y]");
          continue;
        }
        std::vector<double> v;
        for (const Node& x : key.Children()) {
          const std::optional<double> value = x.Number(v.empty() ? kProfileTime : kHandForce);
          if (!value) break;
          v.push_back(*value);
        }
        if (v.size() != width) continue;
        if (swing) {
          a.keys.push_back({v[0], v[1]});
        } else {
          a.planar_keys.emplace_back(v[0], v[1], v[2]);
        }
      }
      if (swing && a.keys.size() == keys.size()) {
        auto profile = ForceProfile::Create(a.keys);
        if (!profile) keys.Fail(profile.message());
      }
      if (!swing) {
        for (std::size_t k = 0; k < a.planar_keys.size(); ++k) {
          const Eigen::Vector3d& key = a.planar_keys[k];
          if ((k > 0 && !(key.x() > a.planar_keys[k - 1].x())) || key.tail<2>().norm() > 90.0) {
            keys.Entry(k).Fail("times must increase and |f| <= 90 N (4.2.1.1)");
          }
        }
      }
    } else if (!action.empty()) {
      u["action"].Fail("expected push, move_to, release, touch or profile");
    }
    s.user.push_back(a);
  }
}

void ParseCommands(const Node& n, Scenario& s) {
  if (!n.present() || !n.ExpectList()) return;
  const Quantity during_run = Quantity::In("s", 0.0, s.duration);
  for (const Node& c : n.Children()) {
    if (!c.ExpectMap({"at", "signal", "duration", "goal"})) continue;
    Command cmd;
    cmd.at = Parser::Number(c["at"], during_run, 0.0, true);
    const std::string signal = Parser::Text(c["signal"], true);
    if (signal == "AO") {
      cmd.signal = DoorSignal::kAutoOpen;
    } else if (signal == "AC") {
      cmd.signal = DoorSignal::kAutoClose;
    } else if (signal == "APO") {
      cmd.signal = DoorSignal::kAutoPushOpen;
    } else if (signal == "APC") {
      cmd.signal = DoorSignal::kAutoPushClose;
    } else if (signal == "EMERGENCY") {
      cmd.signal = DoorSignal::kEmergency;
    } else if (!signal.empty()) {
      c["signal"].Fail("expected AO, AC, APO, APC or EMERGENCY (Tab. 5.4)");
    }
    const bool held =
        cmd.signal == DoorSignal::kAutoPushOpen || cmd.signal == DoorSignal::kAutoPushClose;
    cmd.duration = Parser::Number(c["duration"], kHoldTime, 0.0, held);
    if (!held && c["duration"].present()) {
      c["duration"].Fail("only the held buttons APO and APC have a duration");
    }
    if (c["goal"].present()) {
      if (s.door.kind == DoorKind::kSwing) {
        c["goal"].Fail("goals are for two-DOF doors");
      } else {
        const std::vector<double> g = Parser::Numbers(c["goal"], kJoint, 2, true);
        if (g.size() == 2) {
          cmd.has_goal = true;
          cmd.goal = {g[0], g[1]};
        }
      }
    }
    s.commands.push_back(cmd);
  }
}

// The door modes of Tab. 5.4 plus the safe state, as DoorModeState names without MODE_.
constexpr std::array<std::string_view, 10> kModeNames = {
    "READY",     "AUTO_OPEN",    "AUTO_CLOSE",     "AUTO_PUSH_OPEN", "AUTO_PUSH_CLOSE",
    "PUSH_STOP", "REGULAR_STOP", "EMERGENCY_STOP", "HAND_MODE",      "SAFE_STATE"};

std::vector<std::string> ParseModes(const Node& n) {
  std::vector<std::string> modes;
  if (!n.IsList() || n.size() == 0) {
    n.Fail("expected a non-empty list of door modes");
    return modes;
  }
  for (const Node& mode : n.Children()) {
    const std::string name = mode.IsScalar() ? mode.text() : mode.Show();
    if (std::find(kModeNames.begin(), kModeNames.end(), name) == kModeNames.end()) {
      mode.Fail(name,
                "expected READY, AUTO_OPEN, AUTO_CLOSE, AUTO_PUSH_OPEN, AUTO_PUSH_CLOSE, "
                "PUSH_STOP, REGULAR_STOP, EMERGENCY_STOP, HAND_MODE or SAFE_STATE");
      continue;
    }
    modes.push_back(name);
  }
  return modes;
}

void ParseFaults(const Node& n, Scenario& s) {
  if (!n.present() || !n.ExpectList()) return;
  const Quantity during_run = Quantity::In("s", 0.0, s.duration);
  for (const Node& f : n.Children()) {
    if (!f.ExpectMap({"at", "kind"})) continue;
    FaultInjection fault;
    fault.at = Parser::Number(f["at"], during_run, 0.0, true);
    const std::string kind = Parser::Text(f["kind"], true);
    if (kind == "sensor_silent") {
      fault.kind = FaultKind::kSensorSilent;
    } else if (kind == "sensor_bad_crc") {
      fault.kind = FaultKind::kSensorBadCrc;
    } else if (!kind.empty()) {
      f["kind"].Fail("expected sensor_silent or sensor_bad_crc");
    }
    s.faults.push_back(fault);
  }
}

// Contact expectations judge rigid obstacles: the named one must be rigid, or one must exist.
void CheckRigidObstacle(const Node& e, const std::string& kind, const Scenario& s,
                        const std::string& name) {
  bool rigid = false;
  for (const Obstacle& o : s.obstacles) {
    if (o.name == name && o.stiffness > 0) {
      e["obstacle"].Fail("is compliant (a stiffness); " + kind + " judges rigid obstacles");
    }
    rigid = rigid || ((name.empty() || o.name == name) && o.stiffness == 0);
  }
  if (!rigid && name.empty()) e["kind"].Fail("needs a rigid obstacle");
}

void ParseExpectations(const Node& n, Scenario& s) {
  if (!n.present() || !n.ExpectList()) return;
  const Quantity during_run = Quantity::In("s", 0.0, s.duration);
  for (const Node& e : n.Children()) {
    if (!e.ExpectMap({"kind", "value", "min", "max", "by", "obstacle", "modes", "cycles"})) {
      continue;
    }
    Expectation x;
    const std::string kind = Parser::Text(e["kind"], true);
    const Node value = e["value"];
    x.by = Parser::Number(e["by"], during_run, 0.0, false);
    x.obstacle = Parser::Text(e["obstacle"], false);
    if (!x.obstacle.empty()) {
      bool found = false;
      for (const Obstacle& o : s.obstacles) found = found || o.name == x.obstacle;
      if (!found) e["obstacle"].Fail("no such obstacle");
    }
    const bool swing = s.door.kind == DoorKind::kSwing;
    const auto swing_only = [&](const char* why) {
      if (!swing) e["kind"].Fail(why);
    };
    if (kind == "no_collision") {
      x.kind = ExpectationKind::kNoCollision;
    } else if (kind == "min_clearance") {
      x.kind = ExpectationKind::kMinClearance;
      x.value = Parser::Number(value, Quantity::In("m", 0.0, 10.0), 0.0, true);
    } else if (kind == "final_angle" || kind == "final_joints") {
      x.kind = kind == "final_angle" ? ExpectationKind::kFinalAngle : ExpectationKind::kFinalJoints;
      if ((x.kind == ExpectationKind::kFinalAngle) != swing) {
        e["kind"].Fail(swing ? "a swing door has final_angle" : "a two-DOF door has final_joints");
      }
      if (x.kind == ExpectationKind::kFinalAngle) {
        const Quantity angle = Quantity::In("rad", -kPi, kPi);
        x.min = Parser::Number(e["min"], angle, 0.0, true);
        x.max = Parser::Number(e["max"], angle, 0.0, true);
        if (x.max < x.min && e["max"].present()) e["max"].Fail("below min");
      } else {
        const std::vector<double> lo = Parser::Numbers(e["min"], kJoint, 2, true);
        const std::vector<double> hi = Parser::Numbers(e["max"], kJoint, 2, true);
        if (lo.size() == 2 && hi.size() == 2) {
          x.min_joints = {lo[0], lo[1]};
          x.max_joints = {hi[0], hi[1]};
          if ((x.max_joints.array() < x.min_joints.array()).any()) e["max"].Fail("below min");
        }
      }
    } else if (kind == "latched") {
      x.kind = ExpectationKind::kLatched;
      x.value = value.Flag().value_or(true) ? 1.0 : 0.0;
      swing_only("only swing doors have a latch");
    } else if (kind == "max_clamping_force") {
      x.kind = ExpectationKind::kMaxClampingForce;
      x.value = Parser::Number(value, Quantity::In("N", 0.0, 1e4), 0.0, true);
      bool compliant = false;
      for (const Obstacle& o : s.obstacles) compliant = compliant || o.stiffness > 0;
      if (!compliant) e["kind"].Fail("needs an obstacle with a stiffness");
    } else if (kind == "max_speed") {
      x.kind = ExpectationKind::kMaxSpeed;
      x.value = Parser::Number(value, Quantity::In("rad/s", 0.0, 100.0), 0.0, true);
    } else if (kind == "max_angle") {
      x.kind = ExpectationKind::kMaxAngle;
      x.value = Parser::Number(value, Quantity::In("rad", -kPi, kPi), 0.0, true);
      swing_only("only for swing doors");
    } else if (kind == "mode_sequence") {
      x.kind = ExpectationKind::kModeSequence;
      x.modes = ParseModes(e["modes"]);
    } else if (kind == "latch_speed") {
      x.kind = ExpectationKind::kLatchSpeed;
      const Quantity speed = Quantity::In("rad/s", 0.0, 10.0);
      x.min = Parser::Number(e["min"], speed, 0.0, true);
      x.max = Parser::Number(e["max"], speed, 0.0, true);
      if (x.max < x.min && e["max"].present()) e["max"].Fail("below min");
      swing_only("only swing doors have a latch");
    } else if (kind == "safe_state_within") {
      x.kind = ExpectationKind::kSafeStateWithin;
      x.value = Parser::Number(e["cycles"], Quantity::In("cycles", 0.0, 1000.0), 0.0, true);
      if (s.faults.empty()) e["kind"].Fail("needs an injected fault (faults:)");
    } else if (kind == "opening_limit") {
      x.kind = ExpectationKind::kOpeningLimit;
      x.value = Parser::Number(value, Quantity::In("rad", 0.0, 0.5), 0.0, true);
      swing_only("only for swing doors");
    } else if (kind == "reaches_speed") {
      x.kind = ExpectationKind::kReachesSpeed;
      x.value = Parser::Number(value, Quantity::In("rad/s", 0.0, 100.0), 0.0, true);
    } else if (kind == "angle_drift") {
      x.kind = ExpectationKind::kAngleDrift;
      x.value = Parser::Number(value, Quantity::In("rad", 0.0, 3.0), 0.0, true);
      swing_only("only for swing doors");
    } else if (kind == "within_phi_obs") {
      x.kind = ExpectationKind::kWithinPhiObs;
      x.value = Parser::Number(value, Quantity::In("rad", 0.0, 0.5), 0.0, false);
      swing_only("only for swing doors");
    } else if (kind == "max_impact_speed" || kind == "max_contact_force") {
      const bool speed = kind == "max_impact_speed";
      x.kind = speed ? ExpectationKind::kMaxImpactSpeed : ExpectationKind::kMaxContactForce;
      x.value = Parser::Number(
          value, speed ? Quantity::In("rad/s", 0.0, 100.0) : Quantity::In("N", 0.0, 1e6), 0.0,
          true);
      swing_only("only for swing doors");
      CheckRigidObstacle(e, kind, s, x.obstacle);
    } else if (!kind.empty()) {
      e["kind"].Fail(
          "expected no_collision, min_clearance, final_angle, final_joints, latched, "
          "max_clamping_force, max_speed, max_angle, mode_sequence, latch_speed, "
          "safe_state_within, opening_limit, reaches_speed, angle_drift, within_phi_obs, "
          "max_impact_speed or max_contact_force");
    }
    s.expectations.push_back(x);
  }
}

runtime::Expected<Scenario> Parse(const config::Document& doc, const Parser& p) {
  const Node& root = doc.root();
  Scenario s;
  s.file = doc.problems().file();
  root.ExpectMap({"schema", "name", "description", "source", "door", "vehicle", "simulation",
                  "obstacles", "user", "commands", "faults", "profile", "expect"});
  const std::string schema = Parser::Text(root["schema"], true);
  if (!schema.empty() && schema != "activedoor.scenario/1") {
    root["schema"].Fail("expected 'activedoor.scenario/1'");
  }
  s.name = Parser::Text(root["name"], true);
  s.description = Parser::Text(root["description"], false);
  s.source = Parser::Text(root["source"], false);
  const Node sim = root["simulation"];
  if (sim.ExpectMap({"duration", "step", "seed", "ground_truth_obstacles"})) {
    s.duration = Parser::Number(sim["duration"], kDuration, 1.0, true);
    s.ground_truth_obstacles = sim["ground_truth_obstacles"].Flag().value_or(false);
    s.step = Parser::Number(sim["step"], kStep, 1e-3, false);
    s.seed = static_cast<std::uint64_t>(sim["seed"].Integer(0, kMaxSeed).value_or(1));
  }
  const LeverLimit reach = ParseDoor(p, root["door"], s);
  ParseVehicle(root["vehicle"], s);
  ParseObstacles(root["obstacles"], s);
  ParseUser(root["user"], reach, s);
  ParseCommands(root["commands"], s);
  ParseFaults(root["faults"], s);
  s.profile = Parser::Text(root["profile"], false);
  ParseExpectations(root["expect"], s);
  if (runtime::Status st = doc.Finish(); !st) return runtime::Error{st.message()};
  return s;
}

}  // namespace

const char* ToString(DoorKind kind) {
  switch (kind) {
    case DoorKind::kSwing:
      return "swing";
    case DoorKind::kTwoLink:
      return "two_link";
    case DoorKind::kPivotableSliding:
      return "pivotable_sliding";
  }
  return "?";
}

const char* ToString(DoorSignal signal) {
  switch (signal) {
    case DoorSignal::kAutoOpen:
      return "AO";
    case DoorSignal::kAutoClose:
      return "AC";
    case DoorSignal::kAutoPushOpen:
      return "APO";
    case DoorSignal::kAutoPushClose:
      return "APC";
    case DoorSignal::kEmergency:
      return "EMERGENCY";
  }
  return "?";
}

const char* ToString(FaultKind kind) {
  switch (kind) {
    case FaultKind::kSensorSilent:
      return "sensor_silent";
    case FaultKind::kSensorBadCrc:
      return "sensor_bad_crc";
  }
  return "?";
}

runtime::Expected<Scenario> LoadScenario(const std::string& path, const std::string& params_dir) {
  auto doc = config::Document::Load(path, "scenario file");
  if (!doc) return runtime::Error{doc.message()};
  return Parse(*doc, Parser(params_dir));
}

runtime::Expected<Scenario> ParseScenario(const std::string& yaml, const std::string& name,
                                          const std::string& params_dir) {
  auto doc = config::Document::Parse(yaml, name);
  if (!doc) return runtime::Error{doc.message()};
  return Parse(*doc, Parser(params_dir));
}

}  // namespace activedoor::sim
