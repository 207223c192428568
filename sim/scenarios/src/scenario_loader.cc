#include "activedoor/sim/scenarios/scenario_loader.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <initializer_list>
#include <limits>
#include <numbers>
#include <optional>
#include <sstream>
#include <string_view>

#include "activedoor/sim/door_contact.h"
#include "activedoor/sim/door_geometry.h"
#include "activedoor/sim/semi_active_damper.h"
#include "activedoor/sim/spindle_params.h"
#include "activedoor/sim/swing_door_params.h"
#include "activedoor/sim/two_dof_params.h"

namespace activedoor::sim {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kDeg = std::numbers::pi / 180.0;
constexpr double kPi = std::numbers::pi;

std::string Show(const YAML::Node& n) {
  if (!n.IsDefined() || n.IsNull()) return "<missing>";
  if (n.IsScalar()) return n.Scalar();
  if (n.IsSequence()) return "[" + std::to_string(n.size()) + " entries]";
  return "{...}";
}

// Source line of a node; missing nodes (whose Mark() would throw) give 0, callers pass the
// parent instead where that can happen.
int Line(const YAML::Node& n) { return n.IsDefined() ? n.Mark().line + 1 : 0; }

// Walks the document and collects every problem.
class Parser {
 public:
  Parser(std::string file, std::string params_dir)
      : file_(std::move(file)), params_dir_(std::move(params_dir)) {}

  void Fail(int line, const std::string& key, const std::string& value, const std::string& why) {
    errors_.push_back(file_ + ":" + std::to_string(line) + ": " + key + ": " + value + ": " + why);
  }
  bool ok() const { return errors_.empty(); }
  std::string message() const {
    std::string all;
    for (const std::string& e : errors_) all += (all.empty() ? "" : "\n") + e;
    return all;
  }

  // The map at `node` must only hold the given keys.
  bool Map(const YAML::Node& node, const std::string& path,
           std::initializer_list<const char*> allowed) {
    if (!node.IsDefined() || !node.IsMap()) {
      Fail(node.IsDefined() ? Line(node) : line_, path, Show(node), "expected a map");
      return false;
    }
    for (const auto& kv : node) {
      const std::string key = kv.first.Scalar();
      bool known = false;
      for (const char* a : allowed) known = known || key == a;
      if (!known) {
        std::string list;
        for (const char* a : allowed) list += (list.empty() ? "" : ", ") + std::string(a);
        Fail(Line(kv.first), Join(path, key), Show(kv.second),
             "unknown key (allowed: " + list + ")");
      }
    }
    line_ = Line(node);
    return true;
  }

  static std::string Join(const std::string& path, const std::string& key) {
    return path.empty() ? key : path + "." + key;
  }

  double Number(const YAML::Node& map, const std::string& path, const char* key, double fallback,
                bool required, double min = -kInf, double max = kInf) {
    const YAML::Node n = map[key];
    const std::string where = Join(path, key);
    if (!n.IsDefined()) {
      if (required) Fail(Line(map), where, "<missing>", "required");
      return fallback;
    }
    double v = 0.0;
    if (!n.IsScalar() || !YAML::convert<double>::decode(n, v) || !std::isfinite(v)) {
      Fail(Line(n), where, Show(n), "expected a number");
      return fallback;
    }
    if (v < min || v > max) {
      std::ostringstream why;
      why << "must be in [" << min << ", " << max << "]";
      Fail(Line(n), where, Show(n), why.str());
      return fallback;
    }
    return v;
  }

  std::string Text(const YAML::Node& map, const std::string& path, const char* key, bool required,
                   const std::string& fallback = "") {
    const YAML::Node n = map[key];
    if (!n.IsDefined()) {
      if (required) Fail(Line(map), Join(path, key), "<missing>", "required");
      return fallback;
    }
    if (!n.IsScalar()) {
      Fail(Line(n), Join(path, key), Show(n), "expected text");
      return fallback;
    }
    return n.Scalar();
  }

  bool Flag(const YAML::Node& map, const std::string& path, const char* key, bool fallback) {
    const YAML::Node n = map[key];
    if (!n.IsDefined()) return fallback;
    bool v = fallback;
    if (!n.IsScalar() || !YAML::convert<bool>::decode(n, v)) {
      Fail(Line(n), Join(path, key), Show(n), "expected true or false");
    }
    return v;
  }

  std::vector<double> Numbers(const YAML::Node& map, const std::string& path, const char* key,
                              std::size_t size, bool required) {
    const YAML::Node n = map[key];
    const std::string where = Join(path, key);
    if (!n.IsDefined()) {
      if (required) Fail(Line(map), where, "<missing>", "required");
      return {};
    }
    std::vector<double> out;
    if (n.IsSequence() && n.size() == size) {
      for (std::size_t i = 0; i < size; ++i) {
        double v = 0.0;
        if (!n[i].IsScalar() || !YAML::convert<double>::decode(n[i], v)) break;
        out.push_back(v);
      }
    }
    if (out.size() != size) {
      Fail(Line(n), where, Show(n), "expected a list of " + std::to_string(size) + " numbers");
      return {};
    }
    return out;
  }

  Eigen::Vector3d Vec3(const YAML::Node& map, const std::string& path, const char* key,
                       bool required, const Eigen::Vector3d& fallback = Eigen::Vector3d::Zero()) {
    const std::vector<double> v = Numbers(map, path, key, 3, required);
    return v.size() == 3 ? Eigen::Vector3d(v[0], v[1], v[2]) : fallback;
  }

  // A file under the parameter directory that the given loader accepts.
  template <class Loader>
  std::string ParamFile(const YAML::Node& map, const std::string& path, const char* key,
                        bool required, Loader load) {
    const std::string name = Text(map, path, key, required);
    if (name.empty()) return "";
    const std::string full = (std::filesystem::path(params_dir_) / name).string();
    if (!std::filesystem::exists(full)) {
      Fail(Line(map[key]), Join(path, key), name, "no such file in " + params_dir_);
      return "";
    }
    const runtime::Status s = load(full);
    if (!s) Fail(Line(map[key]), Join(path, key), name, "does not load: " + s.message());
    return full;
  }

  const std::string& file() const { return file_; }

 private:
  std::string file_;
  std::string params_dir_;
  std::vector<std::string> errors_;
  int line_ = 1;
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

LeverLimit ParseDoor(Parser& p, const YAML::Node& n, Scenario& s) {
  const std::string path = "door";
  if (!p.Map(n, path, {"type", "params", "actuator", "geometry", "initial"})) return {};
  ScenarioDoor& d = s.door;
  std::optional<SwingDoorParams> swing;
  std::optional<DoorGeometry> geometry;
  const std::string type = p.Text(n, path, "type", true);
  if (type == "swing") {
    d.kind = DoorKind::kSwing;
    d.params_path = p.ParamFile(n, path, "params", true, [&swing](const std::string& f) {
      auto params = LoadSwingDoorParams(f);
      if (params) swing = *params;
      return params.status();
    });
    const std::string actuator = p.Text(n, path, "actuator", false);
    d.passive = actuator == "none";
    if (!actuator.empty() && !d.passive) {
      d.actuator_path = p.ParamFile(n, path, "actuator", false, [](const std::string& f) {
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
    d.params_path = p.ParamFile(n, path, "params", true, [want_tld](const std::string& f) {
      auto params = LoadTwoDofDoorParams(f);
      if (!params) return params.status();
      if ((params->type == TwoDofDoorType::kTwoLink) != want_tld) {
        return runtime::Status(runtime::Error{"parameter set is for the other door type"});
      }
      return runtime::Status::Ok();
    });
    if (n["actuator"].IsDefined()) {
      p.Fail(Line(n["actuator"]), "door.actuator", Show(n["actuator"]),
             "only swing doors take an actuator file (two-DOF drives are in their params)");
    }
  } else if (!type.empty()) {
    p.Fail(Line(n["type"]), "door.type", type, "expected swing, two_link or pivotable_sliding");
  }
  d.geometry_path = p.ParamFile(n, path, "geometry", false, [&geometry](const std::string& f) {
    auto loaded = DoorGeometry::Load(f);
    if (loaded) geometry = *loaded;
    return loaded.status();
  });
  const YAML::Node initial = n["initial"];
  if (initial.IsDefined()) {
    if (d.kind == DoorKind::kSwing) {
      if (p.Map(initial, "door.initial", {"angle", "latched"})) {
        d.initial_angle = p.Number(initial, "door.initial", "angle", 0.0, false, -0.1, 2.0);
        d.initially_latched = p.Flag(initial, "door.initial", "latched", false);
        if (d.initially_latched && d.initial_angle != 0.0) {
          p.Fail(Line(initial), "door.initial.latched", "true", "a latched door has angle 0");
        }
      }
    } else if (p.Map(initial, "door.initial", {"joints"})) {
      const std::vector<double> q = p.Numbers(initial, "door.initial", "joints", 2, true);
      if (q.size() == 2) d.initial_joints = {q[0], q[1]};
    }
  }
  return swing ? SwingLeverLimit(*swing, geometry) : LeverLimit{};
}

void ParseVehicle(Parser& p, const YAML::Node& n, Scenario& s) {
  if (!n.IsDefined()) return;
  if (!p.Map(n, "vehicle", {"pitch_deg", "roll_deg"})) return;
  s.vehicle.pitch = kDeg * p.Number(n, "vehicle", "pitch_deg", 0.0, false, -30.0, 30.0);
  s.vehicle.roll = kDeg * p.Number(n, "vehicle", "roll_deg", 0.0, false, -30.0, 30.0);
}

void ParseObstacles(Parser& p, const YAML::Node& n, Scenario& s) {
  if (!n.IsDefined()) return;
  if (!n.IsSequence()) {
    p.Fail(Line(n), "obstacles", Show(n), "expected a list");
    return;
  }
  for (std::size_t i = 0; i < n.size(); ++i) {
    const std::string path = "obstacles[" + std::to_string(i) + "]";
    const YAML::Node o = n[i];
    if (!p.Map(o, path,
               {"name", "type", "center", "size", "rpy_deg", "radius", "height", "velocity",
                "stiffness"})) {
      continue;
    }
    Obstacle ob;
    ob.name = p.Text(o, path, "name", true);
    const std::string type = p.Text(o, path, "type", true);
    ob.center = p.Vec3(o, path, "center", true);
    ob.velocity = p.Vec3(o, path, "velocity", false);
    // A body part is softer than the rigid contact, whose stiffness the plant resolves.
    ob.stiffness = p.Number(o, path, "stiffness", 0.0, false, 0.0, kMaxContactStiffness);
    if (type == "box") {
      ob.shape = ObstacleShape::kBox;
      ob.size = p.Vec3(o, path, "size", true);
      if (o["size"].IsDefined() && (ob.size.array() <= 0).any()) {
        p.Fail(Line(o["size"]), path + ".size", Show(o["size"]), "edges must be > 0");
      }
      const Eigen::Vector3d rpy = kDeg * p.Vec3(o, path, "rpy_deg", false);
      ob.rotation = OrientedBox::FromRollPitchYaw(rpy.x(), rpy.y(), rpy.z());
    } else if (type == "sphere" || type == "cylinder") {
      ob.shape = type == "sphere" ? ObstacleShape::kSphere : ObstacleShape::kCylinder;
      ob.radius = p.Number(o, path, "radius", 0.0, true, 1e-3, 10.0);
      if (ob.shape == ObstacleShape::kCylinder) {
        ob.height = p.Number(o, path, "height", 0.0, true, 1e-3, 20.0);
      }
    } else if (!type.empty()) {
      p.Fail(Line(o["type"]), path + ".type", type, "expected box, sphere or cylinder");
    }
    // Pedestrian speed at most (3.3.1: objects static or moving slowly).
    if (ob.velocity.norm() > 2.0) {
      p.Fail(Line(o["velocity"]), path + ".velocity", Show(o["velocity"]), "faster than 2 m/s");
    }
    for (const Obstacle& other : s.obstacles) {
      if (other.name == ob.name && !ob.name.empty()) {
        p.Fail(Line(o["name"]), path + ".name", ob.name, "duplicate obstacle name");
      }
    }
    s.obstacles.push_back(ob);
  }
}

void ParseUser(Parser& p, const YAML::Node& n, const LeverLimit& reach, Scenario& s) {
  if (!n.IsDefined()) return;
  if (!n.IsSequence()) {
    p.Fail(Line(n), "user", Show(n), "expected a list");
    return;
  }
  const bool swing = s.door.kind == DoorKind::kSwing;
  for (std::size_t i = 0; i < n.size(); ++i) {
    const std::string path = "user[" + std::to_string(i) + "]";
    const YAML::Node u = n[i];
    if (!p.Map(u, path,
               {"at", "action", "lever", "force", "release_angle", "target", "duration", "keys"})) {
      continue;
    }
    UserAction a;
    a.at = p.Number(u, path, "at", 0.0, true, 0.0, s.duration);
    a.lever = p.Number(u, path, "lever", UserAction{}.lever, false, 0.05, 2.0);
    const std::string action = p.Text(u, path, "action", true);
    const bool swing_only = action == "push" || action == "move_to";
    if (swing_only && !swing) {
      p.Fail(Line(u["action"]), path + ".action", action,
             "push and move_to drive the virtual hand of a swing door; use a profile");
    }
    // The hand grips the door somewhere on it: not beyond the farthest point from the hinge.
    const bool gripped = swing && (swing_only || action == "profile");
    const YAML::Node lever = u["lever"];
    if (lever.IsDefined() && !gripped && !action.empty()) {
      p.Fail(Line(lever), path + ".lever", Show(lever),
             "only push, move_to and a swing door's profile act at a lever");
    } else if (gripped && a.lever > reach.max) {
      std::ostringstream value;
      value << a.lever << (lever.IsDefined() ? "" : " (default)");
      p.Fail(lever.IsDefined() ? Line(lever) : Line(u), path + ".lever", value.str(),
             "longer than the door: " + reach.basis);
    }
    if (action == "push") {
      a.kind = UserActionKind::kPush;
      a.force = p.Number(u, path, "force", 0.0, true, -90.0, 90.0);  // 4.2.1.1
      a.release_angle = p.Number(u, path, "release_angle", 0.0, true, -0.1, 2.0);
    } else if (action == "move_to") {
      a.kind = UserActionKind::kMoveTo;
      a.target = p.Number(u, path, "target", 0.0, true, 0.0, 2.0);
    } else if (action == "release") {
      a.kind = UserActionKind::kRelease;
    } else if (action == "touch") {
      a.kind = UserActionKind::kTouch;
      a.duration = p.Number(u, path, "duration", 0.0, true, 0.0, 1e3);
    } else if (action == "profile") {
      a.kind = UserActionKind::kProfile;
      const YAML::Node keys = u["keys"];
      const std::size_t width = swing ? 2 : 3;
      if (!keys.IsDefined() || !keys.IsSequence() || keys.size() == 0) {
        p.Fail(keys.IsDefined() ? Line(keys) : Line(u), path + ".keys", Show(keys),
               swing ? "expected a list of [t, F]" : "expected a list of [t, f_x, f_y]");
        continue;
      }
      for (std::size_t k = 0; k < keys.size(); ++k) {
        const std::string key_path = path + ".keys[" + std::to_string(k) + "]";
        std::vector<double> v;
        if (keys[k].IsSequence() && keys[k].size() == width) {
          for (std::size_t j = 0; j < width; ++j) {
            double x = 0.0;
            if (keys[k][j].IsScalar() && YAML::convert<double>::decode(keys[k][j], x))
              v.push_back(x);
          }
        }
        if (v.size() != width) {
          p.Fail(Line(keys[k]), key_path, Show(keys[k]),
                 swing ? "expected [t, F]" : "expected [t, f_x, f_y]");
          continue;
        }
        if (swing) {
          a.keys.push_back({v[0], v[1]});
        } else {
          a.planar_keys.emplace_back(v[0], v[1], v[2]);
        }
      }
      if (swing && a.keys.size() == keys.size()) {
        auto profile = ForceProfile::Create(a.keys);
        if (!profile) p.Fail(Line(keys), path + ".keys", Show(keys), profile.message());
      }
      if (!swing) {
        for (std::size_t k = 0; k < a.planar_keys.size(); ++k) {
          const Eigen::Vector3d& key = a.planar_keys[k];
          if ((k > 0 && !(key.x() > a.planar_keys[k - 1].x())) || key.tail<2>().norm() > 90.0) {
            p.Fail(Line(keys[k]), path + ".keys[" + std::to_string(k) + "]", Show(keys[k]),
                   "times must increase and |f| <= 90 N (4.2.1.1)");
          }
        }
      }
    } else if (!action.empty()) {
      p.Fail(Line(u["action"]), path + ".action", action,
             "expected push, move_to, release, touch or profile");
    }
    s.user.push_back(a);
  }
}

void ParseCommands(Parser& p, const YAML::Node& n, Scenario& s) {
  if (!n.IsDefined()) return;
  if (!n.IsSequence()) {
    p.Fail(Line(n), "commands", Show(n), "expected a list");
    return;
  }
  for (std::size_t i = 0; i < n.size(); ++i) {
    const std::string path = "commands[" + std::to_string(i) + "]";
    const YAML::Node c = n[i];
    if (!p.Map(c, path, {"at", "signal", "duration", "goal"})) continue;
    Command cmd;
    cmd.at = p.Number(c, path, "at", 0.0, true, 0.0, s.duration);
    const std::string signal = p.Text(c, path, "signal", true);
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
      p.Fail(Line(c["signal"]), path + ".signal", signal,
             "expected AO, AC, APO, APC or EMERGENCY (Tab. 5.4)");
    }
    const bool held =
        cmd.signal == DoorSignal::kAutoPushOpen || cmd.signal == DoorSignal::kAutoPushClose;
    cmd.duration = p.Number(c, path, "duration", 0.0, held, 0.0, 1e3);
    if (!held && c["duration"].IsDefined()) {
      p.Fail(Line(c["duration"]), path + ".duration", Show(c["duration"]),
             "only the held buttons APO and APC have a duration");
    }
    if (c["goal"].IsDefined()) {
      if (s.door.kind == DoorKind::kSwing) {
        p.Fail(Line(c["goal"]), path + ".goal", Show(c["goal"]), "goals are for two-DOF doors");
      } else {
        const std::vector<double> g = p.Numbers(c, path, "goal", 2, true);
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

std::vector<std::string> ParseModes(Parser& p, const YAML::Node& e, const std::string& path) {
  std::vector<std::string> modes;
  const YAML::Node n = e["modes"];
  if (!n.IsDefined() || !n.IsSequence() || n.size() == 0) {
    p.Fail(n.IsDefined() ? Line(n) : Line(e), path + ".modes", Show(n),
           "expected a non-empty list of door modes");
    return modes;
  }
  for (std::size_t i = 0; i < n.size(); ++i) {
    const std::string name = n[i].IsScalar() ? n[i].Scalar() : Show(n[i]);
    if (std::find(kModeNames.begin(), kModeNames.end(), name) == kModeNames.end()) {
      p.Fail(Line(n[i]), path + ".modes[" + std::to_string(i) + "]", name,
             "expected READY, AUTO_OPEN, AUTO_CLOSE, AUTO_PUSH_OPEN, AUTO_PUSH_CLOSE, PUSH_STOP, "
             "REGULAR_STOP, EMERGENCY_STOP, HAND_MODE or SAFE_STATE");
      continue;
    }
    modes.push_back(name);
  }
  return modes;
}

void ParseFaults(Parser& p, const YAML::Node& n, Scenario& s) {
  if (!n.IsDefined()) return;
  if (!n.IsSequence()) {
    p.Fail(Line(n), "faults", Show(n), "expected a list");
    return;
  }
  for (std::size_t i = 0; i < n.size(); ++i) {
    const std::string path = "faults[" + std::to_string(i) + "]";
    const YAML::Node f = n[i];
    if (!p.Map(f, path, {"at", "kind"})) continue;
    FaultInjection fault;
    fault.at = p.Number(f, path, "at", 0.0, true, 0.0, s.duration);
    const std::string kind = p.Text(f, path, "kind", true);
    if (kind == "sensor_silent") {
      fault.kind = FaultKind::kSensorSilent;
    } else if (kind == "sensor_bad_crc") {
      fault.kind = FaultKind::kSensorBadCrc;
    } else if (!kind.empty()) {
      p.Fail(Line(f["kind"]), path + ".kind", kind, "expected sensor_silent or sensor_bad_crc");
    }
    s.faults.push_back(fault);
  }
}

// Contact expectations judge rigid obstacles: the named one must be rigid, or one must exist.
void CheckRigidObstacle(Parser& p, const YAML::Node& e, const std::string& path,
                        const std::string& kind, const Scenario& s, const std::string& name) {
  bool rigid = false;
  for (const Obstacle& o : s.obstacles) {
    if (o.name == name && o.stiffness > 0) {
      p.Fail(Line(e["obstacle"]), path + ".obstacle", name,
             "is compliant (a stiffness); " + kind + " judges rigid obstacles");
    }
    rigid = rigid || ((name.empty() || o.name == name) && o.stiffness == 0);
  }
  if (!rigid && name.empty()) {
    p.Fail(Line(e["kind"]), path + ".kind", kind, "needs a rigid obstacle");
  }
}

void ParseExpectations(Parser& p, const YAML::Node& n, Scenario& s) {
  if (!n.IsDefined()) return;
  if (!n.IsSequence()) {
    p.Fail(Line(n), "expect", Show(n), "expected a list");
    return;
  }
  for (std::size_t i = 0; i < n.size(); ++i) {
    const std::string path = "expect[" + std::to_string(i) + "]";
    const YAML::Node e = n[i];
    if (!p.Map(e, path, {"kind", "value", "min", "max", "by", "obstacle", "modes", "cycles"})) {
      continue;
    }
    Expectation x;
    const std::string kind = p.Text(e, path, "kind", true);
    x.by = p.Number(e, path, "by", 0.0, false, 0.0, s.duration);
    x.obstacle = p.Text(e, path, "obstacle", false);
    if (!x.obstacle.empty()) {
      bool found = false;
      for (const Obstacle& o : s.obstacles) found = found || o.name == x.obstacle;
      if (!found) p.Fail(Line(e["obstacle"]), path + ".obstacle", x.obstacle, "no such obstacle");
    }
    const bool swing = s.door.kind == DoorKind::kSwing;
    if (kind == "no_collision") {
      x.kind = ExpectationKind::kNoCollision;
    } else if (kind == "min_clearance") {
      x.kind = ExpectationKind::kMinClearance;
      x.value = p.Number(e, path, "value", 0.0, true, 0.0, 10.0);
    } else if (kind == "final_angle" || kind == "final_joints") {
      x.kind = kind == "final_angle" ? ExpectationKind::kFinalAngle : ExpectationKind::kFinalJoints;
      if ((x.kind == ExpectationKind::kFinalAngle) != swing) {
        p.Fail(Line(e["kind"]), path + ".kind", kind,
               swing ? "a swing door has final_angle" : "a two-DOF door has final_joints");
      }
      if (x.kind == ExpectationKind::kFinalAngle) {
        x.min = p.Number(e, path, "min", 0.0, true);
        x.max = p.Number(e, path, "max", 0.0, true);
        if (x.max < x.min && e["max"].IsDefined()) {
          p.Fail(Line(e["max"]), path + ".max", Show(e["max"]), "below min");
        }
      } else {
        const std::vector<double> lo = p.Numbers(e, path, "min", 2, true);
        const std::vector<double> hi = p.Numbers(e, path, "max", 2, true);
        if (lo.size() == 2 && hi.size() == 2) {
          x.min_joints = {lo[0], lo[1]};
          x.max_joints = {hi[0], hi[1]};
          if ((x.max_joints.array() < x.min_joints.array()).any()) {
            p.Fail(Line(e["max"]), path + ".max", Show(e["max"]), "below min");
          }
        }
      }
    } else if (kind == "latched") {
      x.kind = ExpectationKind::kLatched;
      x.value = p.Flag(e, path, "value", true) ? 1.0 : 0.0;
      if (!swing) p.Fail(Line(e["kind"]), path + ".kind", kind, "only swing doors have a latch");
    } else if (kind == "max_clamping_force") {
      x.kind = ExpectationKind::kMaxClampingForce;
      x.value = p.Number(e, path, "value", 0.0, true, 0.0, 1e4);
      bool compliant = false;
      for (const Obstacle& o : s.obstacles) compliant = compliant || o.stiffness > 0;
      if (!compliant) {
        p.Fail(Line(e["kind"]), path + ".kind", kind, "needs an obstacle with a stiffness");
      }
    } else if (kind == "max_speed") {
      x.kind = ExpectationKind::kMaxSpeed;
      x.value = p.Number(e, path, "value", 0.0, true, 0.0, 100.0);
    } else if (kind == "max_angle") {
      x.kind = ExpectationKind::kMaxAngle;
      x.value = p.Number(e, path, "value", 0.0, true, -kPi, kPi);
      if (!swing) p.Fail(Line(e["kind"]), path + ".kind", kind, "only for swing doors");
    } else if (kind == "mode_sequence") {
      x.kind = ExpectationKind::kModeSequence;
      x.modes = ParseModes(p, e, path);
    } else if (kind == "latch_speed") {
      x.kind = ExpectationKind::kLatchSpeed;
      x.min = p.Number(e, path, "min", 0.0, true, 0.0, 10.0);
      x.max = p.Number(e, path, "max", 0.0, true, 0.0, 10.0);
      if (x.max < x.min && e["max"].IsDefined()) {
        p.Fail(Line(e["max"]), path + ".max", Show(e["max"]), "below min");
      }
      if (!swing) p.Fail(Line(e["kind"]), path + ".kind", kind, "only swing doors have a latch");
    } else if (kind == "safe_state_within") {
      x.kind = ExpectationKind::kSafeStateWithin;
      x.value = p.Number(e, path, "cycles", 0.0, true, 0.0, 1000.0);
      if (s.faults.empty()) {
        p.Fail(Line(e["kind"]), path + ".kind", kind, "needs an injected fault (faults:)");
      }
    } else if (kind == "opening_limit") {
      x.kind = ExpectationKind::kOpeningLimit;
      x.value = p.Number(e, path, "value", 0.0, true, 0.0, 0.5);
      if (!swing) p.Fail(Line(e["kind"]), path + ".kind", kind, "only for swing doors");
    } else if (kind == "reaches_speed") {
      x.kind = ExpectationKind::kReachesSpeed;
      x.value = p.Number(e, path, "value", 0.0, true, 0.0, 100.0);
    } else if (kind == "angle_drift") {
      x.kind = ExpectationKind::kAngleDrift;
      x.value = p.Number(e, path, "value", 0.0, true, 0.0, 3.0);
      if (!swing) p.Fail(Line(e["kind"]), path + ".kind", kind, "only for swing doors");
    } else if (kind == "within_phi_obs") {
      x.kind = ExpectationKind::kWithinPhiObs;
      x.value = p.Number(e, path, "value", 0.0, false, 0.0, 0.5);
      if (!swing) p.Fail(Line(e["kind"]), path + ".kind", kind, "only for swing doors");
    } else if (kind == "max_impact_speed" || kind == "max_contact_force") {
      const bool speed = kind == "max_impact_speed";
      x.kind = speed ? ExpectationKind::kMaxImpactSpeed : ExpectationKind::kMaxContactForce;
      x.value = speed ? p.Number(e, path, "value", 0.0, true, 0.0, 100.0)
                      : p.Number(e, path, "value", 0.0, true, 0.0, 1e6);
      if (!swing) p.Fail(Line(e["kind"]), path + ".kind", kind, "only for swing doors");
      CheckRigidObstacle(p, e, path, kind, s, x.obstacle);
    } else if (!kind.empty()) {
      p.Fail(Line(e["kind"]), path + ".kind", kind,
             "expected no_collision, min_clearance, final_angle, final_joints, latched, "
             "max_clamping_force, max_speed, max_angle, mode_sequence, latch_speed, "
             "safe_state_within, opening_limit, reaches_speed, angle_drift, within_phi_obs, "
             "max_impact_speed or max_contact_force");
    }
    s.expectations.push_back(x);
  }
}

runtime::Expected<Scenario> Parse(const YAML::Node& root, Parser& p) {
  Scenario s;
  s.file = p.file();
  if (!p.Map(root, "",
             {"schema", "name", "description", "source", "door", "vehicle", "simulation",
              "obstacles", "user", "commands", "faults", "profile", "expect"})) {
    return runtime::Error{p.message()};
  }
  const std::string schema = p.Text(root, "", "schema", true);
  if (!schema.empty() && schema != "activedoor.scenario/1") {
    p.Fail(Line(root["schema"]), "schema", schema, "expected 'activedoor.scenario/1'");
  }
  s.name = p.Text(root, "", "name", true);
  s.description = p.Text(root, "", "description", false);
  s.source = p.Text(root, "", "source", false);
  const YAML::Node sim = root["simulation"];
  if (p.Map(sim, "simulation", {"duration", "step", "seed"})) {
    s.duration = p.Number(sim, "simulation", "duration", 1.0, true, 1e-3, 3600.0);
    s.step = p.Number(sim, "simulation", "step", 1e-3, false, 1e-5, 1e-2);
    s.seed = static_cast<std::uint64_t>(p.Number(sim, "simulation", "seed", 1.0, false, 0.0, 1e15));
  }
  const LeverLimit reach = ParseDoor(p, root["door"], s);
  ParseVehicle(p, root["vehicle"], s);
  ParseObstacles(p, root["obstacles"], s);
  ParseUser(p, root["user"], reach, s);
  ParseCommands(p, root["commands"], s);
  ParseFaults(p, root["faults"], s);
  s.profile = p.Text(root, "", "profile", false);
  ParseExpectations(p, root["expect"], s);
  if (!p.ok()) return runtime::Error{p.message()};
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
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const YAML::BadFile&) {
    return runtime::Error{path + ": cannot open scenario file"};
  } catch (const YAML::Exception& e) {
    return runtime::Error{path + ":" + std::to_string(e.mark.line + 1) + ": " + e.msg};
  }
  Parser p(path, params_dir);
  return Parse(root, p);
}

runtime::Expected<Scenario> ParseScenario(const std::string& yaml, const std::string& name,
                                          const std::string& params_dir) {
  YAML::Node root;
  try {
    root = YAML::Load(yaml);
  } catch (const YAML::Exception& e) {
    return runtime::Error{name + ":" + std::to_string(e.mark.line + 1) + ": " + e.msg};
  }
  Parser p(name, params_dir);
  return Parse(root, p);
}

}  // namespace activedoor::sim
