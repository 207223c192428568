// The scene a simulated camera sees, as analytic primitives in the car frame: the scenario's
// obstacles (boxes, also oriented, spheres, vertical cylinders), the car-body boxes and the
// door of the door geometry, and the ground plane. Rays are intersected exactly, so the depth
// of every pixel is known without error (the renderer's ground truth).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "activedoor/sim/door_geometry.h"
#include "activedoor/sim/door_pose.h"
#include "activedoor/sim/scenarios/scenario.h"

namespace activedoor::sim::camera {

// What a pixel shows. Obstacles carry their index in the scenario's list.
enum class SurfaceKind : std::uint8_t { kNone, kGround, kObstacle, kBody, kDoor };

struct SurfaceLabel {
  SurfaceKind kind = SurfaceKind::kNone;
  int index = -1;  // obstacle or body box index; -1 for ground, door and none
};

// Encodes a label into one int (for a CV_32S label image): -1 none, 0 ground, 1..999 obstacle
// index + 1, 1000 + i body box i, 2000 the door.
int EncodeLabel(const SurfaceLabel& label);
SurfaceLabel DecodeLabel(int code);

struct Hit {
  double t = 0.0;                                    // [m] along the (unit) ray
  Eigen::Vector3d point = Eigen::Vector3d::Zero();   // car frame
  Eigen::Vector3d normal = Eigen::Vector3d::Zero();  // unit, towards the ray origin
  Eigen::Vector3d local = Eigen::Vector3d::Zero();   // the point in the primitive's own frame
  SurfaceLabel label;
};

class RenderScene {
 public:
  // Ground: the plane through `ground_point` with `up` as its normal (car frame).
  RenderScene(const Eigen::Vector3d& ground_point, const Eigen::Vector3d& up);

  // The obstacles of `scenario` at time t [s] (moving ones displaced by velocity t), the body
  // boxes of `geometry` and, with `door` given, the door as the box bounding its hull. The
  // ground plane lies `ground_z` [m] below the car origin at the door (x = 1.4 m) and follows
  // the car's inclination.
  static RenderScene FromScenario(const Scenario& scenario, const DoorGeometry* geometry,
                                  const std::optional<DoorPose>& door, double t = 0.0,
                                  double ground_z = kDefaultGroundZ);
  static constexpr double kDefaultGroundZ = -0.35;  // [m] obstacle bases of sim/scenarios

  void AddBox(const Eigen::Vector3d& center, const Eigen::Vector3d& half_extents,
              const Eigen::Matrix3d& rotation, SurfaceLabel label);
  void AddSphere(const Eigen::Vector3d& center, double radius, SurfaceLabel label);
  // A vertical (car z) cylinder standing on `base`.
  void AddCylinder(const Eigen::Vector3d& base, double radius, double height, SurfaceLabel label);
  void AddObstacle(const Obstacle& obstacle, int index, double t = 0.0);
  void set_ground_enabled(bool enabled) { ground_enabled_ = enabled; }

  // The nearest surface hit by the ray origin + t dir (dir unit), t > 0.
  std::optional<Hit> Cast(const Eigen::Vector3d& origin, const Eigen::Vector3d& dir) const;

  const Eigen::Vector3d& up() const { return up_; }
  double ground_offset() const { return ground_offset_; }  // up . p on the ground

 private:
  enum class Kind { kBox, kSphere, kCylinder };
  struct Primitive {
    Kind kind;
    Eigen::Vector3d center;        // box/sphere centre, cylinder base
    Eigen::Vector3d half_extents;  // box; sphere/cylinder: (radius, radius, height)
    Eigen::Matrix3d rotation;      // box axes (identity for the others)
    SurfaceLabel label;
  };
  static bool Intersect(const Primitive& p, const Eigen::Vector3d& origin,
                        const Eigen::Vector3d& dir, double t_max, Hit& hit);

  Eigen::Vector3d up_;
  double ground_offset_;
  bool ground_enabled_ = true;
  std::vector<Primitive> primitives_;
};

}  // namespace activedoor::sim::camera
