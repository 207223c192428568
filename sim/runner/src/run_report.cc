#include "activedoor/sim/runner/run_report.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <sstream>

namespace activedoor::sim {
namespace {

struct Series {
  std::string label;
  std::function<double(const TraceSample&)> value;
  cv::Scalar color;  // BGR
};

std::string Number(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.3g", v);
  return b;
}

// A line plot of some trace columns over time, with axes, ticks and a legend.
bool Plot(const std::string& path, const std::string& title, const std::string& unit,
          const RunTrace& trace, const std::vector<Series>& series) {
  constexpr int kWidth = 1100, kHeight = 420, kLeft = 80, kRight = 20, kTop = 40, kBottom = 50;
  cv::Mat image(kHeight, kWidth, CV_8UC3, cv::Scalar(255, 255, 255));
  const auto& s = trace.samples;
  if (s.empty()) return cv::imwrite(path, image);
  double lo = std::numeric_limits<double>::infinity();
  double hi = -lo;
  for (const Series& line : series) {
    for (const TraceSample& x : s) {
      const double v = line.value(x);
      if (!std::isfinite(v)) continue;
      lo = std::min(lo, v);
      hi = std::max(hi, v);
    }
  }
  if (!std::isfinite(lo)) lo = hi = 0.0;
  if (hi - lo < 1e-9) {
    lo -= 1.0;
    hi += 1.0;
  }
  const double pad = 0.05 * (hi - lo);
  lo -= pad;
  hi += pad;
  const double t0 = s.front().t;
  const double t1 = std::max(s.back().t, t0 + 1e-3);
  const int w = kWidth - kLeft - kRight;
  const int h = kHeight - kTop - kBottom;
  auto px = [&](double t) {
    return kLeft + static_cast<int>(std::lround((t - t0) / (t1 - t0) * w));
  };
  auto py = [&](double v) {
    return kTop + static_cast<int>(std::lround((hi - v) / (hi - lo) * h));
  };

  const cv::Scalar grey(200, 200, 200), black(0, 0, 0);
  for (int i = 0; i <= 5; ++i) {
    const double v = lo + (hi - lo) * i / 5.0;
    cv::line(image, {kLeft, py(v)}, {kLeft + w, py(v)}, grey, 1);
    cv::putText(image, Number(v), {5, py(v) + 4}, cv::FONT_HERSHEY_SIMPLEX, 0.4, black, 1);
    const double t = t0 + (t1 - t0) * i / 5.0;
    cv::line(image, {px(t), kTop}, {px(t), kTop + h}, grey, 1);
    cv::putText(image, Number(t), {px(t) - 10, kTop + h + 18}, cv::FONT_HERSHEY_SIMPLEX, 0.4, black,
                1);
  }
  cv::rectangle(image, {kLeft, kTop}, {kLeft + w, kTop + h}, black, 1);
  cv::putText(image, title + " [" + unit + "]", {kLeft, 25}, cv::FONT_HERSHEY_SIMPLEX, 0.6, black,
              1);
  cv::putText(image, "t [s]", {kLeft + w / 2, kHeight - 10}, cv::FONT_HERSHEY_SIMPLEX, 0.45, black,
              1);
  // At most ~2 points per pixel column keep the plot cheap for long runs.
  const std::size_t stride = std::max<std::size_t>(1, s.size() / (2 * w));
  int legend_x = kLeft + 330;  // the legend shares the title's line, above the plot
  for (const Series& line : series) {
    std::vector<cv::Point> points;
    for (std::size_t i = 0; i < s.size(); i += stride) {
      const double v = line.value(s[i]);
      if (std::isfinite(v)) points.emplace_back(px(s[i].t), py(v));
    }
    if (points.size() > 1) cv::polylines(image, points, false, line.color, 2, cv::LINE_AA);
    cv::line(image, {legend_x, 20}, {legend_x + 20, 20}, line.color, 2);
    cv::putText(image, line.label, {legend_x + 25, 24}, cv::FONT_HERSHEY_SIMPLEX, 0.45, black, 1);
    legend_x += 40 + 9 * static_cast<int>(line.label.size());
  }
  return cv::imwrite(path, image);
}

bool PlotModes(const std::string& path, const RunTrace& trace) {
  constexpr int kWidth = 1000, kLeft = 140, kRight = 20, kTop = 40, kRow = 26;
  constexpr int kModes = 10;
  const int kHeight = kTop + kModes * kRow + 50;
  cv::Mat image(kHeight, kWidth, CV_8UC3, cv::Scalar(255, 255, 255));
  const cv::Scalar grey(200, 200, 200), black(0, 0, 0), blue(180, 80, 0);
  const auto& s = trace.samples;
  const double t0 = s.empty() ? 0.0 : s.front().t;
  const double t1 = s.empty() ? 1.0 : std::max(s.back().t, t0 + 1e-3);
  const int w = kWidth - kLeft - kRight;
  auto px = [&](double t) {
    return kLeft + static_cast<int>(std::lround((t - t0) / (t1 - t0) * w));
  };
  auto py = [&](int mode) { return kTop + mode * kRow + kRow / 2; };
  for (int m = 0; m < kModes; ++m) {
    cv::line(image, {kLeft, py(m)}, {kLeft + w, py(m)}, grey, 1);
    cv::putText(image, ModeName(m), {5, py(m) + 4}, cv::FONT_HERSHEY_SIMPLEX, 0.4, black, 1);
  }
  for (int i = 0; i <= 5; ++i) {
    const double t = t0 + (t1 - t0) * i / 5.0;
    cv::putText(image, Number(t), {px(t) - 10, kTop + kModes * kRow + 18}, cv::FONT_HERSHEY_SIMPLEX,
                0.4, black, 1);
  }
  cv::putText(image, "door mode", {kLeft, 25}, cv::FONT_HERSHEY_SIMPLEX, 0.6, black, 1);
  int mode = -1;
  double since = t0;
  auto segment = [&](double until) {
    if (mode >= 0) cv::line(image, {px(since), py(mode)}, {px(until), py(mode)}, blue, 4);
  };
  for (const ModeChange& c : trace.modes) {
    segment(c.t);
    if (mode >= 0 && c.to >= 0) cv::line(image, {px(c.t), py(mode)}, {px(c.t), py(c.to)}, blue, 1);
    mode = c.to;
    since = c.t;
  }
  segment(t1);
  return cv::imwrite(path, image);
}

}  // namespace

std::string FormatResults(const std::vector<ExpectationResult>& results) {
  std::string out;
  for (const ExpectationResult& r : results) {
    out += std::string(r.passed ? "PASS  " : "FAIL  ") + r.expectation + ": " + r.measured + "\n";
  }
  return out;
}

std::string FormatContacts(const RunTrace& trace) {
  std::string out;
  for (const Impact& i : trace.impacts) {
    if (i.obstacle < 0 || static_cast<std::size_t>(i.obstacle) >= trace.obstacles.size()) continue;
    const auto k = static_cast<std::size_t>(i.obstacle);
    double peak = 0.0;
    if (trace.PerObstacle()) {
      // From the sample of the touch until the force is gone again.
      for (std::size_t s = 0; s < trace.samples.size(); ++s) {
        if (trace.samples[s].t < i.t - 1e-9) continue;
        if (trace.Force(s, k) <= 0.0) break;
        peak = std::max(peak, trace.Force(s, k));
      }
    }
    char line[256];
    std::snprintf(line, sizeof line,
                  "contact: '%s' (%s) at t = %.3f s, door %.3f rad/s (%.3f m/s into it), "
                  "peak %.0f N\n",
                  trace.obstacles[k].name.c_str(), trace.obstacles[k].rigid ? "rigid" : "compliant",
                  i.t, i.speed, i.normal_speed, peak);
    out += line;
  }
  return out;
}

runtime::Status WriteRunReport(const std::string& dir, const Scenario& scenario,
                               const RunTrace& trace, const std::vector<ExpectationResult>& results,
                               const RunFigures& figures) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) return runtime::Error{dir + ": cannot create the run folder: " + ec.message()};

  {
    std::ofstream csv(dir + "/trace.csv");
    trace.WriteCsv(csv);
    if (!csv) return runtime::Error{dir + "/trace.csv: write failed"};
  }
  const bool all = std::all_of(results.begin(), results.end(),
                               [](const ExpectationResult& r) { return r.passed; });
  {
    std::ofstream md(dir + "/summary.md");
    md << "# " << scenario.name << ": " << (all ? "PASS" : "FAIL") << "\n\n"
       << scenario.description << "\n\n"
       << "- scenario: `" << scenario.file << "`\n"
       << "- run: " << figures.mode << ", " << figures.simulated_s << " s simulated in "
       << figures.wall_s << " s wall";
    if (figures.wall_s > 0) md << " (" << figures.simulated_s / figures.wall_s << "x real time)";
    md << "\n\n| result | expectation | measured |\n|---|---|---|\n";
    for (const ExpectationResult& r : results) {
      md << "| " << (r.passed ? "PASS" : "FAIL") << " | " << r.expectation << " | " << r.measured
         << " |\n";
    }
    md << "\ncontacts with obstacles:\n\n";
    std::istringstream contacts(FormatContacts(trace));
    bool any = false;
    for (std::string line; std::getline(contacts, line); any = true) md << "- " << line << "\n";
    if (!any) md << "- none\n";
    if (!trace.notes.empty()) md << "\nnotes:\n\n";
    for (const std::string& note : trace.notes) md << "- " << note << "\n";
    md << "\nmode changes:\n\n";
    for (const ModeChange& c : trace.modes) {
      md << "- " << c.t << " s: " << ModeName(c.from) << " -> " << ModeName(c.to) << "\n";
    }
    const bool topics = std::filesystem::exists(dir + "/topics.txt");
    md << "\nfiles: trace.csv, " << (topics ? "topics.txt, " : "")
       << "angle.png, velocity.png, torques.png, user_force.png, contact_force.png, mode.png\n";
    if (!md) return runtime::Error{dir + "/summary.md: write failed"};
  }
  const cv::Scalar red(40, 40, 220), blue(200, 90, 20), green(40, 160, 40), grey(120, 120, 120),
      orange(0, 140, 255);
  const std::vector<std::pair<std::string, bool>> plots = {
      {"angle.png",
       Plot(dir + "/angle.png", "door angle", "rad", trace,
            {{"true", [](const TraceSample& s) { return s.angle; }, blue},
             {"estimate", [](const TraceSample& s) { return s.estimate_angle; }, orange},
             {"phi_obs", [](const TraceSample& s) { return s.phi_obs > 0 ? s.phi_obs : NAN; },
              red}})},
      {"velocity.png",
       Plot(dir + "/velocity.png", "door velocity", "rad/s", trace,
            {{"true", [](const TraceSample& s) { return s.velocity; }, blue},
             {"estimate", [](const TraceSample& s) { return s.estimate_velocity; }, orange}})},
      {"torques.png",
       Plot(dir + "/torques.png", "torques about the hinge", "N m", trace,
            {{"drive", [](const TraceSample& s) { return s.drive_torque; }, blue},
             {"user", [](const TraceSample& s) { return s.user_torque; }, green},
             {"gravity", [](const TraceSample& s) { return s.gravity_torque; }, grey},
             {"observed external", [](const TraceSample& s) { return s.external_torque; }, orange},
             {"obstacles", [](const TraceSample& s) { return s.obstacle_torque; }, red}})},
      {"user_force.png",
       Plot(dir + "/user_force.png", "user's hand force", "N", trace,
            {{"hand", [](const TraceSample& s) { return s.contact_force; }, green},
             {"clamping", [](const TraceSample& s) { return s.clamping_force; }, red}})},
      {"contact_force.png",
       Plot(dir + "/contact_force.png", "largest contact force of a rigid obstacle", "N", trace,
            {{"rigid contact", [](const TraceSample& s) { return s.obstacle_force; }, red}})},
      {"mode.png", PlotModes(dir + "/mode.png", trace)},
  };
  for (const auto& [name, ok] : plots) {
    if (!ok) return runtime::Error{dir + "/" + name + ": PNG write failed"};
  }
  return {};
}

}  // namespace activedoor::sim
