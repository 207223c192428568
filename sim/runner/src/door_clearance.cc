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
  // The samples lie on the hull's skins, so its vertices bound their lever.
  max_lever_ = geometry.MaxLever((door_.hinge_upper - door_.hinge_lower).normalized());
}

double SwingDoorClearance::StepReach(double velocity, double dt) const {
  return max_lever_ * std::abs(velocity) * dt + kReachMargin;
}

void SwingDoorClearance::MoveObstacles(double t) {
  for (std::size_t i = 0; i < obstacles_.size(); ++i) {
    obstacles_[i].center = initial_[i].center + initial_[i].velocity * t;
  }
}

void SwingDoorClearance::Tabulate(double lo, double hi, double step) {
  table_.reset();
  if (moving_ || !(step > 0) || !(hi > lo)) return;
  Table t;
  t.lo = lo;
  t.step = step;
  for (double phi = lo; phi <= hi + 0.5 * step; phi += step) {
    const std::vector<Clearance> each = Sweep(phi);
    t.each.insert(t.each.end(), each.begin(), each.end());
    ++t.angles;
  }
  table_ = std::move(t);
}

std::optional<std::size_t> SwingDoorClearance::Entry(double phi) const {
  if (!table_ || obstacles_.empty() || table_->angles < 2) return std::nullopt;
  const double x = (phi - table_->lo) / table_->step;
  if (!(x >= 0.0) || x > static_cast<double>(table_->angles - 1)) return std::nullopt;
  return static_cast<std::size_t>(x);
}

Clearance SwingDoorClearance::Closest(const std::vector<Clearance>& each, bool only_compliant,
                                      bool skip_compliant) const {
  Clearance best;
  best.distance = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k < each.size(); ++k) {
    const bool compliant = obstacles_[k].stiffness > 0;
    if ((only_compliant && !compliant) || (skip_compliant && compliant)) continue;
    if (each[k].distance < best.distance) best = each[k];
  }
  return best;
}

Clearance SwingDoorClearance::ClosestAt(std::size_t entry, bool only_compliant,
                                        bool skip_compliant) const {
  const std::size_t n = obstacles_.size();
  const auto first = table_->each.begin() + static_cast<std::ptrdiff_t>(entry * n);
  return Closest({first, first + static_cast<std::ptrdiff_t>(n)}, only_compliant, skip_compliant);
}

std::optional<std::size_t> SwingDoorClearance::NearestEntry(double phi) const {
  const auto i = Entry(phi);
  if (!i) return std::nullopt;
  const double above = table_->lo + static_cast<double>(*i + 1) * table_->step;
  return *i + 1 < table_->angles && above - phi < 0.5 * table_->step ? *i + 1 : *i;
}

Clearance SwingDoorClearance::At(double phi, bool only_compliant, bool skip_compliant) const {
  if (const auto k = NearestEntry(phi)) return ClosestAt(*k, only_compliant, skip_compliant);
  return Closest(Sweep(phi), only_compliant, skip_compliant);
}

std::vector<Clearance> SwingDoorClearance::Each(double phi) const {
  const auto i = Entry(phi);
  if (!i || *i + 1 >= table_->angles) return Sweep(phi);
  // Linear between the two entries, as GapsWithin gives the plant: a door resting on an
  // obstacle penetrates it by a fraction of a millimetre, less than the table's 1 mrad steps.
  const std::size_t n = obstacles_.size();
  const double frac = (phi - (table_->lo + static_cast<double>(*i) * table_->step)) / table_->step;
  std::vector<Clearance> each(table_->each.begin() + static_cast<std::ptrdiff_t>(*i * n),
                              table_->each.begin() + static_cast<std::ptrdiff_t>((*i + 1) * n));
  for (std::size_t k = 0; k < n; ++k) {
    const Clearance& above = table_->each[(*i + 1) * n + k];
    each[k].distance += frac * (above.distance - each[k].distance);
    if (frac >= 0.5) each[k].door_point = above.door_point;
  }
  return each;
}

std::vector<ObstacleGap> SwingDoorClearance::GapsWithin(double phi, double reach) const {
  std::vector<ObstacleGap> gaps;
  const std::size_t n = obstacles_.size();
  const auto entry = Entry(phi);
  if (entry && *entry + 1 < table_->angles) {
    const double frac =
        (phi - (table_->lo + static_cast<double>(*entry) * table_->step)) / table_->step;
    for (std::size_t k = 0; k < n; ++k) {
      const double d0 = table_->each[*entry * n + k].distance;
      const double d1 = table_->each[(*entry + 1) * n + k].distance;
      const double gap = d0 + frac * (d1 - d0);
      if (gap < reach) {
        gaps.push_back({static_cast<int>(k), {phi, gap, (d1 - d0) / table_->step}});
      }
    }
    return gaps;
  }
  constexpr double kDelta = 1e-3;  // [rad] of the finite difference
  const std::vector<Clearance> here = Sweep(phi);
  std::vector<Clearance> there;
  for (std::size_t k = 0; k < n; ++k) {
    if (here[k].distance >= reach) continue;
    if (there.empty()) there = Sweep(phi + kDelta);
    gaps.push_back({static_cast<int>(k),
                    {phi, here[k].distance, (there[k].distance - here[k].distance) / kDelta}});
  }
  return gaps;
}

std::vector<Clearance> SwingDoorClearance::Sweep(double phi) const {
  std::vector<Clearance> each(obstacles_.size());
  const DoorPose pose = SwingDoorPose(door_, phi);
  for (std::size_t k = 0; k < obstacles_.size(); ++k) {
    const Obstacle& o = obstacles_[k];
    Clearance& best = each[k];
    best.distance = std::numeric_limits<double>::infinity();
    best.obstacle = static_cast<int>(k);
    for (const Eigen::Vector3d& s : samples_) {
      const Eigen::Vector3d p = pose.ToCar(s);
      const double d = SignedDistance(o, p);
      if (d < best.distance) {
        best.distance = d;
        best.door_point = p;
      }
    }
  }
  return each;
}

double SwingDoorClearance::FirstContact(double from, double to, double margin, double step) const {
  for (double phi = from; phi < to; phi += step) {
    if (At(phi, false, true).distance < margin) return std::max(from, phi - step);
  }
  return to;
}

std::optional<BodyOverlap> FindBodyOverlap(const DoorGeometry& geometry,
                                           const SwingDoorParams& door, double lo, double hi,
                                           double step) {
  std::vector<Obstacle> boxes;
  for (const OrientedBox& b : geometry.body()) {
    Obstacle o;
    o.name = b.name;
    o.shape = ObstacleShape::kBox;
    o.center = b.center;
    o.size = 2.0 * b.half_extents;
    o.rotation = b.rotation;
    boxes.push_back(o);
  }
  const SwingDoorClearance body(geometry, door, std::move(boxes), 0.05);
  for (double phi = lo; phi <= hi + 0.5 * step; phi += step) {
    const Clearance c = body.At(phi);
    if (c.obstacle >= 0 && c.distance < 0) {
      return BodyOverlap{geometry.body()[static_cast<std::size_t>(c.obstacle)].name, phi};
    }
  }
  return std::nullopt;
}

}  // namespace activedoor::sim
