// Ground-truth distance between a swing door and the scenario's obstacles: the simulator's
// stand-in for the collision component (which will check the door hull against the obstacles
// the cameras see). It samples the door's two skins — the outline and a grid inside it — and
// takes the signed distance of every sample to every obstacle primitive, so a pillar or a
// sphere touching the middle of the door panel is found as well as one at the edge.
#pragma once

#include <Eigen/Core>
#include <optional>
#include <vector>

#include "activedoor/sim/door_geometry.h"
#include "activedoor/sim/scenarios/scenario.h"
#include "activedoor/sim/swing_door_params.h"

namespace activedoor::sim {

struct Clearance {
  double distance = 0.0;  // [m] smallest door-obstacle distance, < 0: penetration
  int obstacle = -1;      // index into the obstacle list, -1: no obstacle
  double lever = 0.0;     // [m] distance of the closest door point from the hinge axis
  Eigen::Vector3d door_point = Eigen::Vector3d::Zero();  // [m] car frame
};

class SwingDoorClearance {
 public:
  // `spacing` [m]: distance between samples on the door skins.
  SwingDoorClearance(const DoorGeometry& geometry, const SwingDoorParams& door,
                     std::vector<Obstacle> obstacles, double spacing = 0.03);

  // Whether any obstacle moves (then phi_obs changes over time and nothing is tabulated).
  bool has_moving_obstacles() const { return moving_; }
  // Obstacles moved to where they are at time t [s] (their velocity).
  void MoveObstacles(double t);
  // The closest obstacle at door angle phi; `only_compliant`: only obstacles with a stiffness
  // (body parts), `skip_compliant`: all others.
  Clearance At(double phi, bool only_compliant = false, bool skip_compliant = false) const;
  // The first angle in [from, to] (stepping by `step` [rad]) at which the door comes closer
  // than `margin` [m] to a rigid obstacle, or `to` if it never does (phi_obs).
  double FirstContact(double from, double to, double margin = 0.0, double step = 0.002) const;

  // Tabulates At() over [lo, hi] every `step` [rad] for static obstacles, so the per-step
  // queries of a real-time run cost a lookup instead of a sweep over every sample; At() and
  // FirstContact() then answer from the table inside it (nearest entry). No effect with moving
  // obstacles.
  void Tabulate(double lo, double hi, double step = 0.001);

 private:
  SwingDoorParams door_;
  std::vector<Obstacle> initial_;
  std::vector<Obstacle> obstacles_;
  std::vector<Eigen::Vector3d> samples_;  // door frame
  bool moving_ = false;
  struct Table {
    double lo = 0.0;
    double step = 0.0;
    std::vector<Clearance> rigid, compliant, all;
  };
  std::optional<Table> table_;

  Clearance Sweep(double phi, bool only_compliant, bool skip_compliant) const;
};

// Signed distance of a point to an obstacle primitive [m], < 0 inside.
double SignedDistance(const Obstacle& obstacle, const Eigen::Vector3d& point);

}  // namespace activedoor::sim
