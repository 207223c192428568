#include "activedoor/stereo_obstacles/point_cloud.h"

#include <cmath>

namespace activedoor::stereo_obstacles {

double DistanceToBox(const Eigen::Vector3d& p, const Eigen::Vector3d& center,
                     const Eigen::Vector3d& half_extents, const Eigen::Matrix3d& rotation) {
  const Eigen::Vector3d local = rotation.transpose() * (p - center);
  return (local.cwiseAbs() - half_extents).cwiseMax(0.0).norm();
}

PointFilter::PointFilter(const StereoCalibration& calibration, const StereoParams& params,
                         double door_angle, const GroundPlane& ground,
                         const std::vector<OwnBox>& own)
    : calibration_(calibration),
      params_(params),
      q_(calibration.Q()),
      camera_(calibration.CameraToCar(door_angle)),
      ground_(ground),
      camera_height_(ground.up.dot(camera_.translation()) - ground.offset),
      boxes_(own) {
  const Eigen::Isometry3d door = calibration.DoorToCar(door_angle);
  for (OwnBox& b : boxes_) {
    if (!b.on_door) continue;
    b.center = door * b.center;
    b.rotation = door.linear() * b.rotation;
  }
}

Eigen::Vector3d PointFilter::ToCar(double u, double v, double d, double* depth) const {
  const double w = q_(3, 2) * d + q_(3, 3);
  const Eigen::Vector3d p_cam((u + q_(0, 3)) / w, (v + q_(1, 3)) / w, q_(2, 3) / w);
  if (depth != nullptr) *depth = p_cam.z();
  return camera_ * p_cam;
}

PointFilter::Verdict PointFilter::Classify(double u, double v, double d) const {
  double z = 0.0;
  const Eigen::Vector3d p = ToCar(u, v, d, &z);
  if (!(z >= params_.min_depth && z <= params_.max_depth)) return Verdict::kOutOfRange;
  const double fb = calibration_.focal_baseline();
  const double sigma = DepthSigma(z, params_.sigma_disparity, fb);
  // The depth error runs along the viewing ray: a depth error dZ moves the point by dZ ray,
  // with the ray scaled to unit camera z.
  const Eigen::Vector3d ray =
      camera_.linear() * Eigen::Vector3d((u - calibration_.cx) / calibration_.fx,
                                         (v - calibration_.cy) / calibration_.fy, 1.0);
  const double up_ray = ground_.up.dot(ray);
  const double height = ground_.up.dot(p) - ground_.offset;
  if (height < params_.ground_margin + params_.sigma_factor * sigma * std::abs(up_ray))
    return Verdict::kGround;
  // In disparity: the ground along this ray (zero above the horizon). A disparity no more than
  // the band above it is ground, or a mismatch of the far, grazing ground that would otherwise
  // float above it.
  const double ground_disparity = up_ray < 0.0 ? fb * -up_ray / camera_height_ : 0.0;
  if (d <= ground_disparity + params_.ground_disparity_band) return Verdict::kGround;
  const double own_margin = params_.body_margin + params_.sigma_factor * sigma * ray.norm();
  for (const OwnBox& b : boxes_)
    if (DistanceToBox(p, b.center, b.half_extents, b.rotation) <= own_margin)
      return Verdict::kOwnVehicle;
  return Verdict::kKeep;
}

std::vector<CloudPoint> Reproject(const cv::Mat& disparity16, const StereoCalibration& c,
                                  const StereoParams& params, double door_angle,
                                  const GroundPlane& ground, const std::vector<OwnBox>& own) {
  CV_Assert(disparity16.type() == CV_16SC1);
  const PointFilter filter(c, params, door_angle, ground, own);
  const double fb = c.focal_baseline();
  std::vector<CloudPoint> points;
  const int stride = params.pixel_stride;
  for (int v = 0; v < disparity16.rows; v += stride) {
    const auto* row = disparity16.ptr<std::int16_t>(v);
    for (int u = 0; u < disparity16.cols; u += stride) {
      if (row[u] <= 0) continue;
      const double d = row[u] / 16.0;
      if (filter.Classify(u, v, d) != PointFilter::Verdict::kKeep) continue;
      double z = 0.0;
      const Eigen::Vector3d p = filter.ToCar(u, v, d, &z);
      points.push_back({p.cast<float>(), static_cast<float>(z),
                        static_cast<float>(DepthSigma(z, params.sigma_disparity, fb)),
                        static_cast<std::uint16_t>(u), static_cast<std::uint16_t>(v)});
    }
  }
  return points;
}

}  // namespace activedoor::stereo_obstacles
