#include "activedoor/stereo_obstacles/stereo_calibration.h"

#include <array>
#include <cmath>
#include <initializer_list>
#include <opencv2/core.hpp>
#include <set>
#include <sstream>
#include <string_view>

namespace activedoor::stereo_obstacles {
namespace {

constexpr std::array<std::string_view, 11> kKeys = {
    "name",  "image_width",    "image_height",      "camera_matrix", "distortion", "baseline",
    "mount", "mount_rotation", "mount_translation", "hinge_lower",   "hinge_upper"};

runtime::Error Fail(const std::string& path, const std::string& key, const std::string& why) {
  return runtime::Error{path + ": " + key + ": " + why};
}

// A matrix of exactly rows x cols doubles, or an empty one with `why` set.
cv::Mat ReadMatrix(const cv::FileNode& node, int rows, int cols, std::string& why) {
  cv::Mat m;
  if (node.empty()) {
    why = "missing";
    return {};
  }
  if (node.isSeq()) {  // a plain list [a, b, c] is accepted for vectors
    std::vector<double> v;
    node >> v;
    m = cv::Mat(v, true);
  } else {
    node >> m;
  }
  if (m.empty() || m.total() != static_cast<std::size_t>(rows * cols)) {
    why = "expected " + std::to_string(rows) + "x" + std::to_string(cols) + " numbers";
    return {};
  }
  m.convertTo(m, CV_64F);
  return m.reshape(1, rows);
}

}  // namespace

runtime::Expected<StereoCalibration> StereoCalibration::Load(const std::string& path) {
  cv::FileStorage fs;
  try {
    if (!fs.open(path, cv::FileStorage::READ)) return Fail(path, "file", "cannot be opened");
  } catch (const cv::Exception& e) {
    return Fail(path, "file", std::string("not a valid OpenCV YAML file: ") + e.what());
  }
  const cv::FileNode root = fs.root();
  std::set<std::string> seen;
  for (const auto& key : root.keys()) {
    bool known = false;
    for (auto k : kKeys) known = known || key == k;
    if (!known) return Fail(path, key, "unknown key");
    if (!seen.insert(key).second) return Fail(path, key, "duplicate key");
  }
  StereoCalibration c;
  std::string why;
  c.name = static_cast<std::string>(root["name"]);
  if (c.name.empty()) return Fail(path, "name", "missing");
  if (!root["image_width"].isInt() || !root["image_height"].isInt())
    return Fail(path, "image_width/image_height", "missing or not an integer");
  c.width = static_cast<int>(root["image_width"]);
  c.height = static_cast<int>(root["image_height"]);
  const cv::Mat k = ReadMatrix(root["camera_matrix"], 3, 3, why);
  if (k.empty()) return Fail(path, "camera_matrix", why);
  if (k.at<double>(0, 1) != 0.0 || k.at<double>(1, 0) != 0.0 || k.at<double>(2, 0) != 0.0 ||
      k.at<double>(2, 1) != 0.0 || k.at<double>(2, 2) != 1.0)
    return Fail(path, "camera_matrix", "must be [fx 0 cx; 0 fy cy; 0 0 1]");
  c.fx = k.at<double>(0, 0);
  c.fy = k.at<double>(1, 1);
  c.cx = k.at<double>(0, 2);
  c.cy = k.at<double>(1, 2);
  if (!root["distortion"].empty()) {
    const cv::Mat d = ReadMatrix(root["distortion"], 5, 1, why);
    if (d.empty()) return Fail(path, "distortion", why);
    for (int i = 0; i < 5; ++i) c.distortion(i) = d.at<double>(i);
  }
  if (!root["baseline"].isReal() && !root["baseline"].isInt())
    return Fail(path, "baseline", "missing or not a number [m]");
  c.baseline = static_cast<double>(root["baseline"]);
  const std::string mount = static_cast<std::string>(root["mount"]);
  if (mount == "car") {
    c.mount = CameraMount::kCar;
  } else if (mount == "door") {
    c.mount = CameraMount::kDoor;
  } else {
    return Fail(path, "mount", "'" + mount + "': expected car or door");
  }
  const cv::Mat r = ReadMatrix(root["mount_rotation"], 3, 3, why);
  if (r.empty()) return Fail(path, "mount_rotation", why);
  const cv::Mat t = ReadMatrix(root["mount_translation"], 3, 1, why);
  if (t.empty()) return Fail(path, "mount_translation", why);
  for (int i = 0; i < 3; ++i) {
    c.translation(i) = t.at<double>(i);
    for (int j = 0; j < 3; ++j) c.rotation(i, j) = r.at<double>(i, j);
  }
  for (const char* key : {"hinge_lower", "hinge_upper"}) {
    if (root[key].empty()) continue;
    const cv::Mat h = ReadMatrix(root[key], 3, 1, why);
    if (h.empty()) return Fail(path, key, why);
    Eigen::Vector3d& dst = std::string_view(key) == "hinge_lower" ? c.hinge.lower : c.hinge.upper;
    for (int i = 0; i < 3; ++i) dst(i) = h.at<double>(i);
  }
  if (auto s = c.Validate(); !s) return runtime::Error{path + ": " + s.message()};
  // A file writes the rotation to a few digits; make it exactly orthonormal.
  c.rotation = Eigen::Quaterniond(c.rotation).normalized().toRotationMatrix();
  return c;
}

runtime::Status StereoCalibration::Validate() const {
  auto bad = [](const std::string& key, double v, const std::string& why) {
    std::ostringstream os;
    os << key << ": " << v << ": " << why;
    return runtime::Status(runtime::Error{os.str()});
  };
  if (width < 16 || width > 4096) return bad("image_width", width, "outside [16, 4096] px");
  if (height < 16 || height > 4096) return bad("image_height", height, "outside [16, 4096] px");
  // A focal length of 0.05..20 image widths spans fish-eye to telephoto.
  if (!(fx >= 0.05 * width && fx <= 20.0 * width))
    return bad("camera_matrix fx", fx, "outside [0.05, 20] image widths");
  if (!(std::abs(fy - fx) <= 1e-6 * fx))
    return bad("camera_matrix fy", fy, "must equal fx (square pixels of a rectified pair)");
  if (!(cx >= 0.0 && cx <= width)) return bad("camera_matrix cx", cx, "outside the image");
  if (!(cy >= 0.0 && cy <= height)) return bad("camera_matrix cy", cy, "outside the image");
  for (int i = 0; i < 5; ++i)
    if (!(std::abs(distortion(i)) <= 10.0))
      return bad("distortion[" + std::to_string(i) + "]", distortion(i), "outside [-10, 10]");
  if (!(baseline >= 0.005 && baseline <= 1.0))
    return bad("baseline", baseline, "outside [0.005, 1] m");
  if (!rotation.allFinite() ||
      (rotation.transpose() * rotation - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff() >
          1e-4 ||
      rotation.determinant() < 0.0)
    return bad("mount_rotation", rotation.determinant(), "not a rotation (orthonormal, det +1)");
  if (!(translation.allFinite() && translation.norm() <= 10.0))
    return bad("mount_translation", translation.norm(), "farther than 10 m from the mount origin");
  if (!((hinge.upper - hinge.lower).norm() > 1e-3))
    return bad("hinge_upper", (hinge.upper - hinge.lower).norm(), "coincides with hinge_lower");
  return runtime::Status::Ok();
}

Eigen::Matrix4d StereoCalibration::Q() const {
  // cv::stereoRectify with the right camera at Tx = -B: W = d / B, Z = f B / d.
  Eigen::Matrix4d q = Eigen::Matrix4d::Zero();
  q(0, 0) = 1.0;
  q(0, 3) = -cx;
  q(1, 1) = 1.0;
  q(1, 3) = -cy;
  q(2, 3) = fx;
  q(3, 2) = 1.0 / baseline;
  return q;
}

Eigen::Isometry3d StereoCalibration::DoorToCar(double phi) const {
  const Eigen::Vector3d axis = (hinge.upper - hinge.lower).normalized();
  Eigen::Isometry3d door = Eigen::Isometry3d::Identity();
  door.linear() = Eigen::AngleAxisd(-phi, axis).toRotationMatrix();
  door.translation() = hinge.lower;
  return door;
}

Eigen::Isometry3d StereoCalibration::CameraToCar(double phi) const {
  Eigen::Isometry3d cam = Eigen::Isometry3d::Identity();
  cam.linear() = rotation;
  cam.translation() = translation;
  return mount == CameraMount::kDoor ? DoorToCar(phi) * cam : cam;
}

}  // namespace activedoor::stereo_obstacles
