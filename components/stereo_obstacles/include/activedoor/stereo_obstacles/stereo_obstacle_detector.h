// Stereo obstacle detection, image pair -> obstacle primitives in the car frame (issue 14).
// Stages, each callable on its own (the benchmark times them):
//   Rectify     remap with the calibration's undistortion (skipped for a rectified pair unless
//               force_rectify),
//   Disparity   cv::StereoSGBM or cv::StereoBM (optionally at half resolution),
//   Reproject   to the car frame at the door angle, ground and own vehicle removed
//               (point_cloud.h),
//   Cluster     voxel grid + connected components, boxes grown by sigma_Z (voxel_clusters.h).
// The door angle is the estimate at the image's time; for a camera on the car it is ignored.
#pragma once

#include <cstdint>
#include <opencv2/core.hpp>
#include <vector>

#include "activedoor/runtime/result.h"
#include "activedoor/stereo_obstacles/point_cloud.h"
#include "activedoor/stereo_obstacles/stereo_calibration.h"
#include "activedoor/stereo_obstacles/stereo_params.h"
#include "activedoor/stereo_obstacles/voxel_clusters.h"

namespace cv {
class StereoMatcher;
}

namespace activedoor::stereo_obstacles {

struct StereoObstacleSet {
  std::int64_t stamp_ns = 0;  // the image's time
  std::vector<StereoObstacle> obstacles;
};

class StereoObstacleDetector {
 public:
  // Errors: invalid calibration or parameters (names which and why).
  static runtime::Expected<StereoObstacleDetector> Create(const StereoCalibration& calibration,
                                                          const StereoParams& params,
                                                          std::vector<OwnBox> own_vehicle);

  // The whole path. Errors: images that are not 8-bit grey of the calibrated size.
  runtime::Expected<StereoObstacleSet> Detect(const cv::Mat& left, const cv::Mat& right,
                                              double door_angle, const GroundPlane& ground,
                                              std::int64_t stamp_ns);

  runtime::Status CheckImages(const cv::Mat& left, const cv::Mat& right) const;
  void Rectify(const cv::Mat& left, const cv::Mat& right, cv::Mat& left_out,
               cv::Mat& right_out) const;
  // CV_16SC1 disparity of the left image in 1/16 px at full resolution, invalid <= 0;
  // pixels of too little texture (min_texture) are invalid.
  cv::Mat Disparity(const cv::Mat& left, const cv::Mat& right);
  std::vector<CloudPoint> Points(const cv::Mat& disparity16, double door_angle,
                                 const GroundPlane& ground) const;
  std::vector<StereoObstacle> Obstacles(const std::vector<CloudPoint>& cloud) const;

  const StereoCalibration& calibration() const { return calibration_; }
  const StereoParams& params() const { return params_; }

 private:
  StereoObstacleDetector(const StereoCalibration& c, const StereoParams& p,
                         std::vector<OwnBox> own);
  cv::Mat MatchDisparity(const cv::Mat& left, const cv::Mat& right);

  StereoCalibration calibration_;
  StereoParams params_;
  std::vector<OwnBox> own_;
  cv::Ptr<cv::StereoMatcher> matcher_;
  cv::Mat map_x_, map_y_;  // rectification maps
};

}  // namespace activedoor::stereo_obstacles
