#include "activedoor/stereo_obstacles/stereo_params.h"

#include <sstream>

namespace activedoor::stereo_obstacles {

const std::vector<runtime::ParameterSpec>& StereoParameterSpecs() {
  using runtime::ParameterSpec;
  static const std::vector<ParameterSpec> specs = {
      {"matcher", "", std::string("sgbm"), {}, {}, "sgbm (cv::StereoSGBM) or bm (cv::StereoBM)"},
      {"sgbm_mode", "", std::string("3way"), {}, {}, "sgbm, 3way or hh4 (cv::StereoSGBM modes)"},
      {"num_disparities", "px", std::int64_t{64}, 16, 256, "disparity search range, 16-multiple"},
      {"block_size", "px", std::int64_t{5}, 1, 51, "matching window, odd (BM: >= 5)"},
      {"uniqueness_ratio", "%", std::int64_t{10}, 0, 100, "best match margin over the second"},
      {"speckle_window_size", "px", std::int64_t{100}, 0, 1000, "speckle filter region, 0: off"},
      {"speckle_range", "px", std::int64_t{2}, 0, 16, "disparity variation inside a speckle"},
      {"disp12_max_diff", "px", std::int64_t{1}, -1, 16, "left-right check, -1: off"},
      {"texture_threshold", "", std::int64_t{10}, 0, 1000, "BM: minimum texture of a window"},
      {"min_texture", "", 12.0, 0.0, 255.0, "mean |Sobel x| a matched window needs, 0: any"},
      {"downscale", "", std::int64_t{1}, 1, 2, "match at full (1) or half (2) resolution"},
      {"force_rectify", "", false, {}, {}, "remap an already rectified pair too"},
      {"pixel_stride", "px", std::int64_t{2}, 1, 8, "reproject every n-th pixel"},
      {"min_depth", "m", 0.2, 0.05, 5.0, "nearest depth used"},
      {"max_depth", "m", 3.5, 0.1, 20.0, "farthest depth used"},
      {"sigma_disparity", "px", 0.3, 0.01, 5.0, "disparity noise sigma_d (App. D.1)"},
      {"sigma_factor", "", 3.0, 0.0, 10.0, "primitives grow by this many sigma_Z"},
      {"ground_margin", "m", 0.05, 0.0, 0.5, "height above the ground still ground"},
      {"ground_disparity_band", "px", 1.5, 0.0, 16.0, "disparity above the ground's still ground"},
      {"body_margin", "m", 0.05, 0.0, 0.5, "distance to the own body/door still own"},
      {"voxel_size", "m", 0.05, 0.005, 0.5, "clustering voxel edge"},
      {"min_voxel_points", "", std::int64_t{3}, 1, 1000, "points for an occupied voxel"},
      {"min_cluster_voxels", "", std::int64_t{4}, 1, 100000, "voxels for an obstacle"},
      {"cell_size", "m", 0.20, 0.01, 5.0, "edge of the cells a cluster is boxed in"},
      {"max_primitives", "", std::int64_t{512}, 1, 512, "obstacle_set bound"},
  };
  return specs;
}

runtime::Status Validate(const StereoParams& p) {
  auto fail = [](const std::string& key, const std::string& value, const std::string& why) {
    return runtime::Status(
        runtime::Error{"stereo_obstacles parameter " + key + ": " + value + ": " + why});
  };
  auto range = [&](const std::string& key, double v) -> runtime::Status {
    for (const auto& s : StereoParameterSpecs()) {
      if (s.name != key) continue;
      if ((s.min && !(v >= *s.min)) || (s.max && !(v <= *s.max))) {
        std::ostringstream os, val;
        os << "out of range [" << *s.min << ", " << *s.max << "] " << s.unit;
        val << v;
        return fail(key, val.str(), os.str());
      }
    }
    return runtime::Status::Ok();
  };
  const std::pair<const char*, double> numbers[] = {
      {"num_disparities", p.num_disparities},
      {"block_size", p.block_size},
      {"uniqueness_ratio", p.uniqueness_ratio},
      {"speckle_window_size", p.speckle_window_size},
      {"speckle_range", p.speckle_range},
      {"disp12_max_diff", p.disp12_max_diff},
      {"texture_threshold", p.texture_threshold},
      {"min_texture", p.min_texture},
      {"downscale", p.downscale},
      {"pixel_stride", p.pixel_stride},
      {"min_depth", p.min_depth},
      {"max_depth", p.max_depth},
      {"sigma_disparity", p.sigma_disparity},
      {"sigma_factor", p.sigma_factor},
      {"ground_margin", p.ground_margin},
      {"ground_disparity_band", p.ground_disparity_band},
      {"body_margin", p.body_margin},
      {"voxel_size", p.voxel_size},
      {"min_voxel_points", p.min_voxel_points},
      {"min_cluster_voxels", p.min_cluster_voxels},
      {"cell_size", p.cell_size},
      {"max_primitives", p.max_primitives},
  };
  for (const auto& [key, v] : numbers)
    if (auto s = range(key, v); !s) return s;
  if (p.sgbm_mode != "sgbm" && p.sgbm_mode != "3way" && p.sgbm_mode != "hh4")
    return fail("sgbm_mode", p.sgbm_mode, "expected sgbm, 3way or hh4");
  if (p.num_disparities % 16 != 0)
    return fail("num_disparities", std::to_string(p.num_disparities), "not a multiple of 16");
  if (p.block_size % 2 == 0) return fail("block_size", std::to_string(p.block_size), "must be odd");
  if (p.matcher == Matcher::kSgbm && p.block_size > 11)
    return fail("block_size", std::to_string(p.block_size), "StereoSGBM takes 1..11");
  if (p.matcher == Matcher::kBm && p.block_size < 5)
    return fail("block_size", std::to_string(p.block_size), "StereoBM takes 5..51");
  if (p.downscale == 2 && p.num_disparities % 32 != 0)
    return fail("num_disparities", std::to_string(p.num_disparities),
                "must be a multiple of 32 with downscale 2 (16-multiple at half resolution)");
  if (!(p.min_depth < p.max_depth))
    return fail("min_depth", std::to_string(p.min_depth), "not below max_depth");
  if (!(p.cell_size >= p.voxel_size))
    return fail("cell_size", std::to_string(p.cell_size), "smaller than voxel_size");
  return runtime::Status::Ok();
}

}  // namespace activedoor::stereo_obstacles
