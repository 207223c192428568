#include "activedoor/collision/collision_component.h"

#include <cmath>
#include <cstdio>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace activedoor::collision {
namespace {

static_assert(static_cast<int>(ObstacleSource::kStereoCamera) == msg::SOURCE_STEREO_CAMERA);
static_assert(static_cast<int>(ObstacleSource::kUltrasonic) == msg::SOURCE_ULTRASONIC);
static_assert(static_cast<int>(ObstacleSource::kVehicleBody) == msg::SOURCE_VEHICLE_BODY);
static_assert(static_cast<int>(ObstacleSource::kSimulation) == msg::SOURCE_SIMULATION);
static_assert(static_cast<int>(DangerLevel::kCollision) == msg::ZONE_CONTACT);

ObstacleShape ShapeOf(msg::ObstacleShape s) {
  switch (s) {
    case msg::SHAPE_SPHERE:
      return ObstacleShape::kSphere;
    case msg::SHAPE_CYLINDER:
      return ObstacleShape::kCylinder;
    case msg::SHAPE_BOX:
      break;
  }
  return ObstacleShape::kBox;
}

// A field-by-field copy (obstacle.h mirrors the message); a non-finite pose or size, or an
// unknown source, is not an obstacle the scene can hold and is skipped.
std::optional<Obstacle> FromMessage(const msg::Obstacle& m) {
  const auto& p = m.pose().position();
  const auto& q = m.pose().orientation();
  Obstacle o;
  o.id = m.id();
  o.shape = ShapeOf(m.shape());
  o.position = {p.x(), p.y(), p.z()};
  o.orientation = Eigen::Quaterniond(q.w(), q.x(), q.y(), q.z());
  o.size = {m.size().x(), m.size().y(), m.size().z()};
  o.confidence = m.confidence();
  const auto source = static_cast<int>(m.source());
  if (source < 0 || source >= static_cast<int>(kObstacleSourceCount)) return std::nullopt;
  o.source = static_cast<ObstacleSource>(source);
  if (!o.position.allFinite() || !o.size.allFinite() || !o.orientation.coeffs().allFinite() ||
      o.orientation.norm() < 1e-9) {
    return std::nullopt;
  }
  o.orientation.normalize();
  return o;
}

msg::DangerLevel TopicLevel(DangerLevel level) {
  switch (level) {
    case DangerLevel::kNone:
      return msg::DANGER_NONE;
    case DangerLevel::kDamping:
    case DangerLevel::kRepulsiveSpring:
      return msg::DANGER_WARNING;
    case DangerLevel::kStiffWall:
      return msg::DANGER_STOP;
    case DangerLevel::kCollision:
      break;
  }
  return msg::DANGER_COLLISION;
}

msg::Vector3 ToVector(const Eigen::Vector3d& v) {
  msg::Vector3 out;
  out.x(v.x());
  out.y(v.y());
  out.z(v.z());
  return out;
}

msg::ClampingZone TopicZone(ClampingZone zone) {
  switch (zone) {
    case ClampingZone::kSillInside:
      return msg::CLAMP_ZONE_SILL_INSIDE;
    case ClampingZone::kHingeSide:
      return msg::CLAMP_ZONE_HINGE_SIDE;
    case ClampingZone::kClosingEdgeOutside:
      break;
  }
  return msg::CLAMP_ZONE_CLOSING_EDGE_OUTSIDE;
}

runtime::Expected<std::vector<double>> ParseNumbers(const std::string& text, std::size_t count,
                                                    const std::string& key) {
  std::istringstream in(text);
  std::vector<double> values;
  double v = 0.0;
  while (in >> v) values.push_back(v);
  if (!in.eof() || values.size() != count) {
    return runtime::Error{"parameter " + key + " = '" + text + "': expected " +
                          std::to_string(count) + " numbers"};
  }
  return values;
}

}  // namespace

CollisionComponent::CollisionComponent(runtime::ComponentContext context)
    : Component(std::move(context)) {}

runtime::Status CollisionComponent::OnConfigure() {
  auto geometry = LoadDoorCollisionGeometry(geometry_path_.value());
  if (!geometry) return runtime::Error{name() + ": parameter geometry: " + geometry.message()};
  auto hinge = ParseNumbers(hinge_axis_.value(), 6, "hinge_axis");
  if (!hinge) return runtime::Error{name() + ": " + hinge.message()};
  const std::vector<double>& h = *hinge;
  SwingDoorCollisionParams p;
  p.hinge_lower = {h[0], h[1], h[2]};
  p.hinge_upper = {h[3], h[4], h[5]};
  p.closed_angle = 0.0;
  p.open_angle = open_angle_;
  p.free_clearance = free_clearance_;
  p.extra_inflation = extra_inflation_;
  p.danger = {.damping_clearance = damping_clearance_,
              .spring_clearance = spring_clearance_,
              .wall_clearance = wall_clearance_,
              .dead_time = dead_time_,
              .max_deceleration = max_deceleration_};
  p.clamping.warning_gap = clamping_warning_gap_;
  p.clamping.stop_gap = clamping_stop_gap_;
  auto checker = SwingDoorCollision::Create(std::move(*geometry), p);
  if (!checker) return runtime::Error{name() + ": " + checker.message()};
  checker_.emplace(std::move(*checker));
  sources_.emplace(static_cast<std::int64_t>(std::llround(obstacle_timeout_ * 1e9)));
  return {};
}

runtime::Status CollisionComponent::OnActivate() {
  sources_->Clear();
  checker_->SetObstacles({});
  last_check_slot_.reset();
  stale_reported_ = false;
  return {};
}

void CollisionComponent::OnObstacles(const msg::ObstacleSet& set) {
  std::vector<Obstacle> obstacles;
  obstacles.reserve(set.obstacles().size());
  for (const msg::Obstacle& m : set.obstacles()) {
    if (auto o = FromMessage(m)) obstacles.push_back(*o);
  }
  if (obstacles.size() != set.obstacles().size()) {
    logger().WarnThrottled(Now(), std::chrono::seconds(1),
                           "obstacle_set: skipped obstacles with a non-finite pose or size or an "
                           "unknown source");
  }
  sources_->Receive(Now().count(), obstacles);
}

void CollisionComponent::OnEstimate(const msg::DoorEstimate& estimate) {
  const auto stamp = static_cast<std::int64_t>(estimate.header().stamp_ns());
  const auto period_ns = static_cast<std::int64_t>(std::llround(period_ * 1e9));
  // One check in each period of the estimate clock, on a grid from time 0 rather than from the
  // first estimate: a run whose estimates arrive a transport hop later checks at the same
  // instants, and a stamp's jitter can neither skip nor double a check.
  if (period_ns > 0) {
    const std::int64_t slot = stamp / period_ns;
    if (last_check_slot_ && slot == *last_check_slot_) return;
    last_check_slot_ = slot;
  }

  if (sources_->Expire(Now().count())) checker_->SetObstacles(sources_->merged());
  const bool known = sources_->known();
  WatchFreshness(known);
  const double angle = estimate.position().empty() ? NAN : estimate.position()[0];
  const double velocity = estimate.velocity().empty() ? 0.0 : estimate.velocity()[0];
  if (!known || !estimate.valid() || !std::isfinite(angle) || !std::isfinite(velocity)) {
    PublishUnknown(estimate, angle, velocity);
    return;
  }
  PublishKnown(estimate, {.angle = angle, .velocity = velocity});
}

void CollisionComponent::PublishKnown(const msg::DoorEstimate& estimate,
                                      const SwingDoorState& door) {
  // phi_obs is searched in the opening direction whatever the door does (the topic's meaning).
  const SwingDoorCollisionReport r =
      checker_->Check({.angle = door.angle, .velocity = door.velocity, .direction = 1});
  state_out_.minimum_distance(r.nearest.distance);
  state_out_.nearest_point_door(ToVector(r.nearest.point_door));
  state_out_.nearest_point_obstacle(ToVector(r.nearest.point_obstacle));
  state_out_.nearest_obstacle_id(r.nearest.id);
  const auto& obstacles = checker_->scene().obstacles();
  state_out_.nearest_obstacle_source(
      r.nearest.obstacle >= 0 ? static_cast<msg::ObstacleSource>(
                                    obstacles[static_cast<std::size_t>(r.nearest.obstacle)].source)
                              : msg::SOURCE_SIMULATION);
  state_out_.danger_level(TopicLevel(r.level));
  state_out_.zone(static_cast<msg::AvoidanceZone>(r.level));
  state_out_.max_collision_free_position({PublishedPhiObs(r.phi_obs)});
  state_out_.time_to_collision(r.time_to_collision);
  state_out_.obstacles_known(true);
  state_out_.door_estimate_stamp_ns(estimate.header().stamp_ns());
  if (auto s = collision_.Publish(state_out_); !s) {
    logger().WarnThrottled(Now(), std::chrono::seconds(1), s.message());
  }

  clamping_out_ = {};
  clamping_out_.level(msg::CLAMP_LEVEL_NONE);
  if (door.velocity < -closing_speed_.value()) {
    const SwingDoorCollisionReport closing =
        checker_->Check({.angle = door.angle, .velocity = door.velocity, .direction = -1});
    if (closing.clamping && closing.clamping->level != ClampingLevel::kNone) {
      const ClampingAlert& a = *closing.clamping;
      clamping_out_.level(a.level == ClampingLevel::kStop ? msg::CLAMP_LEVEL_STOP
                                                          : msg::CLAMP_LEVEL_WARNING);
      clamping_out_.zone(TopicZone(a.zone));
      clamping_out_.gap(std::max(a.gap, 0.0));
      clamping_out_.location(ToVector(a.location));
      clamping_out_.confidence(a.confidence);
      clamping_out_.body_part(a.body_part.substr(0, 31));
      clamping_out_.closing_speed(a.closing_speed);
    }
  }
  if (auto s = clamping_.Publish(clamping_out_); !s) {
    logger().WarnThrottled(Now(), std::chrono::seconds(1), s.message());
  }
}

// Floored to phi_obs_resolution, and exactly open_angle when nothing is in the way: a reader
// takes every change of phi_obs for a moving obstacle (motion control estimates its rate), so
// the last bits of the sweep's arithmetic must not change it from cycle to cycle.
double CollisionComponent::PublishedPhiObs(double phi_obs) const {
  const double open = open_angle_.value();
  if (phi_obs >= open - 1e-9) return open;
  const double step = phi_obs_resolution_.value();
  return step > 0.0 ? std::min(open, std::floor(phi_obs / step + 1e-9) * step) : phi_obs;
}

void CollisionComponent::PublishUnknown(const msg::DoorEstimate& estimate, double angle,
                                        double velocity) {
  state_out_ = {};
  state_out_.minimum_distance(0.0);
  state_out_.nearest_obstacle_source(msg::SOURCE_SIMULATION);
  state_out_.danger_level(msg::DANGER_STOP);
  state_out_.zone(msg::ZONE_UNKNOWN);
  // No further opening than where the door stands (nothing at all before its angle is known).
  state_out_.max_collision_free_position({std::isfinite(angle) ? std::max(angle, 0.0) : 0.0});
  state_out_.time_to_collision(0.0);
  state_out_.obstacles_known(false);
  state_out_.door_estimate_stamp_ns(estimate.header().stamp_ns());
  (void)collision_.Publish(state_out_);

  clamping_out_ = {};
  clamping_out_.level(msg::CLAMP_LEVEL_NONE);
  if (velocity < -closing_speed_.value()) {
    clamping_out_.level(msg::CLAMP_LEVEL_WARNING);
    clamping_out_.zone(msg::CLAMP_ZONE_CLOSING_EDGE_OUTSIDE);
    clamping_out_.gap(0.0);
    clamping_out_.confidence(0.0F);
    clamping_out_.body_part("unknown");
  }
  (void)clamping_.Publish(clamping_out_);
}

void CollisionComponent::WatchFreshness(bool known) {
  if (known == !stale_reported_) return;
  if (known) {
    stale_reported_ = false;
    ClearFault(kFaultObstaclesStale);
    return;
  }
  stale_reported_ = true;
  char why[160];
  std::snprintf(why, sizeof why,
                "no obstacle_set within %.0f ms (obstacle_timeout): surroundings unknown, "
                "DANGER_STOP and no further opening",
                obstacle_timeout_.value() * 1e3);
  ReportFault(kFaultObstaclesStale, why);
}

}  // namespace activedoor::collision
