#pragma once
// A tiny dataset written into a temporary folder: stripes of colour as the surroundings.
#include <filesystem>
#include <fstream>
#include <string>

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include "scratch.hpp"

namespace natlm::test {

inline std::filesystem::path tempDir(const std::string& name) {
  auto d = natlm::testsupport::testScratch(name).path();
  std::filesystem::create_directories(d / "images");
  return d;
}

inline void writeYaml(const std::filesystem::path& d) {
  std::ofstream(d / "dataset.yml")
      << "%YAML:1.0\n---\nname: \"fixture\"\ncamera:\n   width: 320\n   height: 240\n"
         "   fx: 299.0\n   fy: 299.0\n   cx: 159.5\n   cy: 119.5\n   height_m: 0.5\n"
         "ring_frames: \"ring_frames.csv\"\nframes: \"frames.csv\"\n";
}

/// An image of vertical stripes whose colour depends on the bearing seen (heading + atan2(cx-u, fx)).
inline cv::Mat stripes(double heading_deg) {
  cv::Mat m(240, 320, CV_8UC3);
  for (int u = 0; u < 320; ++u) {
    const double b = heading_deg + std::atan2(159.5 - u, 299.0) * 57.29577951308232;
    const int k = static_cast<int>(std::floor((b + 720.0) / 15.0)) % 24;
    const cv::Vec3b c(static_cast<uchar>(40 + (k * 53) % 170), static_cast<uchar>(40 + (k * 97) % 170),
                      static_cast<uchar>(40 + (k * 31) % 170));
    for (int v = 0; v < 240; ++v) m.at<cv::Vec3b>(v, u) = c;
  }
  return m;
}

inline void writeRingFrames(const std::filesystem::path& d) {
  std::ofstream csv(d / "ring_frames.csv");
  csv << "image,u0,v0,u1,v1,x,y,heading_deg\n";
  const double half = std::atan2(159.5, 299.0) * 57.29577951308232;
  for (int i = 0; i < 9; ++i) {
    const double h = std::fmod(40.0 * i - half + 360.0, 360.0);
    const std::string name = "images/ring_0" + std::to_string(i) + ".png";
    cv::imwrite((d / name).string(), stripes(h));
    csv << name << ",0,119.5,319,119.5,0,0," << h << "\n";
  }
}

}  // namespace natlm::test
