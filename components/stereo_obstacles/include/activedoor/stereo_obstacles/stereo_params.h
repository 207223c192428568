// Parameters of stereo obstacle detection with their schema (runtime/parameter.h): name, unit,
// default, range, description. Validate() checks a set against the schema and OpenCV's own
// constraints (16-multiple disparity count, odd block sizes, ...), naming the key and why.
#pragma once

#include <string>
#include <vector>

#include "activedoor/runtime/parameter.h"
#include "activedoor/runtime/result.h"

namespace activedoor::stereo_obstacles {

enum class Matcher { kSgbm, kBm };

struct StereoParams {
  Matcher matcher = Matcher::kSgbm;
  // cv::StereoSGBM modes: "sgbm" (5 paths), "3way" (faster, 3 paths), "hh4" (4 paths).
  std::string sgbm_mode = "3way";
  int num_disparities = 64;            // [px] multiple of 16
  int block_size = 5;                  // [px] odd; SGBM 1..11, BM 5..51
  int uniqueness_ratio = 10;           // [%]
  int speckle_window_size = 100;       // [px] 0 disables the speckle filter
  int speckle_range = 2;               // [px]
  int disp12_max_diff = 1;             // [px] left-right check; -1 disables it
  int texture_threshold = 10;          // BM only
  double min_texture = 12.0;           // [grey levels] mean |Sobel x| of a window; 0: no mask
  int downscale = 1;                   // 1 or 2: match at half resolution (disparity doubled)
  bool force_rectify = false;          // remap even an already rectified pair (for the benchmark)
  int pixel_stride = 2;                // [px] reproject every n-th pixel in u and v
  double min_depth = 0.2;              // [m]
  double max_depth = 3.5;              // [m] farther points are too uncertain to place
  double sigma_disparity = 0.3;        // [px] disparity noise of the matcher (App. D.1 sigma_d)
  double sigma_factor = 3.0;           // primitives grow by sigma_factor sigma_Z
  double ground_margin = 0.05;         // [m] points this close above the ground are ground
  double ground_disparity_band = 1.5;  // [px] disparities this close to the ground's are ground
  double body_margin = 0.05;           // [m] points this close to the own body or door are dropped
  double voxel_size = 0.05;            // [m]
  int min_voxel_points = 3;            // a voxel with fewer points is noise
  int min_cluster_voxels = 4;          // a cluster with fewer voxels is noise
  double cell_size = 0.20;             // [m] one box per cluster and cell of this size
  int max_primitives = 512;            // obstacle_set's bound; cells grow until it fits
};

// The schema (every field above by its name).
const std::vector<runtime::ParameterSpec>& StereoParameterSpecs();

runtime::Status Validate(const StereoParams& params);

}  // namespace activedoor::stereo_obstacles
