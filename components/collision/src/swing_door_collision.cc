#include "activedoor/collision/swing_door_collision.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

namespace activedoor::collision {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

runtime::Status Bad(const std::string& key, double value, const std::string& why) {
  return runtime::Error{"collision." + key + " = " + std::to_string(value) + ": " + why};
}

// A body box as a convex hull in the car frame, so the scene can measure obstacles against it.
ConvexHull BoxHull(const BodyBox& box) {
  ConvexHull hull;
  for (int i = 0; i < 8; ++i) {
    const Eigen::Vector3d corner((i & 1) ? 1.0 : -1.0, (i & 2) ? 1.0 : -1.0, (i & 4) ? 1.0 : -1.0);
    hull.vertices.push_back(box.center + box.rotation * corner.cwiseProduct(box.half_extents));
  }
  // Corner i has bit 0: +x, bit 1: +y, bit 2: +z; faces counter-clockwise from outside.
  hull.faces = {4, 0, 4, 6, 2, 4, 1, 3, 7, 5, 4, 0, 1, 5, 4,
                4, 2, 6, 7, 3, 4, 0, 2, 3, 1, 4, 4, 5, 7, 6};
  hull.face_count = 6;
  return hull;
}

std::vector<ConvexHull> SceneLinks(const DoorCollisionGeometry& g) {
  std::vector<ConvexHull> links{g.hull};
  for (const BodyBox& b : g.body) links.push_back(BoxHull(b));
  return links;
}

// Unit vector from the door's nearest point towards the obstacle (also when penetrating).
Eigen::Vector3d TowardsObstacle(const Proximity& p) {
  const Eigen::Vector3d d = p.point_obstacle - p.point_door;
  const double norm = d.norm();
  if (norm < 1e-12) return Eigen::Vector3d::Zero();
  return (p.distance < 0.0 ? -d : d) / norm;
}

}  // namespace

runtime::Status SwingDoorCollisionParams::Validate() const {
  if (!hinge_lower.allFinite() || !hinge_upper.allFinite() ||
      (hinge_upper - hinge_lower).norm() < 1e-6)
    return runtime::Error{"collision.hinge_lower/hinge_upper: must be finite and distinct"};
  if (!(open_angle > closed_angle))
    return Bad("open_angle", open_angle, "must exceed closed_angle");
  if (!(free_clearance >= 0.0)) return Bad("free_clearance", free_clearance, "must be >= 0");
  if (!(extra_inflation >= 0.0)) return Bad("extra_inflation", extra_inflation, "must be >= 0");
  if (!(clamping.stop_gap > 0.0 && clamping.warning_gap > clamping.stop_gap))
    return Bad("clamping.warning_gap", clamping.warning_gap, "must exceed clamping.stop_gap > 0");
  if (!(clamping.body_proximity >= 0.0))
    return Bad("clamping.body_proximity", clamping.body_proximity, "must be >= 0");
  return danger.Validate();
}

runtime::Expected<SwingDoorCollision> SwingDoorCollision::Create(
    DoorCollisionGeometry geometry, const SwingDoorCollisionParams& params) {
  if (auto status = params.Validate(); !status.ok()) return runtime::Error{status.message()};
  if (geometry.hull.vertices.size() < 4 || geometry.hull.face_count < 4)
    return runtime::Error{"collision: the door hull needs at least 4 vertices and 4 faces"};
  return SwingDoorCollision(std::move(geometry), params);
}

SwingDoorCollision::SwingDoorCollision(DoorCollisionGeometry geometry,
                                       const SwingDoorCollisionParams& params)
    : params_(params),
      geometry_(std::move(geometry)),
      scene_(SceneLinks(geometry_), params.extra_inflation),
      axis_((params.hinge_upper - params.hinge_lower).normalized()) {
  hull_min_z_ = kInf;
  for (const Eigen::Vector3d& v : geometry_.hull.vertices) {
    max_lever_ = std::max(max_lever_, (v - axis_.dot(v) * axis_).norm());
    hull_min_z_ = std::min(hull_min_z_, v.z());
  }
}

Eigen::Isometry3d SwingDoorCollision::DoorPose(double angle) const {
  return Eigen::Translation3d(params_.hinge_lower) * Eigen::AngleAxisd(-angle, axis_);
}

void SwingDoorCollision::SetObstacles(const std::vector<Obstacle>& obstacles) {
  scene_.SetObstacles(obstacles);
  // Which obstacles sit next to the body is a property of the set alone (the body is static),
  // so it is found here once instead of every cycle.
  near_body_.clear();
  std::vector<double> best(obstacles.size(), kInf);
  std::vector<int> box(obstacles.size(), -1);
  for (int b = 1; b < scene_.link_count(); ++b)
    for (const Proximity& p :
         scene_.Near(b, Eigen::Isometry3d::Identity(), params_.clamping.body_proximity)) {
      const auto i = static_cast<std::size_t>(p.obstacle);
      if (p.distance < best[i]) best[i] = p.distance, box[i] = b - 1;
    }
  for (std::size_t i = 0; i < obstacles.size(); ++i)
    if (box[i] >= 0) near_body_.push_back({static_cast<int>(i), box[i]});
}

ObstacleDanger SwingDoorCollision::Danger(const Proximity& p, double velocity,
                                          double margin) const {
  const Eigen::Vector3d omega = -velocity * axis_;
  ObstacleDanger d{p, 0.0, 0.0, DangerLevel::kNone};
  d.closing_speed = omega.cross(p.point_door - params_.hinge_lower).dot(TowardsObstacle(p));
  d.margin = d.closing_speed > 0.0 ? margin : 0.0;
  d.level = Classify(params_.danger, p.distance, d.margin);
  return d;
}

SwingDoorCollisionReport SwingDoorCollision::Check(const SwingDoorState& state) const {
  SwingDoorCollisionReport report;
  const Eigen::Isometry3d pose = DoorPose(state.angle);
  report.direction =
      state.direction != 0 ? (state.direction > 0 ? 1 : -1) : (state.velocity < 0.0 ? -1 : 1);
  // Eq. (3.9) turned into distance: no door point travels farther than the longest lever times
  // the stopping angle. It applies to obstacles the door approaches.
  const double margin = max_lever_ * StoppingAngle(params_.danger, state.velocity);

  // Classify() falls with the distance and rises with the margin, so an obstacle whose lower
  // bound, with the full margin, classifies below the worst so far (or equal but farther) can
  // neither raise the level nor be nearer: it needs no narrow phase. The least bound goes first
  // as it usually sets both answers.
  thread_local std::vector<double> bounds;
  scene_.LowerBounds(0, pose, bounds);
  report.nearest.distance = kInf;
  const auto worse = [](const ObstacleDanger& a, const ObstacleDanger& b) {
    return a.level > b.level || (a.level == b.level && Nearer(a.proximity, b.proximity));
  };
  const auto measure = [&](std::size_t i) {
    const Proximity p = scene_.Between(0, pose, static_cast<int>(i));
    if (Nearer(p, report.nearest)) report.nearest = p;
    const ObstacleDanger d = Danger(p, state.velocity, margin);
    if (d.level != DangerLevel::kNone && worse(d, report.worst)) report.worst = d;
  };
  if (!bounds.empty()) {
    const auto first =
        static_cast<std::size_t>(std::min_element(bounds.begin(), bounds.end()) - bounds.begin());
    report.worst.proximity.distance = kInf;
    measure(first);
    for (std::size_t i = 0; i < bounds.size(); ++i) {
      if (i == first) continue;
      const int index = static_cast<int>(i);
      const DangerLevel could = Classify(params_.danger, bounds[i], margin);
      const bool could_be_worse = could > report.worst.level ||
                                  (could == report.worst.level && could != DangerLevel::kNone &&
                                   CouldBeNearer(bounds[i], index, report.worst.proximity));
      if (could_be_worse || CouldBeNearer(bounds[i], index, report.nearest)) measure(i);
    }
  }
  report.level = report.worst.level;
  if (report.level == DangerLevel::kNone) report.worst = {};

  const double range = std::max(0.0, report.direction > 0 ? params_.open_angle - state.angle
                                                          : state.angle - params_.closed_angle);
  const RevoluteSweep sweep{params_.hinge_lower, axis_, report.direction, range};
  const double free = scene_.FreeRotation(0, pose, sweep, params_.free_clearance);
  report.phi_obs = state.angle + report.direction * free;
  if (state.velocity * report.direction > 0.0 && free < range)
    report.time_to_collision = free / std::abs(state.velocity);

  if (report.direction < 0) report.clamping = CheckClamping(state, pose, bounds);
  return report;
}

std::optional<ClampingAlert> SwingDoorCollision::CheckClamping(
    const SwingDoorState& state, const Eigen::Isometry3d& pose,
    const std::vector<double>& bounds) const {
  const ClampingParams& c = params_.clamping;
  const double margin = max_lever_ * StoppingAngle(params_.danger, state.velocity);
  const Eigen::Vector3d omega = -state.velocity * axis_;
  const RevoluteSweep closing{params_.hinge_lower, axis_, -1,
                              std::max(0.0, state.angle - params_.closed_angle)};
  // The most urgent alert is that of the nearest object the closing door reaches: the level
  // only rises as the gap shrinks. So the gaps come first (cheap), then the reach test (an
  // advancement over the whole closing range) in order of the gap until one passes; a stable
  // sort keeps the first of equal gaps, as a scan would.
  struct Candidate {
    const BodyNeighbour* neighbour;
    Proximity proximity;
  };
  std::vector<Candidate> candidates;
  for (const BodyNeighbour& n : near_body_) {
    if (bounds[static_cast<std::size_t>(n.obstacle)] > c.warning_gap + margin) continue;
    const Proximity p = scene_.Between(0, pose, n.obstacle);
    if (p.distance <= c.warning_gap + margin) candidates.push_back({&n, p});
  }
  std::stable_sort(candidates.begin(), candidates.end(), [](const auto& a, const auto& b) {
    return a.proximity.distance < b.proximity.distance;
  });
  for (const Candidate& candidate : candidates) {
    const BodyNeighbour& n = *candidate.neighbour;
    const Proximity& p = candidate.proximity;
    // Only an object the closing door actually reaches is in the gap.
    if (!std::isfinite(scene_.FreeRotationTo(0, pose, closing, n.obstacle))) continue;
    ClampingAlert alert;
    alert.level =
        p.distance <= c.stop_gap + margin ? ClampingLevel::kStop : ClampingLevel::kWarning;
    const Eigen::Vector3d r = p.point_door - params_.hinge_lower;
    const double lever = (r - axis_.dot(r) * axis_).norm();
    const Eigen::Vector3d in_door = pose.inverse() * p.point_door;
    alert.zone = lever < c.hinge_side_lever                ? ClampingZone::kHingeSide
                 : in_door.z() < hull_min_z_ + c.sill_band ? ClampingZone::kSillInside
                                                           : ClampingZone::kClosingEdgeOutside;
    alert.body_part = geometry_.body[static_cast<std::size_t>(n.box)].name;
    const Obstacle& o = scene_.obstacles()[static_cast<std::size_t>(n.obstacle)];
    alert.obstacle_id = o.id;
    alert.gap = p.distance;
    alert.closing_speed = omega.cross(r).dot(TowardsObstacle(p));
    alert.location = p.point_obstacle;
    alert.confidence = o.confidence;
    return alert;
  }
  return std::nullopt;
}

}  // namespace activedoor::collision
