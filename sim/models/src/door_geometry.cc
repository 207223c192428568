#include "activedoor/sim/door_geometry.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "activedoor/sim/param_bounds.h"
#include "activedoor/sim/param_reader.h"

namespace activedoor::sim {

runtime::Expected<DoorGeometry> DoorGeometry::Load(const std::string& path) {
  auto reader = ParamReader::Open(path);
  if (!reader) return runtime::Error{reader.message()};
  ParamReader& r = *reader;
  if (const std::string schema = r.Text("schema", ""); schema != "activedoor.sim.door_geometry/1") {
    r.Fail("schema", schema.empty() ? "<missing>" : schema,
           "expected 'activedoor.sim.door_geometry/1'");
  }
  const std::vector<double> outline = r.Vector("door.outline_xz", bounds::kHullCoordinate, 6);
  if (outline.size() % 2 != 0) {
    r.Fail("door.outline_xz", std::to_string(outline.size()) + " numbers", "expected x, z pairs");
  }
  const double outer = r.Scalar("door.outer_skin_y", bounds::kSkinOffset);
  const double inner = r.Scalar("door.inner_skin_y", bounds::kSkinOffset);
  if (r.ok() && !(inner > outer)) {
    r.Fail("door.inner_skin_y", std::to_string(inner), "must be > door.outer_skin_y");
  }
  std::vector<OrientedBox> body;
  for (int i = 0; r.Has("body.box" + std::to_string(i)); ++i) {
    const std::string key = "body.box" + std::to_string(i);
    OrientedBox b;
    b.name = r.Text(key + ".name", key);
    const std::vector<double> c = r.Vector(key + ".center", bounds::kCarPoint, 3);
    const std::vector<double> s = r.Vector(key + ".size", bounds::kBoxEdge, 3);
    const std::vector<double> rpy = r.Vector(key + ".rpy", bounds::kBoxAngle, 3);
    if (c.size() != 3 || s.size() != 3 || rpy.size() != 3) continue;
    constexpr double kDeg = std::numbers::pi / 180.0;
    b.center = {c[0], c[1], c[2]};
    b.half_extents = 0.5 * Eigen::Vector3d(s[0], s[1], s[2]);
    b.rotation = OrientedBox::FromRollPitchYaw(rpy[0] * kDeg, rpy[1] * kDeg, rpy[2] * kDeg);
    body.push_back(b);
  }
  if (const runtime::Status st = r.Finish(); !st) return runtime::Error{st.message()};
  std::vector<Eigen::Vector3d> hull;
  for (double y : {outer, inner}) {
    for (std::size_t i = 0; i + 1 < outline.size(); i += 2) {
      hull.emplace_back(outline[i], y, outline[i + 1]);
    }
  }
  return DoorGeometry(std::move(hull), std::move(body));
}

std::vector<Eigen::Vector3d> DoorGeometry::HullInCar(const DoorPose& pose) const {
  std::vector<Eigen::Vector3d> out;
  out.reserve(hull_.size());
  for (const Eigen::Vector3d& v : hull_) out.push_back(pose.ToCar(v));
  return out;
}

Eigen::Vector3d DoorGeometry::hull_min() const {
  Eigen::Vector3d m = hull_.front();
  for (const Eigen::Vector3d& v : hull_) m = m.cwiseMin(v);
  return m;
}

Eigen::Vector3d DoorGeometry::hull_max() const {
  Eigen::Vector3d m = hull_.front();
  for (const Eigen::Vector3d& v : hull_) m = m.cwiseMax(v);
  return m;
}

double DoorGeometry::MaxLever(const Eigen::Vector3d& axis) const {
  double lever = 0.0;
  for (const Eigen::Vector3d& v : hull_) lever = std::max(lever, (v - v.dot(axis) * axis).norm());
  return lever;
}

}  // namespace activedoor::sim
