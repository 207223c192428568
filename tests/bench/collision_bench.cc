// Cost of the collision checks of one control cycle (thesis 3.3.1's benchmark scene): a door
// hull of 64 vertices, the ten body boxes of door_geometry_bmw6.yaml, and a lamppost (stacked
// cylinders) plus an irregular bush (spheres) in the door's swing. Scenes are placed at random
// (seed 1) and each is queried at random door angles and speeds, as the obstacle set changes
// slowly and the door every cycle. Per query: min / median / p99 / p99.9 / max, for 100..1000
// primitives and 1..2 threads; then the same questions by naive loops over every
// door-obstacle pair in the same run, and the ratios naive / pruned: the nearest obstacle by
// FCL's narrow phase alone (fcl::distance per pair, the baseline the targets name) and by the
// library's own pair function (CollisionScene::Between, with closed forms FCL lacks); phi_obs by
// the library's advancement per obstacle (FreeRotationTo); the full check (nearest, danger
// level, phi_obs) by both naive loops together. Prints figures, asserts nothing.
#include <fcl/narrowphase/distance.h>
#include <time.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <functional>
#include <random>
#include <string>
#include <thread>
#include <vector>

#include "activedoor/collision/swing_door_collision.h"
#include "activedoor/sim/swing_door_params.h"

namespace {

using namespace activedoor::collision;

struct Figures {
  double min_us, median_us, p99_us, p999_us, max_us, mean_us;
};

Figures Summarize(std::vector<double> us) {
  std::sort(us.begin(), us.end());
  double sum = 0.0;
  for (double v : us) sum += v;
  const auto at = [&](double q) {
    return us[static_cast<std::size_t>(q * static_cast<double>(us.size() - 1))];
  };
  return {us.front(), at(0.5),   at(0.99),
          at(0.999),  us.back(), sum / static_cast<double>(us.size())};
}

void Print(const std::string& name, const char* clock, int samples, const Figures& f) {
  std::printf("%-38s %-4s n %5d  min %7.1f  median %7.1f  p99 %7.1f  p99.9 %7.1f  max %8.1f us\n",
              name.c_str(), clock, samples, f.min_us, f.median_us, f.p99_us, f.p999_us, f.max_us);
}

// A 32-point rounded outline (a superellipse of the shipped door's extent: 1.36 m long behind
// the hinge, 1.26 m high) on the two skins of door_geometry_bmw6.yaml: 64 vertices.
ConvexHull Hull64() {
  std::vector<Eigen::Vector3d> p;
  for (double y : {-0.03, 0.15})
    for (int i = 0; i < 32; ++i) {
      const double t = 2 * M_PI * i / 32;
      const double c = std::cos(t), s = std::sin(t);
      const double x = 0.65 + 0.71 * std::copysign(std::sqrt(std::abs(c)), c);
      const double z = 0.29 + 0.63 * std::copysign(std::sqrt(std::abs(s)), s);
      p.emplace_back(x, y, z);
    }
  return ExtrudedHull(p).value();
}

// A lamppost of stacked cylinders and a bush of spheres in the swing of the door, `count`
// primitives in all (a tenth of them the post).
std::vector<Obstacle> Scene(std::mt19937& rng, const Eigen::Vector3d& hinge, int count) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  auto place = [&](double r_lo, double r_hi) {
    const double r = r_lo + (r_hi - r_lo) * u(rng), bearing = 0.1 + 1.1 * u(rng);
    return Eigen::Vector3d(hinge.x() + r * std::cos(bearing), hinge.y() - r * std::sin(bearing),
                           0.0);
  };
  std::vector<Obstacle> out;
  const int post = std::max(1, count / 10);
  const Eigen::Vector3d base = place(0.8, 1.8);
  for (int i = 0; i < post; ++i) {
    Obstacle o;
    o.id = static_cast<std::uint32_t>(out.size());
    o.shape = ObstacleShape::kCylinder;
    o.position = base + Eigen::Vector3d(0, 0, -0.4 + 2.0 * (i + 0.5) / post);
    o.size = {0.06 + 0.02 * u(rng), 0, 2.0 / post};
    out.push_back(o);
  }
  const Eigen::Vector3d bush = place(0.6, 1.6) + Eigen::Vector3d(0, 0, -0.2);
  std::normal_distribution<double> spread(0.0, 0.18);
  while (static_cast<int>(out.size()) < count) {
    Obstacle o;
    o.id = static_cast<std::uint32_t>(out.size());
    o.shape = ObstacleShape::kSphere;
    o.position = bush + Eigen::Vector3d(spread(rng), spread(rng), 0.6 * std::abs(spread(rng)));
    o.size = {0.03 + 0.05 * u(rng), 0, 0};
    out.push_back(o);
  }
  return out;
}

struct Query {
  SwingDoorState state;
};

std::vector<Query> Poses(std::mt19937& rng, int n) {
  std::uniform_real_distribution<double> angle(0.0, 1.2), speed(-1.5, 1.5);
  std::vector<Query> q;
  for (int i = 0; i < n; ++i) q.push_back({{angle(rng), speed(rng), 0}});
  return q;
}

// The naive answers to the same questions: every pair, no bounds.
struct Naive {
  static double Nearest(const SwingDoorCollision& c, const SwingDoorState& s) {
    const Eigen::Isometry3d pose = c.DoorPose(s.angle);
    double best = 1e9;
    const int n = static_cast<int>(c.scene().obstacles().size());
    for (int i = 0; i < n; ++i) best = std::min(best, c.scene().Between(0, pose, i).distance);
    return best;
  }
  static double PhiObs(const SwingDoorCollision& c, const SwingDoorState& s) {
    const auto& p = c.params();
    const int dir = s.velocity < 0 ? -1 : 1;
    const double range = std::max(0.0, dir > 0 ? p.open_angle - s.angle : s.angle - p.closed_angle);
    const RevoluteSweep sweep{p.hinge_lower, (p.hinge_upper - p.hinge_lower).normalized(), dir,
                              range};
    double best = range;
    const int n = static_cast<int>(c.scene().obstacles().size());
    for (int i = 0; i < n; ++i)
      best = std::min(best, c.scene().FreeRotationTo(0, c.DoorPose(s.angle), sweep, i));
    return s.angle + dir * best;
  }
};

// The baseline of the distance query: the door hull against every obstacle by FCL's narrow
// phase (GJK, FCL's own solver as the library uses for boxes), with nearest points, on FCL
// objects built once per obstacle set.
class FclNaive {
 public:
  explicit FclNaive(const ConvexHull& hull)
      : door_(std::make_shared<fcl::Convexd>(
            std::make_shared<const std::vector<Eigen::Vector3d>>(hull.vertices), hull.face_count,
            std::make_shared<const std::vector<int>>(hull.faces))) {
    door_->computeLocalAABB();
  }
  void SetObstacles(const std::vector<Obstacle>& obstacles) {
    objects_.clear();
    for (const Obstacle& o : obstacles) {
      std::shared_ptr<fcl::CollisionGeometryd> g;
      if (o.shape == ObstacleShape::kBox) g = std::make_shared<fcl::Boxd>(o.size);
      if (o.shape == ObstacleShape::kSphere) g = std::make_shared<fcl::Sphered>(o.size.x());
      if (o.shape == ObstacleShape::kCylinder)
        g = std::make_shared<fcl::Cylinderd>(o.size.x(), o.size.z());
      fcl::Transform3d t = fcl::Transform3d::Identity();
      t.linear() = o.orientation.normalized().toRotationMatrix();
      t.translation() = o.position;
      objects_.push_back(std::make_unique<fcl::CollisionObjectd>(g, t));
    }
  }
  double Distances(const Eigen::Isometry3d& pose) const {
    fcl::Transform3d t = fcl::Transform3d::Identity();
    t.linear() = pose.linear();
    t.translation() = pose.translation();
    const fcl::CollisionObjectd door(door_, t);
    fcl::DistanceRequestd request(true);
    request.gjk_solver_type = fcl::GST_INDEP;
    double best = 1e9;
    for (const auto& o : objects_) {
      fcl::DistanceResultd result;
      fcl::distance(&door, o.get(), request, result);
      best = std::min(best, result.min_distance);
    }
    return best;
  }

 private:
  std::shared_ptr<fcl::Convexd> door_;
  std::vector<std::unique_ptr<fcl::CollisionObjectd>> objects_;
};

// [us] CPU time of this thread: on a shared machine the wall clock also counts the time the
// thread waited for a core, which says nothing about the algorithm.
double ThreadCpuUs() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) * 1e6 + static_cast<double>(t.tv_nsec) * 1e-3;
}

struct Samples {
  std::vector<double> wall_us, cpu_us;
};

// Times `fn` over `scenes` random scenes of `count` primitives, `per_scene` poses each.
Samples Run(const std::vector<SwingDoorCollision*>& checkers, int count, int scenes, int per_scene,
            const std::function<void(const SwingDoorState&)>& fn, FclNaive* fcl_naive = nullptr) {
  std::mt19937 rng(1);
  Samples us;
  for (int k = 0; k < scenes; ++k) {
    const auto obstacles = Scene(rng, checkers[0]->params().hinge_lower, count);
    if (fcl_naive != nullptr) fcl_naive->SetObstacles(obstacles);
    if (checkers.size() == 1) {
      checkers[0]->SetObstacles(obstacles);
    } else {  // split over the checkers, one per thread
      for (std::size_t t = 0; t < checkers.size(); ++t) {
        std::vector<Obstacle> part;
        for (std::size_t i = t; i < obstacles.size(); i += checkers.size())
          part.push_back(obstacles[i]);
        checkers[t]->SetObstacles(part);
      }
    }
    for (const Query& q : Poses(rng, per_scene)) {
      const double c0 = ThreadCpuUs();
      const auto t0 = std::chrono::steady_clock::now();
      fn(q.state);
      const auto t1 = std::chrono::steady_clock::now();
      us.cpu_us.push_back(ThreadCpuUs() - c0);
      us.wall_us.push_back(std::chrono::duration<double, std::micro>(t1 - t0).count());
    }
  }
  return us;
}

// The reports of checkers that hold parts of one obstacle set, as one (thesis Alg. 1: the worst
// collision state of the parts). Obstacle indices are the parts' own; ids are global.
SwingDoorCollisionReport Merge(const SwingDoorCollisionReport& a,
                               const SwingDoorCollisionReport& b) {
  SwingDoorCollisionReport out = a;
  const auto nearer = [](const Proximity& x, const Proximity& y) {
    return x.distance < y.distance || (x.distance == y.distance && x.id < y.id);
  };
  if (nearer(b.nearest, a.nearest)) out.nearest = b.nearest;
  if (b.level > a.level || (b.level == a.level && b.level != DangerLevel::kNone &&
                            nearer(b.worst.proximity, a.worst.proximity)))
    out.worst = b.worst, out.level = b.level;
  if (a.direction * (b.phi_obs - a.phi_obs) < 0.0) {
    out.phi_obs = b.phi_obs;
    out.time_to_collision = b.time_to_collision;
  }
  return out;
}

// A worker thread that runs one Check() on its own checker whenever asked; it spins, as a
// control cycle cannot afford a futex wake-up.
class Worker {
 public:
  explicit Worker(const SwingDoorCollision& c) : checker_(c), thread_([this] { Loop(); }) {}
  ~Worker() {
    stop_ = true;
    thread_.join();
  }
  void Start(const SwingDoorState& s) {
    state_ = s;
    go_.store(true, std::memory_order_release);
  }
  const SwingDoorCollisionReport& Wait() {
    while (go_.load(std::memory_order_acquire)) {
    }
    return report_;
  }

 private:
  void Loop() {
    while (!stop_) {
      if (!go_.load(std::memory_order_acquire)) continue;
      report_ = checker_.Check(state_);
      go_.store(false, std::memory_order_release);
    }
  }
  const SwingDoorCollision& checker_;
  SwingDoorState state_;
  SwingDoorCollisionReport report_;
  std::atomic<bool> go_{false};
  std::atomic<bool> stop_{false};
  std::thread thread_;
};

void Ratio(const char* what, const Figures& naive, const Figures& fast) {
  std::printf("  %-52s median %6.1fx   p99.9 %6.1fx   max %6.1fx\n", what,
              naive.median_us / fast.median_us, naive.p999_us / fast.p999_us,
              naive.max_us / fast.max_us);
}

}  // namespace

int main(int argc, char** argv) {
  int poses = 10000;
  std::string dir = ACTIVEDOOR_SIM_PARAMS_DIR;
  std::vector<int> counts{100, 200, 500, 1000};
  for (int i = 1; i + 1 < argc; i += 2) {
    if (std::strcmp(argv[i], "--poses") == 0) poses = std::max(1000, std::atoi(argv[i + 1]));
    if (std::strcmp(argv[i], "--params") == 0) dir = argv[i + 1];
    if (std::strcmp(argv[i], "--primitives") == 0) counts = {std::max(1, std::atoi(argv[i + 1]))};
  }
  auto door = activedoor::sim::LoadSwingDoorParams(dir + "/swing_door_bmw3_like.yaml");
  auto geometry = LoadDoorCollisionGeometry(dir + "/door_geometry_bmw6.yaml");
  if (!door || !geometry) {
    std::fprintf(stderr, "%s\n", !door ? door.message().c_str() : geometry.message().c_str());
    return 1;
  }
  geometry->hull = Hull64();
  SwingDoorCollisionParams params;
  params.hinge_lower = door->hinge_lower;
  params.hinge_upper = door->hinge_upper;
  params.closed_angle = 0.0;
  params.open_angle = 1.2;
  auto make = [&] { return std::move(SwingDoorCollision::Create(*geometry, params).value()); };
  SwingDoorCollision a = make(), b = make();

  const int scenes = 100, per_scene = poses / scenes;
  std::printf(
      "collision checks per cycle: door hull %zu vertices, %zu body boxes, %d scenes x %d "
      "door poses (naive loops: a tenth); cpu = this thread's CPU time [us], wall = steady "
      "clock [us] (includes waiting for a core on a shared machine)\n",
      geometry->hull.vertices.size(), geometry->body.size(), scenes, per_scene);
  volatile double sink = 0.0;
  const auto& p = a.params();
  const Eigen::Vector3d axis = (p.hinge_upper - p.hinge_lower).normalized();
  auto measure = [&](const std::string& name, int count, int per, bool wall_only,
                     const std::vector<SwingDoorCollision*>& checkers,
                     const std::function<void(const SwingDoorState&)>& fn,
                     FclNaive* fcl_naive = nullptr) {
    Samples s = Run(checkers, count, scenes, per, fn, fcl_naive);
    const int n = static_cast<int>(s.wall_us.size());
    const Figures cpu = Summarize(s.cpu_us), wall = Summarize(s.wall_us);
    if (!wall_only) Print(name, "cpu", n, cpu);
    Print(name, "wall", n, wall);
    return std::make_pair(cpu, wall);
  };
  auto phi_sweep = [&](const SwingDoorState& s) {
    const int d = s.velocity < 0 ? -1 : 1;
    return RevoluteSweep{p.hinge_lower, axis, d, d > 0 ? p.open_angle - s.angle : s.angle};
  };
  for (int count : counts) {
    std::printf("-- %d primitives\n", count);
    const auto nearest = measure("nearest obstacle (bounds + narrow)", count, per_scene, false,
                                 {&a}, [&](const SwingDoorState& s) {
                                   sink = sink + a.scene().Nearest(0, a.DoorPose(s.angle)).distance;
                                 });
    const auto phi =
        measure("phi_obs (bounds + advancement)", count, per_scene, false, {&a},
                [&](const SwingDoorState& s) {
                  sink = sink + a.scene().FreeRotation(0, a.DoorPose(s.angle), phi_sweep(s));
                });
    const auto full = measure("full Check(), 1 thread", count, per_scene, false, {&a},
                              [&](const SwingDoorState& s) { sink = sink + a.Check(s).phi_obs; });
    std::pair<Figures, Figures> two;
    {
      Worker worker(b);
      two = measure("full Check(), 2 threads (half each)", count, per_scene, false, {&a, &b},
                    [&](const SwingDoorState& s) {
                      worker.Start(s);
                      const auto mine = a.Check(s);
                      sink = sink + Merge(mine, worker.Wait()).phi_obs;
                    });
    }
    // The naive loops are slow: a tenth of the poses.
    const int naive_per = std::max(10, per_scene / 10);
    FclNaive fcl_naive(geometry->hull);
    const auto nf = measure(
        "naive: FCL distance to every obstacle", count, naive_per, false, {&a},
        [&](const SwingDoorState& s) { sink = sink + fcl_naive.Distances(a.DoorPose(s.angle)); },
        &fcl_naive);
    const auto nd = measure("naive: Between() to every obstacle", count, naive_per, false, {&a},
                            [&](const SwingDoorState& s) { sink = sink + Naive::Nearest(a, s); });
    const auto np = measure("naive: phi_obs against every obstacle", count, naive_per, false, {&a},
                            [&](const SwingDoorState& s) { sink = sink + Naive::PhiObs(a, s); });
    const auto nc = measure(
        "naive: full (FCL dist. + phi_obs loop)", count, naive_per, false, {&a},
        [&](const SwingDoorState& s) {
          sink = sink + fcl_naive.Distances(a.DoorPose(s.angle)) + Naive::PhiObs(a, s);
        },
        &fcl_naive);
    std::printf("  ratios naive / pruned (cpu):\n");
    Ratio("nearest vs FCL distance to every obstacle", nf.first, nearest.first);
    Ratio("nearest vs Between() to every obstacle", nd.first, nearest.first);
    Ratio("phi_obs vs advancement against every obstacle", np.first, phi.first);
    Ratio("full Check() vs naive full, 1 thread", nc.first, full.first);
    std::printf("  2 threads vs 1 (wall): median %.2fx, p99.9 %.2fx faster\n",
                full.second.median_us / two.second.median_us,
                full.second.p999_us / two.second.p999_us);
  }
  return 0;
}
