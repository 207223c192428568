// Haptic rendering of the danger levels of the staged collision avoidance (thesis 4.1.5.2)
// with a virtual repulsive force through the Jacobian (3.3.3.2, method 1). The collision check
// gives the nearest points of door and obstacle; the force acts at the door's nearest point
// along the unit normal n (from the obstacle towards the door) and reaches the joints as
//   tau = J^T F,   F = f n,   f >= 0                                              [N m]
// with J [m/rad] the point's linear velocity per unit joint rate (3 x N; N = 1 for the swing
// door, one column per joint of a two-link door). With v_n = -n . (J qdot) the point's
// approach speed and d the gap [m], the magnitude f adds up the zones (clearances c_d > c_s >
// c_w, outermost first):
//   damping zone  (d <= c_d):  f_dmp = b_z max(0, v_n)          one-sided: only against approach
//   spring zone   (d <= c_s):  f_spr = k_s (c_s - d)            grows with the depth into the zone
//   stiff wall    (d <= c_w):  f_wal = k_w (c_w - d) + b_w max(0, v_n)
// The zone the collision check reports (with its speed-dependent margin, Eq. 3.9) can only make
// it more: a reported zone switches its damping on even while d lies outside the clearance.
//
// No motion the user did not command. The damping terms act only while the point approaches
// and are proportional to that speed: they take energy and cannot move a door at rest. The
// conservative terms (spring and wall stiffness) store energy, so they are bounded (after
// the torque limit, f_k the most of them the drive can give):
//   - approaching faster than v_still: in full — they decelerate the door;
//   - slower than v_still: the larger of f_k (v_n / |g|) / v_still, a ramp over the approach
//     rate that keeps velocity noise from kicking a door at rest, and the user's push
//     towards the obstacle, min(f_k, max(0, -(tau_hand . g) / |g|^2)) with g = J^T n: the
//     wall holds a pushing hand and nothing more, so a released door is not pushed away
//     (in contact, d <= 0, the obstacle holds the door and the estimate would include its
//     reaction: the ramp only);
//   - moving away faster than v_still: nothing (the door leaves on its own momentum).
// The rendering can thus reverse a door only within the cycle in which it stops, by at most
// tau_lim dt / I, or up to v_still while the hand estimate lags a release; the profile's
// damping then brings it to rest within I v / d (the tolerance the tests derive).
//
// No obstacle data (ZONE_UNKNOWN, or a collision_state that is stale, missing or invalid): the
// nearest point is not known, so a joint damping -b_u qdot resists every motion (it moves
// nothing) while the door stop holds phi_obs at the door's angle (the caller's part).
// Every joint torque is limited to +-torque_limit, the limit of the commanded torque.
#pragma once

#include <Eigen/Core>
#include <limits>
#include <string>

namespace activedoor::impedance_control {

// The avoidance zones of collision_state (msg::AvoidanceZone), in the same order.
enum class AvoidanceZone { kNone, kDamping, kRepulsiveSpring, kStiffWall, kContact, kUnknown };

struct CollisionRenderingParams {
  bool enabled = true;
  double damping_clearance = 0.15;  // [m] c_d (perception.collision's damping_clearance)
  double spring_clearance = 0.08;   // [m] c_s
  double wall_clearance = 0.03;     // [m] c_w (= its free_clearance: phi_obs)
  double zone_damping = 150.0;      // [N s/m] b_z at the nearest point
  double spring_stiffness = 500.0;  // [N/m] k_s: 25 N at the wall's edge
  double wall_stiffness = 20000.0;  // [N/m] k_w: 20 N per mm into the wall
  double wall_damping = 600.0;      // [N s/m] b_w: with b_z 0.7 of critical for k_w on
                                    // the 14.4 kg m^2 door at 1 m
  double unknown_damping = 150.0;   // [N m s/rad] b_u without obstacle data
  double standstill_speed = 0.03;   // [rad/s] v_still: "at rest" below this joint speed
};

// Empty when usable, else the parameter, its value and the rule.
std::string CheckCollisionRenderingParams(const CollisionRenderingParams& p);

// The nearest obstacle as the law needs it, in one frame (the vehicle body frame).
struct ObstacleProximity {
  AvoidanceZone zone = AvoidanceZone::kNone;  // as reported (kUnknown: no obstacle data)
  double distance = std::numeric_limits<double>::infinity();  // [m] d now, < 0 penetrating
  Eigen::Vector3d normal = Eigen::Vector3d::UnitX();          // n, unit, obstacle -> door
  Eigen::Matrix3Xd jacobian = Eigen::Matrix3Xd::Zero(3, 1);   // J [m/rad], 3 x N
};

struct CollisionRenderingTorques {
  Eigen::VectorXd damping;       // [N m] from f_dmp and the wall's b_w share
  Eigen::VectorXd conservative;  // [N m] from f_spr + f_wal stiffness, after the bound
  double force = 0.0;            // [N] f along n, after the bound
  double approach_speed = 0.0;   // [m/s] v_n
  bool bounded = false;          // the conservative share was cut by the safety bound
  Eigen::VectorXd Total() const { return damping + conservative; }
};

// J [m/rad] of a point p on a body turning by +phi about the unit axis through `pivot`, where
// +phi turns by -phi about `axis` (the swing door opens clockwise about lower->upper hinge).
Eigen::Vector3d RevolutePointJacobian(const Eigen::Vector3d& pivot, const Eigen::Vector3d& axis,
                                      const Eigen::Vector3d& point, double sign = -1.0);

// tau = J^T F for a force F [N] at a point whose Jacobian is J (3 x N) [m/rad].
Eigen::VectorXd JointTorques(const Eigen::Matrix3Xd& jacobian, const Eigen::Vector3d& force);

class CollisionRendering {
 public:
  // `params` must pass CheckCollisionRenderingParams.
  explicit CollisionRendering(const CollisionRenderingParams& params) : params_(params) {}

  // joint_velocity qdot [rad/s] (N), hand_torque [N m] the user's torque estimate (N),
  // torque_limit [N m].
  CollisionRenderingTorques Torques(const ObstacleProximity& obstacle,
                                    const Eigen::VectorXd& joint_velocity,
                                    const Eigen::VectorXd& hand_torque, double torque_limit) const;
  // The swing door (N = 1): the sum of the joint torque.
  double Torque(const ObstacleProximity& obstacle, double velocity, double hand_torque,
                double torque_limit) const;

  const CollisionRenderingParams& params() const { return params_; }

 private:
  CollisionRenderingParams params_;
};

}  // namespace activedoor::impedance_control
