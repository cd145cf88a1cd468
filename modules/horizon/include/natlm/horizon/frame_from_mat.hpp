#pragma once
// Wrapping an OpenCV BGR image as a CameraFrame (tools and tests; firmware passes its own buffers).
#include <stdexcept>

#include <opencv2/core/mat.hpp>

#include "natlm/interfaces/camera.hpp"

namespace natlm::horizon {

/// A view of `bgr` (CV_8UC3, kept alive by the caller) with the given horizon and intrinsics.
inline CameraFrame frameFromMat(const cv::Mat& bgr, const HorizonLine& horizon, const CameraIntrinsics& k,
                                std::int64_t stamp_us = 0) {
  if (bgr.type() != CV_8UC3) throw std::invalid_argument("frameFromMat expects an 8-bit BGR image");
  CameraFrame f;
  f.stamp_us = stamp_us;
  f.image = ImageView{bgr.data, bgr.cols, bgr.rows, bgr.step[0], PixelFormat::kBgr8};
  f.horizon = horizon;
  f.intrinsics = k;
  return f;
}

}  // namespace natlm::horizon
