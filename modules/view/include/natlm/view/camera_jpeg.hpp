#pragma once
// A camera frame as natlm view shows it: the image (BGR, or YUYV converted) with the kinematic
// horizon line the frame came with drawn across it (green) and the framework's occluder boxes
// (red, the pixels the horizon sampler ignores), JPEG-encoded.
#include <string>

#include "natlm/interfaces/camera.hpp"

namespace natlm::view {

/// The JPEG bytes of `frame` with its horizon and occluders drawn; `quality` 1..100.
std::string cameraJpeg(const CameraFrame& frame, int quality = 80);

}  // namespace natlm::view
