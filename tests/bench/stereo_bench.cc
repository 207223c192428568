// Stereo obstacle detection, image pair -> obstacle primitives at VGA (issue 14): median, p99
// and max per stage (rectify, disparity, reprojection, clustering) and of the whole path, for
// StereoSGBM and StereoBM with 64 and 128 disparities, at full and half resolution and with
// OpenCV on one or two threads; the bad-pixel rate of each on the same images. The pairs are
// the App. D.2.1 scenes from the mirror camera, rendered once before timing. Rectify always
// remaps (force_rectify), as a real camera's pair would need. "CPU" is the process's CPU time
// for the whole path (all threads summed): on a loaded machine it shows the work apart from
// the waiting. Prints figures, asserts nothing.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <opencv2/core/utility.hpp>
#include <string>
#include <vector>

#include "stereo_truth.h"

namespace {

using activedoor::stereo_obstacles::Matcher;
using activedoor::stereo_obstacles::StereoObstacleDetector;
using activedoor::stereo_obstacles::StereoParams;
using Clock = std::chrono::steady_clock;

struct Stats {
  double median, p99, max;
};

Stats Summarise(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const auto at = [&](double q) {
    return v[std::min(v.size() - 1, static_cast<std::size_t>(q * static_cast<double>(v.size())))];
  };
  return {at(0.5), at(0.99), v.back()};
}

double Ms(Clock::time_point a, Clock::time_point b) {
  return std::chrono::duration<double, std::milli>(b - a).count();
}

struct Config {
  const char* name;
  Matcher matcher;
  const char* mode;
  int disparities;
  int block;
  int downscale;
  int threads;
};

}  // namespace

int main(int argc, char** argv) {
  int frames = 60;
  for (int i = 1; i + 1 < argc; ++i)
    if (std::strcmp(argv[i], "--frames") == 0) frames = std::atoi(argv[i + 1]);
  using activedoor::stereo_test::SceneCase;
  std::vector<activedoor::stereo_test::RenderedScene> scenes;
  for (const char* s : {"d2_1_wall.yaml", "d2_2_pillar.yaml", "d2_3_bunch_of_flowers.yaml",
                        "d2_4_parking_lot.yaml"})
    scenes.push_back(activedoor::stereo_test::Render(SceneCase{s, "mirror_stereo.yaml", 0.0}));
  const Config configs[] = {
      {"SGBM 3way", Matcher::kSgbm, "3way", 64, 5, 1, 2},
      {"SGBM 3way", Matcher::kSgbm, "3way", 128, 5, 1, 2},
      {"SGBM 3way 1 thread", Matcher::kSgbm, "3way", 64, 5, 1, 1},
      {"SGBM hh4", Matcher::kSgbm, "hh4", 64, 5, 1, 2},
      {"SGBM 3way half-res", Matcher::kSgbm, "3way", 64, 5, 2, 2},
      {"SGBM 3way half-res", Matcher::kSgbm, "3way", 128, 5, 2, 2},
      {"BM 9x9", Matcher::kBm, "3way", 64, 9, 1, 2},
      {"BM 9x9", Matcher::kBm, "3way", 128, 9, 1, 2},
      {"BM 9x9 1 thread", Matcher::kBm, "3way", 64, 9, 1, 1},
      {"BM 9x9 half-res", Matcher::kBm, "3way", 64, 9, 2, 2},
  };
  std::printf("stereo_bench: VGA pairs of 4 scenes, %d frames per configuration, %d CPUs\n", frames,
              cv::getNumberOfCPUs());
  std::printf(
      "| configuration | disp | threads | rectify med/p99 | disparity med/p99/max | "
      "reproject med/p99 | cluster med/p99 | total med/p99/max [ms] | CPU med [ms] | bad px | "
      "density |"
      " primitives |\n");
  for (const Config& c : configs) {
    cv::setNumThreads(c.threads);
    StereoParams p;
    p.matcher = c.matcher;
    p.sgbm_mode = c.mode;
    p.num_disparities = c.disparities;
    p.block_size = c.block;
    p.downscale = c.downscale;
    p.force_rectify = true;
    std::vector<double> rectify, disparity, reproject, cluster, total, cpu;
    double bad = 0.0;
    double density = 0.0;
    std::size_t primitives = 0;
    for (int f = 0; f < frames; ++f) {
      const auto& s = scenes[static_cast<std::size_t>(f) % scenes.size()];
      auto det = StereoObstacleDetector::Create(s.calibration, p, s.own);
      if (!det) {
        std::printf("%s\n", det.message().c_str());
        return 1;
      }
      const std::clock_t c0 = std::clock();
      const auto t0 = Clock::now();
      cv::Mat l, r;
      det->Rectify(s.frame.left, s.frame.right, l, r);
      const auto t1 = Clock::now();
      const cv::Mat d = det->Disparity(l, r);
      const auto t2 = Clock::now();
      const auto cloud = det->Points(d, s.door_angle, s.ground);
      const auto t3 = Clock::now();
      const auto boxes = det->Obstacles(cloud);
      const auto t4 = Clock::now();
      cpu.push_back(1000.0 * static_cast<double>(std::clock() - c0) / CLOCKS_PER_SEC);
      rectify.push_back(Ms(t0, t1));
      disparity.push_back(Ms(t1, t2));
      reproject.push_back(Ms(t2, t3));
      cluster.push_back(Ms(t3, t4));
      total.push_back(Ms(t0, t4));
      if (f < static_cast<int>(scenes.size())) {
        const auto score = activedoor::stereo_test::ScoreDisparity(d, s.frame.disparity);
        bad += score.bad_rate / static_cast<double>(scenes.size());
        density += score.density / static_cast<double>(scenes.size());
        primitives += boxes.size();
      }
    }
    const Stats a = Summarise(rectify), b = Summarise(disparity), e = Summarise(reproject),
                g = Summarise(cluster), t = Summarise(total), u = Summarise(cpu);
    std::printf(
        "| %s | %d | %d | %.1f / %.1f | %.1f / %.1f / %.1f | %.1f / %.1f | %.1f / %.1f |"
        " %.1f / %.1f / %.1f | %.1f | %.2f %% | %.1f %% | %zu |\n",
        c.name, c.disparities, c.threads, a.median, a.p99, b.median, b.p99, b.max, e.median, e.p99,
        g.median, g.p99, t.median, t.p99, t.max, u.median, 100.0 * bad, 100.0 * density,
        primitives / scenes.size());
  }
  return 0;
}
