#include "activedoor/sim/camera/render_scene.h"

#include <cmath>
#include <limits>

namespace activedoor::sim::camera {
namespace {

constexpr double kEpsilon = 1e-9;

}  // namespace

int EncodeLabel(const SurfaceLabel& label) {
  switch (label.kind) {
    case SurfaceKind::kNone:
      return -1;
    case SurfaceKind::kGround:
      return 0;
    case SurfaceKind::kObstacle:
      return 1 + label.index;
    case SurfaceKind::kBody:
      return 1000 + label.index;
    case SurfaceKind::kDoor:
      return 2000;
  }
  return -1;
}

SurfaceLabel DecodeLabel(int code) {
  if (code < 0) return {};
  if (code == 0) return {SurfaceKind::kGround, -1};
  if (code < 1000) return {SurfaceKind::kObstacle, code - 1};
  if (code < 2000) return {SurfaceKind::kBody, code - 1000};
  return {SurfaceKind::kDoor, -1};
}

RenderScene::RenderScene(const Eigen::Vector3d& ground_point, const Eigen::Vector3d& up)
    : up_(up.normalized()), ground_offset_(up_.dot(ground_point)) {}

RenderScene RenderScene::FromScenario(const Scenario& scenario, const DoorGeometry* geometry,
                                      const std::optional<DoorPose>& door, double t,
                                      double ground_z) {
  const Eigen::Vector3d up = -GravityInCar(scenario.vehicle).normalized();
  RenderScene scene(Eigen::Vector3d(1.4, 0.0, ground_z), up);
  for (std::size_t i = 0; i < scenario.obstacles.size(); ++i)
    scene.AddObstacle(scenario.obstacles[i], static_cast<int>(i), t);
  if (geometry != nullptr) {
    for (std::size_t i = 0; i < geometry->body().size(); ++i) {
      const OrientedBox& b = geometry->body()[i];
      scene.AddBox(b.center, b.half_extents, b.rotation, {SurfaceKind::kBody, static_cast<int>(i)});
    }
    if (door) {
      const Eigen::Vector3d lo = geometry->hull_min();
      const Eigen::Vector3d hi = geometry->hull_max();
      scene.AddBox(door->ToCar(0.5 * (lo + hi)), 0.5 * (hi - lo), door->rotation,
                   {SurfaceKind::kDoor, -1});
    }
  }
  return scene;
}

void RenderScene::AddBox(const Eigen::Vector3d& center, const Eigen::Vector3d& half_extents,
                         const Eigen::Matrix3d& rotation, SurfaceLabel label) {
  primitives_.push_back({Kind::kBox, center, half_extents, rotation, label});
}

void RenderScene::AddSphere(const Eigen::Vector3d& center, double radius, SurfaceLabel label) {
  primitives_.push_back({Kind::kSphere, center, Eigen::Vector3d(radius, radius, radius),
                         Eigen::Matrix3d::Identity(), label});
}

void RenderScene::AddCylinder(const Eigen::Vector3d& base, double radius, double height,
                              SurfaceLabel label) {
  primitives_.push_back({Kind::kCylinder, base, Eigen::Vector3d(radius, radius, height),
                         Eigen::Matrix3d::Identity(), label});
}

void RenderScene::AddObstacle(const Obstacle& o, int index, double t) {
  const SurfaceLabel label{SurfaceKind::kObstacle, index};
  const Eigen::Vector3d c = o.center + o.velocity * t;
  switch (o.shape) {
    case ObstacleShape::kBox:
      AddBox(c, 0.5 * o.size, o.rotation, label);
      break;
    case ObstacleShape::kSphere:
      AddSphere(c, o.radius, label);
      break;
    case ObstacleShape::kCylinder:
      AddCylinder(c, o.radius, o.height, label);
      break;
  }
}

bool RenderScene::Intersect(const Primitive& p, const Eigen::Vector3d& origin,
                            const Eigen::Vector3d& dir, double t_max, Hit& hit) {
  switch (p.kind) {
    case Kind::kBox: {
      // Slabs in the box frame.
      const Eigen::Vector3d o = p.rotation.transpose() * (origin - p.center);
      const Eigen::Vector3d d = p.rotation.transpose() * dir;
      double t0 = 0.0;
      double t1 = t_max;
      int axis = -1;
      double sign = 0.0;
      for (int i = 0; i < 3; ++i) {
        if (std::abs(d(i)) < kEpsilon) {
          if (std::abs(o(i)) > p.half_extents(i)) return false;
          continue;
        }
        double a = (-p.half_extents(i) - o(i)) / d(i);
        double b = (p.half_extents(i) - o(i)) / d(i);
        double entry_sign = -1.0;  // entering through the -h face
        if (a > b) {
          std::swap(a, b);
          entry_sign = 1.0;
        }
        if (a > t0) {
          t0 = a;
          axis = i;
          sign = entry_sign;
        }
        t1 = std::min(t1, b);
        if (t0 > t1) return false;
      }
      if (axis < 0) return false;  // origin inside the box: a camera inside sees nothing of it
      hit.t = t0;
      hit.local = o + t0 * d;
      Eigen::Vector3d n = Eigen::Vector3d::Zero();
      n(axis) = sign;
      hit.normal = p.rotation * n;
      break;
    }
    case Kind::kSphere: {
      const Eigen::Vector3d oc = origin - p.center;
      const double b = oc.dot(dir);
      const double c = oc.squaredNorm() - p.half_extents(0) * p.half_extents(0);
      const double disc = b * b - c;
      if (disc < 0.0) return false;
      const double t = -b - std::sqrt(disc);
      if (t <= kEpsilon || t >= t_max) return false;
      hit.t = t;
      hit.local = oc + t * dir;
      hit.normal = hit.local.normalized();
      break;
    }
    case Kind::kCylinder: {
      const double r = p.half_extents(0);
      const double h = p.half_extents(2);
      const Eigen::Vector3d o = origin - p.center;
      double best = t_max;
      Eigen::Vector3d normal = Eigen::Vector3d::Zero();
      // Side: (o + t d)_xy on the circle.
      const double a = dir.x() * dir.x() + dir.y() * dir.y();
      if (a > kEpsilon) {
        const double b = o.x() * dir.x() + o.y() * dir.y();
        const double c = o.x() * o.x() + o.y() * o.y() - r * r;
        const double disc = b * b - a * c;
        if (disc >= 0.0) {
          const double t = (-b - std::sqrt(disc)) / a;
          const double z = o.z() + t * dir.z();
          if (t > kEpsilon && t < best && z >= 0.0 && z <= h) {
            best = t;
            normal = Eigen::Vector3d(o.x() + t * dir.x(), o.y() + t * dir.y(), 0.0) / r;
          }
        }
      }
      // Caps.
      if (std::abs(dir.z()) > kEpsilon) {
        for (const double zc : {0.0, h}) {
          const double t = (zc - o.z()) / dir.z();
          const Eigen::Vector3d q = o + t * dir;
          if (t > kEpsilon && t < best && q.x() * q.x() + q.y() * q.y() <= r * r) {
            best = t;
            normal = Eigen::Vector3d(0.0, 0.0, zc > 0.0 ? 1.0 : -1.0);
          }
        }
      }
      if (best >= t_max) return false;
      hit.t = best;
      hit.local = o + best * dir;
      hit.normal = normal;
      break;
    }
  }
  hit.point = origin + hit.t * dir;
  hit.label = p.label;
  return true;
}

std::optional<Hit> RenderScene::Cast(const Eigen::Vector3d& origin,
                                     const Eigen::Vector3d& dir) const {
  double t_max = std::numeric_limits<double>::infinity();
  std::optional<Hit> best;
  if (ground_enabled_) {
    const double denom = up_.dot(dir);
    const double t = (ground_offset_ - up_.dot(origin)) / denom;
    if (denom < -kEpsilon && t > kEpsilon) {
      Hit h;
      h.t = t;
      h.point = origin + t * dir;
      h.normal = up_;
      h.local = h.point;  // the ground's texture is anchored in the car frame
      h.label = {SurfaceKind::kGround, -1};
      best = h;
      t_max = t;
    }
  }
  for (const Primitive& p : primitives_) {
    Hit h;
    if (Intersect(p, origin, dir, t_max, h)) {
      t_max = h.t;
      best = h;
    }
  }
  return best;
}

}  // namespace activedoor::sim::camera
