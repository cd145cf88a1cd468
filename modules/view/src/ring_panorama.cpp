// The ring's panorama as a PNG for natlm view (ring_panorama.hpp).
#include "natlm/view/ring_panorama.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

namespace natlm::view {

std::string ringPanoramaPng(const ring::Ring& r, int row_px) {
  if (r.bins < 1 || r.rows < 1 || row_px < 1) throw std::invalid_argument("ring panorama: an empty ring");
  const auto n = static_cast<std::size_t>(r.bins) * static_cast<std::size_t>(r.rows);
  if (r.y.size() < n || r.u.size() < n || r.v.size() < n)
    throw std::invalid_argument("ring panorama: the ring's channels are shorter than bins x rows");
  cv::Mat yuv(r.rows * row_px, r.bins, CV_8UC3);
  const auto byte = [](float x) { return static_cast<unsigned char>(std::clamp(std::lround(x), 0L, 255L)); };
  for (int row = 0; row < r.rows; ++row)
    for (int k = 0; k < r.bins; ++k) {
      const std::size_t i =
          static_cast<std::size_t>(row) * static_cast<std::size_t>(r.bins) + static_cast<std::size_t>(k);
      const bool seen =
          r.weight.size() <= static_cast<std::size_t>(k) || r.weight[static_cast<std::size_t>(k)] > 0.0f;
      const cv::Vec3b px =
          seen ? cv::Vec3b(byte(r.y[i]), byte(r.u[i]), byte(r.v[i])) : cv::Vec3b(128, 128, 128);
      for (int y = 0; y < row_px; ++y) yuv.at<cv::Vec3b>(row * row_px + y, k) = px;
    }
  cv::Mat bgr;
  cv::cvtColor(yuv, bgr, cv::COLOR_YUV2BGR);
  std::vector<unsigned char> png;
  if (!cv::imencode(".png", bgr, png)) throw std::runtime_error("ring panorama: PNG encoding failed");
  return {png.begin(), png.end()};
}

}  // namespace natlm::view
