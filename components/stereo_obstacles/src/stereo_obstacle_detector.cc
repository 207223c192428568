#include "activedoor/stereo_obstacles/stereo_obstacle_detector.h"

#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>

namespace activedoor::stereo_obstacles {
namespace {

cv::Ptr<cv::StereoMatcher> MakeMatcher(const StereoParams& p) {
  const int disparities = p.num_disparities / p.downscale;
  if (p.matcher == Matcher::kBm) {
    auto bm = cv::StereoBM::create(disparities, p.block_size);
    bm->setUniquenessRatio(p.uniqueness_ratio);
    bm->setSpeckleWindowSize(p.speckle_window_size);
    // StereoBM compares the range with its 1/16-px output directly; StereoSGBM scales it.
    bm->setSpeckleRange(p.speckle_range * 16);
    bm->setDisp12MaxDiff(p.disp12_max_diff);
    bm->setTextureThreshold(p.texture_threshold);
    bm->setPreFilterCap(31);
    return bm;
  }
  const int area = p.block_size * p.block_size;
  const int mode = p.sgbm_mode == "sgbm"   ? cv::StereoSGBM::MODE_SGBM
                   : p.sgbm_mode == "3way" ? cv::StereoSGBM::MODE_SGBM_3WAY
                                           : cv::StereoSGBM::MODE_HH4;
  // P1, P2: the penalties OpenCV's documentation suggests for one channel.
  return cv::StereoSGBM::create(0, disparities, p.block_size, 8 * area, 32 * area,
                                p.disp12_max_diff, 63, p.uniqueness_ratio, p.speckle_window_size,
                                p.speckle_range, mode);
}

}  // namespace

runtime::Expected<StereoObstacleDetector> StereoObstacleDetector::Create(
    const StereoCalibration& calibration, const StereoParams& params,
    std::vector<OwnBox> own_vehicle) {
  if (auto s = calibration.Validate(); !s)
    return runtime::Error{"stereo calibration " + calibration.name + ": " + s.message()};
  if (auto s = Validate(params); !s) return runtime::Error{s.message()};
  if (params.num_disparities >= calibration.width / params.downscale)
    return runtime::Error{"stereo_obstacles parameter num_disparities: " +
                          std::to_string(params.num_disparities) + ": not below the image width"};
  return StereoObstacleDetector(calibration, params, std::move(own_vehicle));
}

StereoObstacleDetector::StereoObstacleDetector(const StereoCalibration& c, const StereoParams& p,
                                               std::vector<OwnBox> own)
    : calibration_(c), params_(p), own_(std::move(own)), matcher_(MakeMatcher(p)) {
  // Both cameras share the intrinsics; rectification only undoes the lens distortion.
  const cv::Matx33d k(c.fx, 0.0, c.cx, 0.0, c.fy, c.cy, 0.0, 0.0, 1.0);
  cv::Mat dist(1, 5, CV_64F);
  for (int i = 0; i < 5; ++i) dist.at<double>(i) = c.distortion(i);
  cv::initUndistortRectifyMap(k, dist, cv::noArray(), k, cv::Size(c.width, c.height), CV_16SC2,
                              map_x_, map_y_);
}

runtime::Status StereoObstacleDetector::CheckImages(const cv::Mat& left,
                                                    const cv::Mat& right) const {
  for (const auto& [name, img] : {std::pair<const char*, const cv::Mat&>{"left", left},
                                  std::pair<const char*, const cv::Mat&>{"right", right}}) {
    if (img.type() != CV_8UC1 || img.cols != calibration_.width || img.rows != calibration_.height)
      return runtime::Error{"stereo " + calibration_.name + ": " + name +
                            " image: " + std::to_string(img.cols) + "x" + std::to_string(img.rows) +
                            " type " + std::to_string(img.type()) + ": expected 8-bit grey " +
                            std::to_string(calibration_.width) + "x" +
                            std::to_string(calibration_.height)};
  }
  return runtime::Status::Ok();
}

void StereoObstacleDetector::Rectify(const cv::Mat& left, const cv::Mat& right, cv::Mat& left_out,
                                     cv::Mat& right_out) const {
  if (calibration_.rectified() && !params_.force_rectify) {
    left_out = left;
    right_out = right;
    return;
  }
  cv::remap(left, left_out, map_x_, map_y_, cv::INTER_LINEAR);
  cv::remap(right, right_out, map_x_, map_y_, cv::INTER_LINEAR);
}

cv::Mat StereoObstacleDetector::Disparity(const cv::Mat& left, const cv::Mat& right) {
  cv::Mat disparity = MatchDisparity(left, right);
  if (params_.min_texture > 0.0) {
    // Semi-global matching fills textureless areas (sky, distant ground whose detail is below
    // a pixel) from their surroundings; what it puts there is a guess. Keep only pixels whose
    // window has horizontal contrast above the noise (mean |Sobel x| in grey levels).
    // In 8/16-bit integers: |Sobel x| saturates at 255, far above any useful threshold, and
    // the window's unnormalised sum fits 16 bits (255 x 49 for the 7 x 7 window).
    cv::Mat gx;
    cv::Sobel(left, gx, CV_16S, 1, 0, 3);
    cv::Mat magnitude;
    cv::convertScaleAbs(gx, magnitude);
    const int window = std::max(params_.block_size, 5) | 1;
    const int size = std::min(window, 7);
    cv::Mat sum;
    cv::boxFilter(magnitude, sum, CV_16U, cv::Size(size, size), cv::Point(-1, -1), false);
    disparity.setTo(-16, sum < params_.min_texture * size * size);
  }
  return disparity;
}

cv::Mat StereoObstacleDetector::MatchDisparity(const cv::Mat& left, const cv::Mat& right) {
  cv::Mat disparity;
  if (params_.downscale == 1) {
    matcher_->compute(left, right, disparity);
    return disparity;
  }
  cv::Mat l;
  cv::Mat r;
  cv::resize(left, l, cv::Size(), 0.5, 0.5, cv::INTER_AREA);
  cv::resize(right, r, cv::Size(), 0.5, 0.5, cv::INTER_AREA);
  cv::Mat half;
  matcher_->compute(l, r, half);
  // Half-resolution disparities are half as large; invalid ones (negative) stay negative.
  cv::resize(half, disparity, left.size(), 0.0, 0.0, cv::INTER_NEAREST);
  disparity *= 2;
  return disparity;
}

std::vector<CloudPoint> StereoObstacleDetector::Points(const cv::Mat& disparity16,
                                                       double door_angle,
                                                       const GroundPlane& ground) const {
  return Reproject(disparity16, calibration_, params_, door_angle, ground, own_);
}

std::vector<StereoObstacle> StereoObstacleDetector::Obstacles(
    const std::vector<CloudPoint>& cloud) const {
  return BoxClusters(cloud, ClusterPoints(cloud, params_), params_, calibration_.fx);
}

runtime::Expected<StereoObstacleSet> StereoObstacleDetector::Detect(const cv::Mat& left,
                                                                    const cv::Mat& right,
                                                                    double door_angle,
                                                                    const GroundPlane& ground,
                                                                    std::int64_t stamp_ns) {
  if (auto s = CheckImages(left, right); !s) return runtime::Error{s.message()};
  cv::Mat l;
  cv::Mat r;
  Rectify(left, right, l, r);
  const cv::Mat disparity = Disparity(l, r);
  StereoObstacleSet set;
  set.stamp_ns = stamp_ns;
  set.obstacles = Obstacles(Points(disparity, door_angle, ground));
  return set;
}

}  // namespace activedoor::stereo_obstacles
