#include "activedoor/sim/camera/stereo_renderer.h"

#include <algorithm>
#include <cmath>
#include <opencv2/core/utility.hpp>
#include <opencv2/imgproc.hpp>
#include <random>
#include <sstream>

#include "activedoor/sim/camera/surface_texture.h"

namespace activedoor::sim::camera {

runtime::Expected<StereoRenderer> StereoRenderer::Create(
    const stereo_obstacles::StereoCalibration& calibration, const RenderOptions& options) {
  if (auto s = calibration.Validate(); !s)
    return runtime::Error{"stereo camera " + calibration.name + ": " + s.message()};
  if (!calibration.rectified())
    return runtime::Error{"stereo camera " + calibration.name +
                          ": distortion: not zero; the simulated camera renders rectified pairs"};
  auto bad = [&](const char* key, double v, const char* range) {
    std::ostringstream os;
    os << "stereo camera " << calibration.name << ": " << key << ": " << v << ": outside " << range;
    return runtime::Error{os.str()};
  };
  if (!(options.noise_sigma >= 0.0 && options.noise_sigma <= 50.0))
    return bad("noise_sigma", options.noise_sigma, "[0, 50] grey levels");
  if (!(options.blur_sigma >= 0.0 && options.blur_sigma <= 5.0))
    return bad("blur_sigma", options.blur_sigma, "[0, 5] px");
  if (!(options.exposure >= 0.05 && options.exposure <= 5.0))
    return bad("exposure", options.exposure, "[0.05, 5]");
  if (!(options.sky >= 0.0 && options.sky <= 1.0)) return bad("sky", options.sky, "[0, 1]");
  if (!(options.light.allFinite() && options.light.norm() > 1e-6))
    return bad("light", options.light.norm(), "a nonzero direction");
  return StereoRenderer(calibration, options);
}

cv::Mat StereoRenderer::RenderView(const RenderScene& scene, const Eigen::Isometry3d& cam,
                                   StereoFrame* truth) const {
  const auto& c = calibration_;
  cv::Mat radiance(c.height, c.width, CV_32FC1);
  if (truth != nullptr) {
    truth->disparity = cv::Mat::zeros(c.height, c.width, CV_32FC1);
    truth->depth = cv::Mat::zeros(c.height, c.width, CV_32FC1);
    truth->labels = cv::Mat(c.height, c.width, CV_32SC1, cv::Scalar(-1));
  }
  const SurfaceTexture texture(options_.seed);
  const Eigen::Vector3d light = options_.light.normalized();
  const Eigen::Matrix3d r = cam.linear();
  const Eigen::Vector3d origin = cam.translation();
  const Eigen::Vector3d axis = r.col(2);
  const double fb = c.focal_baseline();
  // Rows are independent: the result does not depend on how they are split.
  cv::parallel_for_(cv::Range(0, c.height), [&](const cv::Range& rows) {
    for (int v = rows.start; v < rows.end; ++v) {
      auto* out = radiance.ptr<float>(v);
      for (int u = 0; u < c.width; ++u) {
        const Eigen::Vector3d ray_cam((u - c.cx) / c.fx, (v - c.cy) / c.fy, 1.0);
        const Eigen::Vector3d dir = (r * ray_cam).normalized();
        const auto hit = scene.Cast(origin, dir);
        if (!hit) {
          out[u] = static_cast<float>(options_.sky);
          continue;
        }
        // A slanted surface stretches the footprint along one direction only; the geometric
        // mean of both keeps texture across it while still fading what would alias.
        const double cos_incidence = std::max(std::abs(hit->normal.dot(dir)), 0.05);
        const double footprint = hit->t / c.fx / std::sqrt(cos_incidence);
        const double albedo = texture.Albedo(hit->local, EncodeLabel(hit->label) + 1, footprint);
        const double shade = 0.35 + 0.65 * std::max(0.0, hit->normal.dot(light));
        out[u] = static_cast<float>(albedo * shade);
        if (truth != nullptr) {
          const double z = (hit->point - origin).dot(axis);
          truth->depth.at<float>(v, u) = static_cast<float>(z);
          truth->disparity.at<float>(v, u) = static_cast<float>(fb / z);
          truth->labels.at<int>(v, u) = EncodeLabel(hit->label);
        }
      }
    }
  });
  return radiance;
}

cv::Mat StereoRenderer::Expose(const cv::Mat& radiance, std::uint64_t stream) const {
  cv::Mat img = radiance * (255.0 * options_.exposure);
  if (options_.blur_sigma > 0.0) cv::GaussianBlur(img, img, cv::Size(0, 0), options_.blur_sigma);
  if (options_.noise_sigma > 0.0) {
    std::mt19937_64 rng(stream);
    std::normal_distribution<float> noise(0.0F, static_cast<float>(options_.noise_sigma));
    for (int v = 0; v < img.rows; ++v) {
      auto* p = img.ptr<float>(v);
      for (int u = 0; u < img.cols; ++u) p[u] += noise(rng);
    }
  }
  cv::Mat out;
  img.convertTo(out, CV_8UC1);  // rounds and saturates to 0..255
  return out;
}

StereoFrame StereoRenderer::Render(const RenderScene& scene, const Eigen::Isometry3d& camera_to_car,
                                   std::uint64_t frame) const {
  StereoFrame f;
  f.camera_to_car = camera_to_car;
  const cv::Mat left = RenderView(scene, camera_to_car, &f);
  Eigen::Isometry3d right_cam = camera_to_car;
  right_cam.translation() += camera_to_car.linear().col(0) * calibration_.baseline;
  const cv::Mat right = RenderView(scene, right_cam, nullptr);
  // Independent noise streams per image and frame, all from the one seed.
  const std::uint64_t base = options_.seed * 0x9E3779B97F4A7C15ULL + frame * 2;
  f.left = Expose(left, base);
  f.right = Expose(right, base + 1);
  return f;
}

}  // namespace activedoor::sim::camera
