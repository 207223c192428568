#include "activedoor/collision/door_hull.h"

#include <algorithm>
#include <cmath>

#include "activedoor/sim/door_geometry.h"

namespace activedoor::collision {
namespace {

struct Point2 {
  double x, z;
};

double Cross(const Point2& o, const Point2& a, const Point2& b) {
  return (a.x - o.x) * (b.z - o.z) - (a.z - o.z) * (b.x - o.x);
}

// Andrew's monotone chain: the hull counter-clockwise in (x, z), collinear points dropped.
std::vector<Point2> Hull2(std::vector<Point2> p) {
  std::sort(p.begin(), p.end(), [](const Point2& a, const Point2& b) {
    return a.x < b.x || (a.x == b.x && a.z < b.z);
  });
  if (p.size() < 3) return p;
  std::vector<Point2> h(2 * p.size());
  std::size_t k = 0;
  for (const Point2& q : p) {
    while (k >= 2 && Cross(h[k - 2], h[k - 1], q) <= 1e-12) --k;
    h[k++] = q;
  }
  for (std::size_t i = p.size() - 1, t = k + 1; i-- > 0;) {
    while (k >= t && Cross(h[k - 2], h[k - 1], p[i]) <= 1e-12) --k;
    h[k++] = p[i];
  }
  h.resize(k - 1);
  return h;
}

}  // namespace

runtime::Expected<ConvexHull> ExtrudedHull(const std::vector<Eigen::Vector3d>& points) {
  if (points.empty()) return runtime::Error{"door hull: no vertices"};
  std::vector<Point2> xz;
  double y_min = points.front().y(), y_max = y_min;
  for (const Eigen::Vector3d& p : points) {
    if (!p.allFinite()) return runtime::Error{"door hull: a vertex is not finite"};
    xz.push_back({p.x(), p.z()});
    y_min = std::min(y_min, p.y());
    y_max = std::max(y_max, p.y());
  }
  const std::vector<Point2> outline = Hull2(std::move(xz));
  if (outline.size() < 3) return runtime::Error{"door hull: the outline spans no area in (x, z)"};
  if (y_max - y_min <= 0.0) return runtime::Error{"door hull: zero thickness between the skins"};

  // Vertices 0..n-1 on the skin at y_min, n..2n-1 at y_max. Counter-clockwise in (x, z) means a
  // normal along x cross z = -y: outward for the y_min face, so the y_max face runs backwards.
  const int n = static_cast<int>(outline.size());
  ConvexHull hull;
  for (double y : {y_min, y_max})
    for (const Point2& q : outline) hull.vertices.emplace_back(q.x, y, q.z);
  hull.faces.push_back(n);
  for (int i = 0; i < n; ++i) hull.faces.push_back(i);
  hull.faces.push_back(n);
  for (int i = n; i-- > 0;) hull.faces.push_back(n + i);
  for (int i = 0; i < n; ++i) {
    const int j = (i + 1) % n;
    hull.faces.insert(hull.faces.end(), {4, i, n + i, n + j, j});
  }
  hull.face_count = n + 2;
  return hull;
}

runtime::Expected<DoorCollisionGeometry> LoadDoorCollisionGeometry(const std::string& path) {
  auto geometry = sim::DoorGeometry::Load(path);
  if (!geometry) return runtime::Error{geometry.message()};
  auto hull = ExtrudedHull(geometry->hull());
  if (!hull) return runtime::Error{path + ": " + hull.message()};
  DoorCollisionGeometry out{std::move(*hull), {}};
  for (const sim::OrientedBox& b : geometry->body())
    out.body.push_back({b.name, b.center, b.half_extents, b.rotation});
  return out;
}

}  // namespace activedoor::collision
