// Ground-truth distance between a swing door and the scenario's obstacles: the simulator's
// stand-in for the collision component (which will check the door hull against the obstacles
// the cameras see), and the gaps the plant's contact model integrates (door_contact.h). It
// samples the door's two skins — the outline and a grid inside it — and takes the signed
// distance of every sample to every obstacle primitive, so a pillar or a sphere touching the
// middle of the door panel is found as well as one at the edge.
#pragma once

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "activedoor/sim/door_contact.h"
#include "activedoor/sim/door_geometry.h"
#include "activedoor/sim/scenarios/scenario.h"
#include "activedoor/sim/swing_door_params.h"

namespace activedoor::sim {

struct Clearance {
  double distance = 0.0;  // [m] smallest door-obstacle distance, < 0: penetration
  int obstacle = -1;      // index into the obstacle list, -1: no obstacle
  Eigen::Vector3d door_point = Eigen::Vector3d::Zero();  // [m] car frame
};

// The gap to one obstacle, linearised about the angle it was measured at.
struct ObstacleGap {
  int obstacle = -1;  // index into the obstacle list
  ContactGap gap;
};

class SwingDoorClearance {
 public:
  // `spacing` [m]: distance between samples on the door skins.
  SwingDoorClearance(const DoorGeometry& geometry, const SwingDoorParams& door,
                     std::vector<Obstacle> obstacles, double spacing = 0.03);

  const std::vector<Obstacle>& obstacles() const { return obstacles_; }
  // [m] How far a door point can travel in a step of dt [s] at `velocity` [rad/s]: the longest
  // lever's arc, with kReachMargin for the acceleration within the step. An obstacle farther
  // than this cannot be touched in the step (the `reach` of GapsWithin).
  double StepReach(double velocity, double dt) const;
  static constexpr double kReachMargin = 0.005;  // [m] 5 m/s more edge speed over 1 ms
  // Whether any obstacle moves (then phi_obs changes over time and nothing is tabulated).
  bool has_moving_obstacles() const { return moving_; }
  // Obstacles moved to where they are at time t [s] (their velocity).
  void MoveObstacles(double t);
  // The closest obstacle at door angle phi; `only_compliant`: only obstacles with a stiffness
  // (body parts), `skip_compliant`: all others.
  Clearance At(double phi, bool only_compliant = false, bool skip_compliant = false) const;
  // The closest point of each obstacle at door angle phi, in obstacle order (inside the table:
  // the distance linear between its entries, as GapsWithin).
  std::vector<Clearance> Each(double phi) const;
  // The gaps of the obstacles closer than `reach` [m] at door angle phi, with their slope
  // dg/dphi: from the table's neighbouring entries (linear between them, so the contact's
  // potential is continuous in phi), else from a second sweep 1 mrad further.
  std::vector<ObstacleGap> GapsWithin(double phi, double reach) const;
  // The first angle in [from, to] (stepping by `step` [rad]) at which the door comes closer
  // than `margin` [m] to a rigid obstacle, or `to` if it never does (phi_obs).
  double FirstContact(double from, double to, double margin = 0.0, double step = 0.002) const;

  // Tabulates the clearance of each obstacle over [lo, hi] (hi > lo) every `step` (> 0) [rad]
  // for static obstacles, so the per-step queries of a run cost a lookup instead of a sweep over
  // every sample; At() and FirstContact() then answer from the table inside it (nearest entry),
  // GapsWithin() by linear interpolation. No effect with moving obstacles.
  void Tabulate(double lo, double hi, double step = 0.001);

 private:
  SwingDoorParams door_;
  std::vector<Obstacle> initial_;
  std::vector<Obstacle> obstacles_;
  std::vector<Eigen::Vector3d> samples_;  // door frame
  bool moving_ = false;
  double max_lever_ = 0.0;
  struct Table {
    double lo = 0.0;
    double step = 0.0;
    std::size_t angles = 0;
    std::vector<Clearance> each;  // [angle * obstacles + obstacle]
  };
  std::optional<Table> table_;

  // Index of the table entry at or below phi, if phi lies inside the table.
  std::optional<std::size_t> Entry(double phi) const;
  std::optional<std::size_t> NearestEntry(double phi) const;
  std::vector<Clearance> Sweep(double phi) const;
  Clearance Closest(const std::vector<Clearance>& each, bool only_compliant,
                    bool skip_compliant) const;
  Clearance ClosestAt(std::size_t entry, bool only_compliant, bool skip_compliant) const;
};

// Where the door's hull would pass into a box of the car body (geometry.body()) while it swings
// over [lo, hi] [rad], checked every `step`: the box's name and the first angle; nullopt when
// the body is clear of the swing, as it must be (the body is rigid).
struct BodyOverlap {
  std::string box;
  double angle = 0.0;  // [rad]
};
std::optional<BodyOverlap> FindBodyOverlap(const DoorGeometry& geometry,
                                           const SwingDoorParams& door, double lo, double hi,
                                           double step = 0.01);

// Signed distance of a point to an obstacle primitive [m], < 0 inside.
double SignedDistance(const Obstacle& obstacle, const Eigen::Vector3d& point);

}  // namespace activedoor::sim
