// cameraJpeg (camera_jpeg.hpp).
#include "natlm/view/camera_jpeg.hpp"

#include <cmath>
#include <vector>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

namespace natlm::view {

std::string cameraJpeg(const CameraFrame& frame, int quality) {
  const ImageView& im = frame.image;
  cv::Mat bgr;
  if (im.format == PixelFormat::kYuyv) {
    const cv::Mat yuyv(im.height, im.width, CV_8UC2, const_cast<std::uint8_t*>(im.data), im.stride);
    cv::cvtColor(yuyv, bgr, cv::COLOR_YUV2BGR_YUYV);
  } else {
    bgr = cv::Mat(im.height, im.width, CV_8UC3, const_cast<std::uint8_t*>(im.data), im.stride).clone();
  }
  for (int i = 0; i < frame.n_occluders && i < CameraFrame::kMaxOccluders; ++i) {
    const ImageBox& b = frame.occluders[static_cast<std::size_t>(i)];
    cv::rectangle(bgr, cv::Point(static_cast<int>(b.u0), static_cast<int>(b.v0)),
                  cv::Point(static_cast<int>(b.u1), static_cast<int>(b.v1)), cv::Scalar(40, 40, 220), 1);
  }
  const HorizonLine& h = frame.horizon;
  if (std::isfinite(h.u0) && std::isfinite(h.v0) && std::isfinite(h.u1) && std::isfinite(h.v1) &&
      (h.u0 != h.u1 || h.v0 != h.v1)) {
    // The line through both points, across the whole image (clipped by OpenCV).
    const double du = h.u1 - h.u0, dv = h.v1 - h.v0, n = std::hypot(du, dv),
                 far = 4.0 * (im.width + im.height);
    const cv::Point a(static_cast<int>(h.u0 - du / n * far), static_cast<int>(h.v0 - dv / n * far));
    const cv::Point b(static_cast<int>(h.u0 + du / n * far), static_cast<int>(h.v0 + dv / n * far));
    cv::line(bgr, a, b, cv::Scalar(60, 200, 60), 1, cv::LINE_AA);
  }
  std::vector<unsigned char> jpeg;
  cv::imencode(".jpg", bgr, jpeg, {cv::IMWRITE_JPEG_QUALITY, quality});
  return {jpeg.begin(), jpeg.end()};
}

}  // namespace natlm::view
