#include "activedoor/sim/runner/door_clearance.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "activedoor/sim/door_pose.h"

namespace activedoor::sim {
namespace {

// Whether (x, z) lies inside the closed polygon `outline` (even-odd rule).
bool InsidePolygon(const std::vector<Eigen::Vector2d>& outline, const Eigen::Vector2d& p) {
  bool inside = false;
  for (std::size_t i = 0, j = outline.size() - 1; i < outline.size(); j = i++) {
    const Eigen::Vector2d& a = outline[i];
    const Eigen::Vector2d& b = outline[j];
    if ((a.y() > p.y()) != (b.y() > p.y()) &&
        p.x() < (b.x() - a.x()) * (p.y() - a.y()) / (b.y() - a.y()) + a.x()) {
      inside = !inside;
    }
  }
  return inside;
}

// Samples of one skin (the outline at constant y): its edges and a grid inside.
void SampleSkin(const std::vector<Eigen::Vector3d>& skin, double spacing,
                std::vector<Eigen::Vector3d>& out) {
  if (skin.size() < 3) return;
  const double y = skin.front().y();
  std::vector<Eigen::Vector2d> outline;
  Eigen::Vector2d lo = {skin[0].x(), skin[0].z()};
  Eigen::Vector2d hi = lo;
  for (const Eigen::Vector3d& v : skin) {
    outline.emplace_back(v.x(), v.z());
    lo = lo.cwiseMin(outline.back());
    hi = hi.cwiseMax(outline.back());
  }
  for (std::size_t i = 0; i < outline.size(); ++i) {
    const Eigen::Vector2d& a = outline[i];
    const Eigen::Vector2d& b = outline[(i + 1) % outline.size()];
    const int n = std::max(1, static_cast<int>(std::ceil((b - a).norm() / spacing)));
    for (int k = 0; k < n; ++k) {
      const Eigen::Vector2d p = a + (b - a) * (static_cast<double>(k) / n);
      out.emplace_back(p.x(), y, p.y());
    }
  }
  for (double x = lo.x() + 0.5 * spacing; x < hi.x(); x += spacing) {
    for (double z = lo.y() + 0.5 * spacing; z < hi.y(); z += spacing) {
      if (InsidePolygon(outline, {x, z})) out.emplace_back(x, y, z);
    }
  }
}

}  // namespace

double SignedDistance(const Obstacle& o, const Eigen::Vector3d& p) {
  switch (o.shape) {
    case ObstacleShape::kSphere:
      return (p - o.center).norm() - o.radius;
    case ObstacleShape::kCylinder: {
      // Vertical axis from the base centre up by `height`.
      const double radial =
          Eigen::Vector2d(p.x() - o.center.x(), p.y() - o.center.y()).norm() - o.radius;
      const double axial = std::max(o.center.z() - p.z(), p.z() - (o.center.z() + o.height));
      if (radial <= 0 && axial <= 0) return std::max(radial, axial);
      return Eigen::Vector2d(std::max(radial, 0.0), std::max(axial, 0.0)).norm();
    }
    case ObstacleShape::kBox: {
      const Eigen::Vector3d local = o.rotation.transpose() * (p - o.center);
      const Eigen::Vector3d q = local.cwiseAbs() - 0.5 * o.size;
      const double outside = q.cwiseMax(0.0).norm();
      const double inside = std::min(q.maxCoeff(), 0.0);
      return outside + inside;
    }
  }
  return std::numeric_limits<double>::infinity();
}

SwingDoorClearance::SwingDoorClearance(const DoorGeometry& geometry, const SwingDoorParams& door,
                                       std::vector<Obstacle> obstacles, double spacing)
    : door_(door), initial_(obstacles), obstacles_(std::move(obstacles)) {
  for (const Obstacle& o : obstacles_) moving_ = moving_ || o.velocity.norm() > 0;
  // The hull holds the outline on the outer skin, then the same outline on the inner skin.
  const std::vector<Eigen::Vector3d>& hull = geometry.hull();
  const std::size_t n = hull.size() / 2;
  SampleSkin({hull.begin(), hull.begin() + static_cast<std::ptrdiff_t>(n)}, spacing, samples_);
  SampleSkin({hull.begin() + static_cast<std::ptrdiff_t>(n), hull.end()}, spacing, samples_);
}

void SwingDoorClearance::MoveObstacles(double t) {
  for (std::size_t i = 0; i < obstacles_.size(); ++i) {
    obstacles_[i].center = initial_[i].center + initial_[i].velocity * t;
  }
}

void SwingDoorClearance::Tabulate(double lo, double hi, double step) {
  table_.reset();
  if (moving_) return;
  Table t;
  t.lo = lo;
  t.step = step;
  for (double phi = lo; phi <= hi + 0.5 * step; phi += step) {
    t.rigid.push_back(Sweep(phi, false, true));
    t.compliant.push_back(Sweep(phi, true, false));
    t.all.push_back(Sweep(phi, false, false));
  }
  table_ = std::move(t);
}

Clearance SwingDoorClearance::At(double phi, bool only_compliant, bool skip_compliant) const {
  if (table_) {
    const long i = std::lround((phi - table_->lo) / table_->step);
    if (i >= 0 && i < static_cast<long>(table_->all.size())) {
      const auto k = static_cast<std::size_t>(i);
      return only_compliant   ? table_->compliant[k]
             : skip_compliant ? table_->rigid[k]
                              : table_->all[k];
    }
  }
  return Sweep(phi, only_compliant, skip_compliant);
}

Clearance SwingDoorClearance::Sweep(double phi, bool only_compliant, bool skip_compliant) const {
  Clearance best;
  best.distance = std::numeric_limits<double>::infinity();
  const DoorPose pose = SwingDoorPose(door_, phi);
  const Eigen::Vector3d axis = (door_.hinge_upper - door_.hinge_lower).normalized();
  for (std::size_t k = 0; k < obstacles_.size(); ++k) {
    const Obstacle& o = obstacles_[k];
    const bool compliant = o.stiffness > 0;
    if ((only_compliant && !compliant) || (skip_compliant && compliant)) continue;
    for (const Eigen::Vector3d& s : samples_) {
      const Eigen::Vector3d p = pose.ToCar(s);
      const double d = SignedDistance(o, p);
      if (d < best.distance) {
        best.distance = d;
        best.obstacle = static_cast<int>(k);
        best.door_point = p;
        const Eigen::Vector3d r = p - door_.hinge_lower;
        best.lever = (r - r.dot(axis) * axis).norm();
      }
    }
  }
  return best;
}

double SwingDoorClearance::FirstContact(double from, double to, double margin, double step) const {
  for (double phi = from; phi < to; phi += step) {
    if (At(phi, false, true).distance < margin) return std::max(from, phi - step);
  }
  return to;
}

}  // namespace activedoor::sim
