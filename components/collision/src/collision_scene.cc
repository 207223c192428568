#include "activedoor/collision/collision_scene.h"

#include <fcl/narrowphase/collision.h>
#include <fcl/narrowphase/distance.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <optional>

namespace activedoor::collision {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
// [m] FCL's GJK answers within its distance tolerance (1e-6 m); separating planes are moved
// this much towards the door so an inexact nearest point cannot certify a step too far.
constexpr double kPlaneSlack = 1e-5;
// [m] How far below the true distance a pair function may answer: GJK's tolerance (1e-6 m)
// with room for rounding (the sphere's closed form is exact to rounding). Lower bounds are
// lowered by this, so a bound never exceeds what Between() returns.
constexpr double kExactSlack = 1e-5;

std::shared_ptr<fcl::CollisionGeometryd> ObstacleGeometry(const Obstacle& o, double inflation) {
  switch (o.shape) {
    case ObstacleShape::kBox:
      return std::make_shared<fcl::Boxd>(o.size + Eigen::Vector3d::Constant(2 * inflation));
    case ObstacleShape::kSphere:
      return std::make_shared<fcl::Sphered>(o.size.x() + inflation);
    case ObstacleShape::kCylinder:
      return std::make_shared<fcl::Cylinderd>(o.size.x() + inflation, o.size.z() + 2 * inflation);
  }
  return nullptr;
}

fcl::Transform3d ToFcl(const Eigen::Isometry3d& pose) {
  fcl::Transform3d t = fcl::Transform3d::Identity();
  t.linear() = pose.linear();
  t.translation() = pose.translation();
  return t;
}

// Radius of the sphere about the obstacle's centre that holds it.
double BoundingRadius(const Obstacle& o, double inflation) {
  switch (o.shape) {
    case ObstacleShape::kBox:
      return 0.5 * o.size.norm() + std::sqrt(3.0) * inflation;
    case ObstacleShape::kSphere:
      return o.size.x() + inflation;
    case ObstacleShape::kCylinder:
      return std::hypot(o.size.x(), 0.5 * o.size.z()) + 2 * inflation;
  }
  return 0.0;
}

bool SameShape(const Obstacle& a, const Obstacle& b) {
  return a.id == b.id && a.shape == b.shape && a.size == b.size;
}

}  // namespace

struct CollisionScene::Impl {
  std::vector<ConvexHull> links;
  std::vector<std::shared_ptr<fcl::Convexd>> link_geometry;
  std::vector<Eigen::AlignedBox3d> link_box;  // link frame
  struct Face {
    Eigen::Vector3d normal;  // outward unit normal, link frame
    double offset;           // normal . x = offset on the face
    std::vector<int> corners;
  };
  std::vector<std::vector<Face>> link_faces;
  double inflation = 0.0;
  std::vector<Obstacle> obstacles;
  std::vector<std::unique_ptr<fcl::CollisionObjectd>> objects;
  // Per obstacle, kept with the set: the centre and radius of its bounding sphere.
  std::vector<Eigen::Vector3d> centre;
  std::vector<double> bounding_radius;

  // A link that is a right prism (two parallel caps, every other face parallel to their normal
  // `axis`, as ExtrudedHull and the body boxes are): the hull is its cross-section times the
  // interval [lo, hi] of axis . x, so a point's nearest point splits into the nearest point of
  // the cross-section (a 2-D polygon, through the side faces the point is outside of) and the
  // clamp of axis . x to the interval.
  struct Prism {
    Eigen::Vector3d axis;
    double lo, hi;
    std::vector<int> sides;  // indices into link_faces
    // Per side face: the ends of its edge in the cross-section (axis . x = 0).
    std::vector<Eigen::Vector3d> edge_a, edge_b;
  };
  std::vector<std::optional<Prism>> link_prism;

  static std::optional<Prism> FindPrism(const std::vector<Face>& faces,
                                        const std::vector<Eigen::Vector3d>& v) {
    constexpr double kParallel = 1e-9;
    for (std::size_t a = 0; a < faces.size(); ++a)
      for (std::size_t b = a + 1; b < faces.size(); ++b) {
        if (faces[a].normal.dot(faces[b].normal) > -1.0 + kParallel) continue;
        Prism p{faces[a].normal, -faces[b].offset, faces[a].offset, {}, {}, {}};
        bool ok = true;
        for (std::size_t i = 0; i < faces.size() && ok; ++i) {
          if (i == a || i == b) continue;
          ok = std::abs(faces[i].normal.dot(p.axis)) < kParallel;
          // The side's edge: its corners projected onto the cross-section, the two extremes
          // along the edge direction.
          const Eigen::Vector3d along = p.axis.cross(faces[i].normal);
          double lo = kInf, hi = -kInf;
          Eigen::Vector3d ea, eb;
          for (int c : faces[i].corners) {
            const Eigen::Vector3d q = v[static_cast<std::size_t>(c)] -
                                      p.axis.dot(v[static_cast<std::size_t>(c)]) * p.axis;
            const double t = along.dot(q);
            if (t < lo) lo = t, ea = q;
            if (t > hi) hi = t, eb = q;
          }
          p.sides.push_back(static_cast<int>(i));
          p.edge_a.push_back(ea);
          p.edge_b.push_back(eb);
        }
        if (ok) return p;
      }
    return std::nullopt;
  }

  // The nearest point of a prism link to an outside point `c` (link frame); false when `c` lies
  // inside or on the hull (the caller then takes the deepest face).
  static bool PrismNearest(const Prism& p, const std::vector<Face>& faces, const Eigen::Vector3d& c,
                           Eigen::Vector3d& nearest, double& distance) {
    const double t = p.axis.dot(c);
    const Eigen::Vector3d q = c - t * p.axis;
    const double t_clamped = std::clamp(t, p.lo, p.hi);
    double best = kInf;
    Eigen::Vector3d in_section = q;
    for (std::size_t i = 0; i < p.sides.size(); ++i) {
      const Face& f = faces[static_cast<std::size_t>(p.sides[i])];
      if (f.normal.dot(c) - f.offset <= 0.0) continue;
      // Outside this side: the nearest point of the section lies on one such side's edge.
      const Eigen::Vector3d ab = p.edge_b[i] - p.edge_a[i];
      const double s = std::clamp((q - p.edge_a[i]).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
      const Eigen::Vector3d e = p.edge_a[i] + s * ab;
      const double d = (q - e).squaredNorm();
      if (d < best) best = d, in_section = e;
    }
    if (best == kInf && t == t_clamped) return false;  // inside the section and the interval
    nearest = in_section + t_clamped * p.axis;
    distance = (c - nearest).norm();
    return distance > 0.0;
  }

  // A sphere against a link in closed form: the centre's nearest point on the hull lies on a
  // face whose plane the centre is outside of (in the face, or on one of its edges); inside
  // the hull it lies on the nearest face plane. Exact, and ~20x cheaper than GJK on 64 vertices.
  Proximity SpherePair(int link, const Eigen::Isometry3d& pose, int index) const {
    const auto i = static_cast<std::size_t>(index);
    return SpherePairAt(link, pose, pose.inverse() * centre[i], index, bounding_radius[i]);
  }
  // The same with the sphere's centre `c` already in the link frame.
  // `radius` [m]: the sphere's (or a bounding sphere's).
  Proximity SpherePairAt(int link, const Eigen::Isometry3d& pose, const Eigen::Vector3d& c,
                         int index, double radius) const {
    const Obstacle& o = obstacles[static_cast<std::size_t>(index)];
    const std::vector<Face>& faces = link_faces[static_cast<std::size_t>(link)];
    Proximity out;
    out.obstacle = index;
    out.id = o.id;
    const std::optional<Prism>& prism = link_prism[static_cast<std::size_t>(link)];
    if (prism) {
      Eigen::Vector3d nearest;
      double best = 0.0;
      if (PrismNearest(*prism, faces, c, nearest, best)) {
        const Eigen::Vector3d n = (c - nearest) / best;
        out.distance = best - radius;
        out.point_door = pose * nearest;
        out.point_obstacle = pose * (c - radius * n);
        return out;
      }
    }
    const std::vector<Eigen::Vector3d>& v = links[static_cast<std::size_t>(link)].vertices;
    double best = kInf, deepest = -kInf;
    Eigen::Vector3d nearest = c, deepest_point = c;
    for (const Face& f : faces) {
      const double s = f.normal.dot(c) - f.offset;
      if (s > deepest) deepest = s, deepest_point = c - s * f.normal;
      if (s <= 0.0) continue;
      const Eigen::Vector3d q = c - s * f.normal;
      bool inside = true;
      for (std::size_t i = 0; i < f.corners.size() && inside; ++i) {
        const Eigen::Vector3d& a = v[static_cast<std::size_t>(f.corners[i])];
        const Eigen::Vector3d& b =
            v[static_cast<std::size_t>(f.corners[(i + 1) % f.corners.size()])];
        inside = (b - a).cross(q - a).dot(f.normal) >= 0.0;
      }
      if (inside) {
        if (s < best) best = s, nearest = q;
        continue;
      }
      for (std::size_t i = 0; i < f.corners.size(); ++i) {
        const Eigen::Vector3d& a = v[static_cast<std::size_t>(f.corners[i])];
        const Eigen::Vector3d& b =
            v[static_cast<std::size_t>(f.corners[(i + 1) % f.corners.size()])];
        const Eigen::Vector3d ab = b - a;
        const double t = std::clamp((c - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
        const Eigen::Vector3d e = a + t * ab;
        const double d = (c - e).norm();
        if (d < best) best = d, nearest = e;
      }
    }
    if (deepest <= 0.0) {  // centre inside the hull: depth = radius + distance to the nearest face
      const Eigen::Vector3d n = (deepest_point - c).normalized();
      out.distance = deepest - radius;
      out.point_door = pose * deepest_point;
      out.point_obstacle = pose * (c - radius * n);
      return out;
    }
    const Eigen::Vector3d n = (c - nearest) / best;
    out.distance = best - radius;
    out.point_door = pose * nearest;
    out.point_obstacle = pose * (c - radius * n);
    return out;
  }

  // One pair, building the link's FCL object only when the narrow phase needs it.
  Proximity PairAt(int link, const Eigen::Isometry3d& pose, int index) const {
    if (obstacles[static_cast<std::size_t>(index)].shape == ObstacleShape::kSphere)
      return SpherePair(link, pose, index);
    return Pair(link, pose, index);
  }

  // FCL's narrow phase on the geometries and transforms: an FCL CollisionObject would recompute
  // the link's local box from its vertices on construction (and write to the shared geometry).
  Proximity Pair(int link, const Eigen::Isometry3d& pose, int index) const {
    const fcl::CollisionGeometryd* door = link_geometry[static_cast<std::size_t>(link)].get();
    const fcl::Transform3d door_pose = ToFcl(pose);
    const fcl::CollisionObjectd& o = *objects[static_cast<std::size_t>(index)];
    const fcl::CollisionGeometryd* obstacle = o.collisionGeometry().get();
    Proximity out;
    out.obstacle = index;
    out.id = obstacles[static_cast<std::size_t>(index)].id;
    fcl::DistanceRequestd request(true);  // nearest points
    // FCL 0.7's libccd GJK misjudges box distances off an axis (FCL issue 508: two unit boxes
    // 3 m apart come out 3.16 m apart; CollisionScene.BoxBoxDistanceAndNearestPoints caught
    // the same); its own GJK answers them exactly.
    request.gjk_solver_type = fcl::GST_INDEP;
    fcl::DistanceResultd result;
    fcl::distance(door, door_pose, obstacle, o.getTransform(), request, result);
    if (result.min_distance > 0.0) {
      out.distance = result.min_distance;
      out.point_door = result.nearest_points[0];
      out.point_obstacle = result.nearest_points[1];
      return out;
    }
    // Touching or penetrating: the depth and the contact from the collision query (EPA).
    fcl::CollisionRequestd crequest(1, true);
    fcl::CollisionResultd cresult;
    fcl::collide(door, door_pose, obstacle, o.getTransform(), crequest, cresult);
    if (cresult.numContacts() == 0) {
      out.distance = 0.0;
      out.point_door = out.point_obstacle = result.nearest_points[0];
      return out;
    }
    const fcl::Contactd& c = cresult.getContact(0);
    out.distance = -c.penetration_depth;
    // c.normal points from the door into the obstacle; the deepest points lie half a depth
    // either side of the contact position.
    out.point_door = c.pos + 0.5 * c.penetration_depth * c.normal;
    out.point_obstacle = c.pos - 0.5 * c.penetration_depth * c.normal;
    // FCL's collision query (libccd's MPR) measures the depth along the line of centres, which
    // can be far more than the least depth: a 2 cm slice of a post inside an 18 cm door comes
    // out 0.43 m deep instead of 0.16 m. The obstacle lies in its bounding sphere, so it is no
    // deeper than that sphere, R - sd(c) with sd the centre's signed distance to the hull (exact
    // in closed form). The lesser depth is kept; it is then also never deeper than the bound of
    // LowerBounds, so the broad phase may skip obstacles among penetrating ones too.
    const Proximity sphere =
        SpherePairAt(link, pose, pose.inverse() * centre[static_cast<std::size_t>(index)], index,
                     bounding_radius[static_cast<std::size_t>(index)]);
    if (sphere.distance > out.distance) {
      out.distance = sphere.distance;
      out.point_door = sphere.point_door;
      out.point_obstacle = sphere.point_obstacle;
    }
    return out;
  }

  // The per-obstacle lower bounds of CollisionScene::LowerBounds.
  void Bounds(int link, const Eigen::Isometry3d& pose, std::vector<double>& out) const {
    const Eigen::AlignedBox3d& box = link_box[static_cast<std::size_t>(link)];
    const Eigen::Vector3d half = 0.5 * box.sizes();
    // Obstacle centre -> link frame, relative to the box's centre: c = R^T (p - t) - m.
    const Eigen::Matrix3d rt = pose.linear().transpose();
    const Eigen::Vector3d shift = rt * pose.translation() + box.center();
    const std::size_t n = centre.size();
    out.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
      const Eigen::Vector3d q = (rt * centre[i] - shift).cwiseAbs() - half;
      // The box's signed distance: outside, the distance to it; inside, minus the depth.
      const double sd = q.cwiseMax(0.0).norm() + std::min(q.maxCoeff(), 0.0);
      const double bound = sd - bounding_radius[i];
      out[i] = bound - kExactSlack;
    }
  }

  // Where the link's hull lies about a sweep axis: its longest lever and its extent along the
  // axis. Turning about the axis keeps both, for every hull point.
  struct Reach {
    double lever = 0.0;                        // [m]
    double axial_lo = kInf, axial_hi = -kInf;  // [m] from sweep.point along sweep.axis
    // Per hull vertex at the start pose (car frame), the parts of Rodrigues' formula for its
    // turn by -s delta about the axis: x(delta) = fixed + cos(delta) radial + sin(delta) tangent.
    struct Turning {
      Eigen::Vector3d fixed, radial, tangent;
    };
    std::vector<Turning> vertices;
  };
  // `reach` is filled in place so its buffer is reused from query to query.
  void ReachOf(int link, const Eigen::Isometry3d& pose, const RevoluteSweep& sweep,
               Reach& reach) const {
    reach.lever = 0.0;
    reach.axial_lo = kInf;
    reach.axial_hi = -kInf;
    reach.vertices.clear();
    for (const Eigen::Vector3d& v : links[static_cast<std::size_t>(link)].vertices) {
      const Eigen::Vector3d r = pose * v - sweep.point;
      const double a = sweep.axis.dot(r);
      const Eigen::Vector3d radial = r - a * sweep.axis;
      reach.vertices.push_back(
          {sweep.point + a * sweep.axis, radial, -sweep.direction * sweep.axis.cross(r)});
      reach.lever = std::max(reach.lever, radial.norm());
      reach.axial_lo = std::min(reach.axial_lo, a);
      reach.axial_hi = std::max(reach.axial_hi, a);
    }
  }

  // [m] The largest lever about the axis of a link point that could come within `clearance` of
  // obstacle `index`, so that turning by delta brings the link at most lever * delta nearer to
  // it: such a point ends within clearance of the obstacle's bounding sphere (centre rho from
  // the axis, radius R), so its lever is at most rho + R + clearance; it starts no farther than
  // its arc, lever * delta, from where it ends. 0 when no turn brings them that close: the
  // sphere lies beyond the hull's axial extent or its longest lever (both kept by the turn).
  // kPlaneSlack keeps an obstacle at the very edge of either reachable.
  double ObstacleLever(const Reach& reach, const RevoluteSweep& sweep, int index,
                       double clearance) const {
    const Eigen::Vector3d r = obstacles[static_cast<std::size_t>(index)].position - sweep.point;
    const double a = sweep.axis.dot(r);
    const double rho = (r - a * sweep.axis).norm();
    const double R = bounding_radius[static_cast<std::size_t>(index)] + clearance + kPlaneSlack;
    if (a - R > reach.axial_hi || a + R < reach.axial_lo || rho - R > reach.lever) return 0.0;
    return std::min(reach.lever, rho + R);
  }

  // The first delta > 0 at which a hull vertex, turned by -s delta about the sweep axis, reaches
  // the plane n.x = k; +inf if none does. Per vertex n.x(delta) = c + a cos(delta) + b sin(delta)
  // (Rodrigues' formula), which meets k at delta = theta0 - acos((k - c) / rho) modulo 2 pi.
  // Only crossings before `limit` [rad] matter: a vertex whose sinusoid stays below k over
  // [0, limit] (checked at the ends and at its peak, without trigonometry) is skipped.
  static double FirstCrossing(const std::vector<Reach::Turning>& vertices, const Eigen::Vector3d& n,
                              double k, double limit) {
    const bool short_range = limit < M_PI;
    const double cos_l = std::cos(limit), sin_l = std::sin(limit);
    double first = kInf;
    for (const Reach::Turning& x : vertices) {
      const double a = n.dot(x.radial);
      const double b = n.dot(x.tangent);
      const double c = n.dot(x.fixed);
      const double need = k - c;
      if (c + a >= k) return 0.0;  // already on it
      const double rho2 = a * a + b * b;
      if (need > 0.0 && need * need > rho2) continue;  // never reaches the plane
      if (short_range) {
        const bool peak_inside = b >= 0.0 && a * sin_l - b * cos_l >= 0.0;
        if (!peak_inside && a * cos_l + b * sin_l < need) continue;  // not before `limit`
      }
      // delta = theta0 - acos(need / rho) with theta0 = atan2(b, a), as one atan2 of its cosine
      // and sine times rho^2.
      const double q = std::sqrt(std::max(0.0, rho2 - need * need));
      double delta = std::atan2(b * need - a * q, a * need + b * q);
      if (delta < 0) delta += 2 * M_PI;
      first = std::min(first, delta);
    }
    return first;
  }

  // [rad] A lower bound on the turn along `sweep` that brings obstacle `index` within
  // `clearance` of a prism link: the link lies between the planes lo <= axis . x <= hi (its
  // frame), so the obstacle's bounding sphere, grown by the clearance, must first reach that
  // slab. Seen from the link, the sphere's centre turns by +s delta about the sweep axis, so its
  // height over the slab is C + A cos(delta) + s B sin(delta) (Rodrigues' formula), and the
  // bound is the first delta where it enters [lo - R, hi + R]: 0 when it starts inside, +inf when
  // it never does. 0 for a link that is no prism. `frame` holds the sweep in the link frame.
  struct SweepInLink {
    Eigen::Matrix3d rt;     // car -> link rotation
    Eigen::Vector3d t;      // link origin, car frame
    Eigen::Vector3d axis;   // sweep axis, link frame
    Eigen::Vector3d point;  // a point of the sweep axis, link frame
  };
  static SweepInLink InLink(const Eigen::Isometry3d& pose, const RevoluteSweep& sweep) {
    const Eigen::Matrix3d rt = pose.linear().transpose();
    return {rt, pose.translation(), rt * sweep.axis, rt * (sweep.point - pose.translation())};
  }
  double SlabEntry(int link, const SweepInLink& frame, const RevoluteSweep& sweep, int index,
                   double clearance, double limit) const {
    const std::optional<Prism>& prism = link_prism[static_cast<std::size_t>(link)];
    if (!prism) return 0.0;
    const Eigen::Vector3d r =
        frame.rt * (centre[static_cast<std::size_t>(index)] - frame.t) - frame.point;
    const Eigen::Vector3d& u = frame.axis;
    const Eigen::Vector3d r_par = u.dot(r) * u;
    const double c = prism->axis.dot(frame.point + r_par);
    const double a = prism->axis.dot(r - r_par);
    const double b = sweep.direction * prism->axis.dot(u.cross(r));
    const double grown = bounding_radius[static_cast<std::size_t>(index)] + clearance + kPlaneSlack;
    const double lo = prism->lo - grown, hi = prism->hi + grown;
    const double h = c + a;  // at delta = 0
    if (h >= lo && h <= hi) return 0.0;
    // Rising to lo from below, or (mirrored) falling to hi from above.
    const double sign = h < lo ? 1.0 : -1.0;
    return FirstRise(sign * a, sign * b, sign * ((h < lo ? lo : hi) - c), limit);
  }
  // The first delta >= 0 at which a cos(delta) + b sin(delta), below `need` at 0, reaches it;
  // +inf if it never does. It equals rho cos(delta - theta0), rising through `need` at
  // delta = theta0 - acos(need / rho) modulo 2 pi.
  // Only a rise before `limit` [rad] matters: one that the ends and the peak of the sinusoid
  // over [0, limit] rule out (without trigonometry) gives +inf.
  static double FirstRise(double a, double b, double need, double limit) {
    if (need > 0.0 && need * need > a * a + b * b) return kInf;
    if (limit < M_PI) {
      const double cos_l = std::cos(limit), sin_l = std::sin(limit);
      const bool peak_inside = b >= 0.0 && a * sin_l - b * cos_l >= 0.0;
      if (!peak_inside && a * cos_l + b * sin_l < need) return kInf;
    }
    const double rho = std::hypot(a, b);
    double delta = std::fmod(std::atan2(b, a) - std::acos(std::max(-1.0, need / rho)), 2 * M_PI);
    if (delta < 0) delta += 2 * M_PI;
    return delta;
  }

  // `lever` [m]: ObstacleLever of the obstacle (0: out of reach, +inf for any angle).
  // Each step's separating plane (n, k) at the turned pose is turned back by delta onto the
  // start pose: turns about one axis commute, so the hull turned by delta + t meets the plane
  // exactly when the start hull turned by t meets the turned-back plane, and the hull's
  // vertices are turned once per query instead of once per step.
  // `bounding`: advance against the obstacle's bounding sphere (closed form) instead of the
  // obstacle; the door reaches the sphere no later than the obstacle inside it, so this bounds
  // the obstacle's stop from below at a fraction of the narrow phase's cost.
  double Advance(int link, const Eigen::Isometry3d& pose, const RevoluteSweep& sweep, int index,
                 double clearance, double limit, double lever, const Reach& reach,
                 bool bounding = false) const {
    if (lever <= 0.0) return kInf;
    double delta = 0.0;
    for (int step = 0; step < kMaxAdvancementSteps; ++step) {
      const Eigen::AngleAxisd turn_back(sweep.direction * delta, sweep.axis);
      const Eigen::Isometry3d at = Eigen::Translation3d(sweep.point) * turn_back.inverse() *
                                   Eigen::Translation3d(-sweep.point) * pose;
      const Proximity p = bounding ? SpherePair(link, at, index) : PairAt(link, at, index);
      if (p.distance <= clearance) return delta;
      // No hull point that could reach it travels farther than lever * angle: an obstacle
      // farther than the rest of the range allows is out of reach, without the exact
      // (trigonometric) step.
      if (p.distance - clearance > lever * (limit - delta)) return kInf;
      const Eigen::Vector3d n = (p.point_obstacle - p.point_door) / p.distance;
      const double k = n.dot(p.point_obstacle) - clearance - kPlaneSlack;
      const Eigen::Vector3d n0 = turn_back * n;
      const double k0 = k - n.dot(sweep.point) + n0.dot(sweep.point);
      const double turn = FirstCrossing(reach.vertices, n0, k0, limit - delta);
      if (delta + turn >= limit) return kInf;
      delta += turn;
      if (turn < kMinAdvancement) return delta;
    }
    return delta;  // every step so far was certified free
  }
};

CollisionScene::CollisionScene(std::vector<ConvexHull> links, double extra_inflation)
    : impl_(std::make_unique<Impl>()) {
  impl_->inflation = extra_inflation;
  for (const ConvexHull& h : links) {
    auto vertices = std::make_shared<const std::vector<Eigen::Vector3d>>(h.vertices);
    auto faces = std::make_shared<const std::vector<int>>(h.faces);
    auto convex = std::make_shared<fcl::Convexd>(vertices, h.face_count, faces);
    convex->computeLocalAABB();
    Eigen::AlignedBox3d box;
    for (const Eigen::Vector3d& v : h.vertices) box.extend(v);
    impl_->link_box.push_back(box);
    std::vector<Impl::Face> planes;
    for (std::size_t at = 0; at < h.faces.size();) {
      const int n = h.faces[at];
      Impl::Face f{Eigen::Vector3d::Zero(), 0.0, {}};
      for (int i = 0; i < n; ++i) f.corners.push_back(h.faces[at + 1 + i]);
      for (int i = 0; i < n; ++i)  // Newell's normal: robust for any planar polygon
        f.normal += h.vertices[f.corners[i]].cross(h.vertices[f.corners[(i + 1) % n]]);
      f.normal.normalize();
      f.offset = f.normal.dot(h.vertices[f.corners[0]]);
      planes.push_back(std::move(f));
      at += 1 + n;
    }
    impl_->link_prism.push_back(Impl::FindPrism(planes, h.vertices));
    impl_->link_faces.push_back(std::move(planes));
    impl_->link_geometry.push_back(std::move(convex));
  }
  impl_->links = std::move(links);
}

CollisionScene::~CollisionScene() = default;
CollisionScene::CollisionScene(CollisionScene&&) noexcept = default;
CollisionScene& CollisionScene::operator=(CollisionScene&&) noexcept = default;

int CollisionScene::link_count() const { return static_cast<int>(impl_->links.size()); }
const ConvexHull& CollisionScene::link(int index) const {
  return impl_->links[static_cast<std::size_t>(index)];
}
const std::vector<Obstacle>& CollisionScene::obstacles() const { return impl_->obstacles; }

void CollisionScene::SetObstacles(const std::vector<Obstacle>& obstacles) {
  Impl& s = *impl_;
  const bool refit = obstacles.size() == s.obstacles.size() && !obstacles.empty() &&
                     std::equal(obstacles.begin(), obstacles.end(), s.obstacles.begin(), SameShape);
  if (refit) {
    for (std::size_t i = 0; i < obstacles.size(); ++i) {
      const Eigen::Isometry3d pose =
          Eigen::Translation3d(obstacles[i].position) * obstacles[i].orientation.normalized();
      s.objects[i]->setTransform(ToFcl(pose));
      s.centre[i] = obstacles[i].position;
    }
    s.obstacles = obstacles;
    return;
  }
  s.objects.clear();
  s.centre.clear();
  s.bounding_radius.clear();
  s.obstacles = obstacles;
  for (const Obstacle& o : obstacles) {
    const Eigen::Isometry3d pose = Eigen::Translation3d(o.position) * o.orientation.normalized();
    s.objects.push_back(
        std::make_unique<fcl::CollisionObjectd>(ObstacleGeometry(o, s.inflation), ToFcl(pose)));
    s.centre.push_back(o.position);
    s.bounding_radius.push_back(BoundingRadius(o, s.inflation));
  }
}

Proximity CollisionScene::Between(int link, const Eigen::Isometry3d& pose, int obstacle) const {
  return impl_->PairAt(link, pose, obstacle);
}

void CollisionScene::LowerBounds(int link, const Eigen::Isometry3d& pose,
                                 std::vector<double>& bounds) const {
  impl_->Bounds(link, pose, bounds);
}

std::vector<Proximity> CollisionScene::Near(int link, const Eigen::Isometry3d& pose,
                                            double radius) const {
  std::vector<Proximity> found;
  thread_local std::vector<double> bounds;
  impl_->Bounds(link, pose, bounds);
  for (std::size_t i = 0; i < bounds.size(); ++i) {
    if (bounds[i] > radius) continue;
    const Proximity p = impl_->PairAt(link, pose, static_cast<int>(i));
    if (p.distance <= radius) found.push_back(p);
  }
  return found;
}

Proximity CollisionScene::Nearest(int link, const Eigen::Isometry3d& pose) const {
  Proximity best;
  best.distance = kInf;
  thread_local std::vector<double> bounds;
  impl_->Bounds(link, pose, bounds);
  if (bounds.empty()) return best;
  // The least bound first: usually the nearest, so its distance skips most of the others.
  const auto first =
      static_cast<std::size_t>(std::min_element(bounds.begin(), bounds.end()) - bounds.begin());
  best = impl_->PairAt(link, pose, static_cast<int>(first));
  for (std::size_t i = 0; i < bounds.size(); ++i) {
    if (i == first || !CouldBeNearer(bounds[i], static_cast<int>(i), best)) continue;
    const Proximity p = impl_->PairAt(link, pose, static_cast<int>(i));
    if (Nearer(p, best)) best = p;
  }
  return best;
}

double CollisionScene::FreeRotationTo(int link, const Eigen::Isometry3d& pose,
                                      const RevoluteSweep& sweep, int obstacle,
                                      double clearance) const {
  thread_local Impl::Reach reach;
  impl_->ReachOf(link, pose, sweep, reach);
  return impl_->Advance(link, pose, sweep, obstacle, clearance, sweep.max_angle,
                        impl_->ObstacleLever(reach, sweep, obstacle, clearance), reach);
}

double CollisionScene::FreeRotation(int link, const Eigen::Isometry3d& pose,
                                    const RevoluteSweep& sweep, double clearance) const {
  if (sweep.max_angle <= 0.0 || impl_->objects.empty()) return std::max(sweep.max_angle, 0.0);
  // No hull point moves faster than the longest lever about the axis, so an obstacle whose
  // bound lies more than clearance + lever * max_angle from the link cannot stop the door
  // within the range: the linear pass drops it. Each candidate then gets its own, smaller lever
  // (ObstacleLever) and from it a lower bound on the angle that reaches it; advancing in the
  // order of that bound finds a near stop early, and every candidate whose bound exceeds the
  // best angle so far is skipped without the narrow phase (the answer, the least stop over the
  // candidates, does not depend on the order).
  thread_local Impl::Reach reach;
  impl_->ReachOf(link, pose, sweep, reach);
  struct Candidate {
    double angle_bound;  // [rad]
    double bound;        // [m] lower bound on the distance
    double lever;        // [m] ObstacleLever
    int index;
    bool slab = false;      // angle_bound includes SlabEntry
    bool bounding = false;  // angle_bound is the stop at the bounding sphere
  };
  thread_local std::vector<Candidate> candidates;
  candidates.clear();
  thread_local std::vector<double> bounds;
  impl_->Bounds(link, pose, bounds);
  const double reachable = clearance + reach.lever * sweep.max_angle + 1e-9;
  const Impl::SweepInLink frame = Impl::InLink(pose, sweep);
  for (std::size_t i = 0; i < bounds.size(); ++i) {
    const double bound = bounds[i];
    if (bound > reachable) continue;
    const int index = static_cast<int>(i);
    const double own = impl_->ObstacleLever(reach, sweep, index, clearance);
    if (own <= 0.0 || bound > clearance + own * sweep.max_angle + 1e-9) continue;
    candidates.push_back({std::max(0.0, bound - clearance) / own, bound, own, index});
  }
  // A heap rather than a sort: the advancement usually stops after the first few candidates,
  // once the next bound exceeds the best stop (and then so do all after it).
  const auto later = [](const Candidate& a, const Candidate& b) {
    return a.angle_bound > b.angle_bound || (a.angle_bound == b.angle_bound && a.index > b.index);
  };
  std::make_heap(candidates.begin(), candidates.end(), later);
  double best = sweep.max_angle;
  auto end = candidates.end();
  while (end != candidates.begin() && best > 0.0) {
    std::pop_heap(candidates.begin(), end, later);
    Candidate& c = *(end - 1);
    if (c.angle_bound > best) break;
    // The slab's bound costs trigonometry, so it is taken only for candidates that come up, and
    // one it raises goes back into the heap: the advancement then follows the tighter bounds
    // (a post of many slices advances its widest slice first, and that skips the rest).
    if (!c.slab) {
      c.slab = true;
      const double slab = impl_->SlabEntry(link, frame, sweep, c.index, clearance, best);
      if (slab > c.angle_bound) {
        c.angle_bound = slab;
        std::push_heap(candidates.begin(), end, later);
        continue;
      }
    }
    if (!c.bounding &&
        impl_->obstacles[static_cast<std::size_t>(c.index)].shape != ObstacleShape::kSphere) {
      // A box or cylinder costs GJK per step; its bounding sphere's stop, in closed form, is a
      // tighter bound than the distance's (a post of thin slices: each slice's own sphere).
      c.bounding = true;
      const double sphere =
          impl_->Advance(link, pose, sweep, c.index, clearance, best, c.lever, reach, true);
      if (sphere > c.angle_bound) {
        if (sphere >= best) {  // its stop lies beyond the best so far
          --end;
          continue;
        }
        c.angle_bound = sphere;
        std::push_heap(candidates.begin(), end, later);
        continue;
      }
    }
    --end;
    best =
        std::min(best, impl_->Advance(link, pose, sweep, c.index, clearance, best, c.lever, reach));
  }
  return best;
}

bool Nearer(const Proximity& a, const Proximity& b) {
  return a.distance < b.distance || (a.distance == b.distance && a.obstacle < b.obstacle);
}

bool CouldBeNearer(double bound, int obstacle, const Proximity& than) {
  return bound < than.distance || (bound == than.distance && obstacle < than.obstacle);
}

}  // namespace activedoor::collision
