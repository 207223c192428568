#include "activedoor/planning/obstacle_scene.h"

#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/cylinder.h>
#include <fcl/geometry/shape/sphere.h>
#include <fcl/narrowphase/collision.h>
#include <fcl/narrowphase/distance.h>

#include <cmath>
#include <limits>
#include <optional>

namespace activedoor::planning {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

fcl::Transform3d ToFcl(const Eigen::Isometry3d& pose) {
  fcl::Transform3d t = fcl::Transform3d::Identity();
  t.linear() = pose.linear();
  t.translation() = pose.translation();
  return t;
}

// Half extents of the axis-aligned box around an oriented box.
Eigen::Vector3d AabbHalf(const Eigen::Matrix3d& rotation, const Eigen::Vector3d& half) {
  return rotation.cwiseAbs() * half;
}

// Squared distance between two axis-aligned boxes (0 when they overlap).
double AabbGap2(const Eigen::Vector3d& amin, const Eigen::Vector3d& amax,
                const Eigen::Vector3d& bmin, const Eigen::Vector3d& bmax) {
  const Eigen::Vector3d gap = (bmin - amax).cwiseMax(amin - bmax).cwiseMax(Eigen::Vector3d::Zero());
  return gap.squaredNorm();
}

// Signed distance from a sphere to an oriented box: the centre in the box frame, clamped into
// the box, gives the nearest box point; inside, the distance to the nearest face is negative.
double SphereBoxDistance(const LinkBox& box, const Eigen::Vector3d& center, double radius) {
  const Eigen::Vector3d local = box.pose.linear().transpose() * (center - box.pose.translation());
  const Eigen::Vector3d outside = (local.cwiseAbs() - box.half_extents).cwiseMax(0.0);
  const double out = outside.norm();
  if (out > 0.0) return out - radius;
  return (local.cwiseAbs() - box.half_extents).maxCoeff() - radius;
}

}  // namespace

runtime::Expected<ObstacleScene> ObstacleScene::Create(
    const std::vector<collision::Obstacle>& obstacles) {
  ObstacleScene scene;
  scene.obstacles_ = obstacles;
  for (std::size_t i = 0; i < obstacles.size(); ++i) {
    const collision::Obstacle& o = obstacles[i];
    const std::string where =
        "planning: obstacle " + std::to_string(i) + " (id " + std::to_string(o.id) + ")";
    if (!o.position.allFinite() || !o.orientation.coeffs().allFinite() ||
        std::abs(o.orientation.norm() - 1.0) > 1e-6) {
      return runtime::Error{where +
                            ": position or orientation is not finite / not a unit "
                            "quaternion"};
    }
    Entry e;
    e.pose.linear() = o.orientation.toRotationMatrix();
    e.pose.translation() = o.position;
    Eigen::Vector3d half = Eigen::Vector3d::Zero();
    switch (o.shape) {
      case collision::ObstacleShape::kBox:
        if (!(o.size.array() > 0.0).all()) {
          return runtime::Error{where + ": a box needs three edge lengths > 0"};
        }
        e.geometry = std::make_shared<fcl::Boxd>(o.size);
        half = AabbHalf(e.pose.linear(), 0.5 * o.size);
        break;
      case collision::ObstacleShape::kSphere:
        if (!(o.size.x() > 0.0)) return runtime::Error{where + ": a sphere needs a radius > 0"};
        e.geometry = std::make_shared<fcl::Sphered>(o.size.x());
        e.sphere_radius = o.size.x();
        half = Eigen::Vector3d::Constant(o.size.x());
        break;
      case collision::ObstacleShape::kCylinder:
        if (!(o.size.x() > 0.0) || !(o.size.z() > 0.0)) {
          return runtime::Error{where + ": a cylinder needs a radius and a height > 0"};
        }
        e.geometry = std::make_shared<fcl::Cylinderd>(o.size.x(), o.size.z());
        // The cylinder's box (its own frame) is conservative for the world box.
        half = AabbHalf(e.pose.linear(), Eigen::Vector3d(o.size.x(), o.size.x(), 0.5 * o.size.z()));
        break;
    }
    e.aabb_min = o.position - half;
    e.aabb_max = o.position + half;
    scene.entries_.push_back(std::move(e));
  }
  return scene;
}

int ObstacleScene::FirstWithin(const LinkBox& box, double margin) const {
  const Eigen::Vector3d half =
      AabbHalf(box.pose.linear(), box.half_extents) + Eigen::Vector3d::Constant(margin);
  const Eigen::Vector3d bmin = box.pose.translation() - half;
  const Eigen::Vector3d bmax = box.pose.translation() + half;
  std::optional<fcl::Boxd> link;  // FCL's box only for the obstacles that need its narrow phase
  const fcl::Transform3d link_pose = ToFcl(box.pose);
  for (std::size_t i = 0; i < entries_.size(); ++i) {
    const Entry& e = entries_[i];
    if (AabbGap2(bmin, bmax, e.aabb_min, e.aabb_max) > 0.0) continue;
    if (e.sphere_radius > 0.0) {
      if (SphereBoxDistance(box, e.pose.translation(), e.sphere_radius) < margin) {
        return static_cast<int>(i);
      }
      continue;
    }
    if (!link) link.emplace(2.0 * box.half_extents);
    bool near = false;
    if (margin <= 0.0) {
      fcl::CollisionRequestd request;
      fcl::CollisionResultd result;
      near = fcl::collide(&*link, link_pose, e.geometry.get(), ToFcl(e.pose), request, result) > 0;
    } else {
      fcl::DistanceRequestd request;
      request.enable_signed_distance = true;
      fcl::DistanceResultd result;
      near = fcl::distance(&*link, link_pose, e.geometry.get(), ToFcl(e.pose), request, result) <
             margin;
    }
    if (near) return static_cast<int>(i);
  }
  return -1;
}

double ObstacleScene::Distance(const LinkBox& box) const {
  const Eigen::Vector3d half = AabbHalf(box.pose.linear(), box.half_extents);
  const Eigen::Vector3d bmin = box.pose.translation() - half;
  const Eigen::Vector3d bmax = box.pose.translation() + half;
  std::optional<fcl::Boxd> link;  // FCL's box only for the obstacles that need its narrow phase
  const fcl::Transform3d link_pose = ToFcl(box.pose);
  double best = kInf;
  for (const Entry& e : entries_) {
    // The boxes' gap is a lower bound of the shapes' distance: skip what cannot be nearer.
    const double gap2 = AabbGap2(bmin, bmax, e.aabb_min, e.aabb_max);
    if (gap2 >= best * best && best > 0.0) continue;
    if (e.sphere_radius > 0.0) {
      best = std::min(best, SphereBoxDistance(box, e.pose.translation(), e.sphere_radius));
      continue;
    }
    if (!link) link.emplace(2.0 * box.half_extents);
    fcl::DistanceRequestd request;
    request.enable_signed_distance = true;
    fcl::DistanceResultd result;
    const double d =
        fcl::distance(&*link, link_pose, e.geometry.get(), ToFcl(e.pose), request, result);
    best = std::min(best, d);
  }
  return best;
}

}  // namespace activedoor::planning
