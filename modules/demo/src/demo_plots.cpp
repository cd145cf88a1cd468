#include "natlm/demo/demo_plots.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <map>

#include <opencv2/imgproc.hpp>

#include "natlm/core/error.hpp"
#include "natlm/core/plot.hpp"

namespace natlm::demo {
namespace {

const cv::Scalar kRobotColours[] = {{40, 40, 230}, {230, 120, 30}, {30, 200, 240}, {200, 60, 200},
                                    {60, 200, 60}, {230, 230, 60}, {120, 120, 255}};

cv::Scalar lighter(const cv::Scalar& c) { return {(c[0] + 255) / 2, (c[1] + 255) / 2, (c[2] + 255) / 2}; }

}  // namespace

cv::Mat renderPathsPlot(const dataset::Dataset& ds, const std::vector<eval::PoseRecord>& poses,
                        const sim::FieldSpec& field, double px_per_m) {
  const double half_x = field.length_m / 2 + field.border_m, half_y = field.width_m / 2 + field.border_m;
  const int w = static_cast<int>(std::lround(2 * half_x * px_per_m)), h = static_cast<int>(std::lround(2 * half_y * px_per_m));
  // Margins: title and legend above, the axes (metres) left and under.
  constexpr int kLeft = 56, kTop = 52, kRight = 14, kBottom = 48;
  cv::Mat img(kTop + h + kBottom, kLeft + w + kRight, CV_8UC3, plot::kPaper);
  const plot::Axes a{cv::Rect(kLeft, kTop, w, h), -half_x, half_x, -half_y, half_y};
  img(a.area).setTo(cv::Scalar(40, 110, 40));
  auto px = [&](double x, double y) { return a.at(x, y); };
  const cv::Scalar line(235, 235, 235);
  const double lx = field.length_m / 2, ly = field.width_m / 2;
  cv::rectangle(img, px(-lx, ly), px(lx, -ly), line, 2);
  cv::line(img, px(0, ly), px(0, -ly), line, 2);
  cv::circle(img, px(0, 0), static_cast<int>(field.centre_circle_diameter_m / 2 * px_per_m), line, 2);
  for (double s : {-1.0, 1.0}) {
    cv::rectangle(img, px(s * lx, field.penalty_area_width_m / 2),
                  px(s * (lx - field.penalty_area_length_m), -field.penalty_area_width_m / 2), line, 2);
    cv::circle(img, px(s * (lx - field.penalty_mark_distance_m), 0), 3, line, cv::FILLED);
  }
  // Estimates first (dots), the truth over them (lines).
  for (const auto& p : poses) {
    const cv::Scalar c = lighter(kRobotColours[static_cast<std::size_t>(std::clamp(p.robot, 1, 7) - 1)]);
    cv::circle(img, px(p.x_m, p.y_m), 1, c, cv::FILLED);
  }
  std::map<int, cv::Point> last;
  std::map<int, std::pair<double, double>> last_m;
  for (const auto& r : ds.sequence) {
    if (!r.x_m || !r.y_m) continue;
    const cv::Point q = px(*r.x_m, *r.y_m);
    const cv::Scalar c = kRobotColours[static_cast<std::size_t>(std::clamp(r.robot, 1, 7) - 1)];
    const auto it = last_m.find(r.robot);
    // A jump of more than a step's walk is a kidnap: no line across it.
    if (it != last_m.end() && std::hypot(*r.x_m - it->second.first, *r.y_m - it->second.second) < 0.3)
      cv::line(img, last[r.robot], q, c, 2, cv::LINE_AA);
    last[r.robot] = q;
    last_m[r.robot] = {*r.x_m, *r.y_m};
  }
  plot::title(img, "true paths and the filter's estimates on the field");
  std::vector<plot::LegendEntry> entries;
  for (const auto& [robot, q] : last)
    entries.push_back({"robot " + std::to_string(robot),
                       kRobotColours[static_cast<std::size_t>(std::clamp(robot, 1, 7) - 1)],
                       plot::Marker::kBar});
  entries.push_back({"true path (broken at kidnaps)", plot::kInk, plot::Marker::kThickLine});
  entries.push_back({"estimates (lighter dots)", cv::Scalar(150, 150, 150), plot::Marker::kDot});
  plot::legend(img, {kLeft, 24}, entries);
  plot::AxesStyle plain;
  plain.frame = false;
  plot::axes(img, a, 1.0, 1.0, "x (m)", "y (m)", plain);
  return img;
}

cv::Mat renderHeadingHeatmap(const std::string& path, double seconds) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot read the heading record");
  std::int32_t bins = 0;
  in.read(reinterpret_cast<char*>(&bins), sizeof bins);
  if (!in || bins < 8 || bins > 3600) throw InputError(path + ": bad header (bins)");
  std::vector<float> rec(static_cast<std::size_t>(bins) + 2);
  std::vector<std::vector<float>> rows;
  while (in.read(reinterpret_cast<char*>(rec.data()), static_cast<std::streamsize>(rec.size() * sizeof(float))))
    rows.push_back(rec);
  if (rows.empty()) throw InputError(path + ": no heading likelihood recorded");
  const int width = 900, height = 360, left = 40, bottom = 24;  // data area, margins (pixels)
  cv::Mat heat(height, width, CV_8UC1, cv::Scalar(0));
  const double t_max = std::max(seconds, static_cast<double>(rows.back()[0]));
  for (const auto& r : rows) {
    const int x = std::clamp(static_cast<int>(r[0] / t_max * (width - 1)), 0, width - 1);
    float peak = 0.0f;
    for (int k = 0; k < bins; ++k) peak = std::max(peak, r[static_cast<std::size_t>(k) + 2]);
    if (!(peak > 0.0f)) continue;
    for (int y = 0; y < height; ++y) {
      const int k = std::min(bins - 1, (height - 1 - y) * bins / height);
      const float v = r[static_cast<std::size_t>(k) + 2] / peak;
      heat.at<std::uint8_t>(y, x) = std::max(heat.at<std::uint8_t>(y, x), static_cast<std::uint8_t>(255.0f * v));
    }
  }
  cv::Mat colour;
  cv::applyColorMap(heat, colour, cv::COLORMAP_INFERNO);
  for (const auto& r : rows) {
    const int x = std::clamp(static_cast<int>(r[0] / t_max * (width - 1)), 0, width - 1);
    const int y = std::clamp(height - 1 - static_cast<int>(r[1] / 360.0f * static_cast<float>(height)), 0, height - 1);
    colour.at<cv::Vec3b>(y, x) = {255, 255, 0};  // truth in cyan over the heat
  }
  // Margins: the title above, the axes left and under, the colour bar right.
  constexpr int kTop = 52, kBarGap = 14, kBarW = 16, kRight = 96;
  cv::Mat img(kTop + height + bottom + 24, left + 24 + width + kRight, CV_8UC3, plot::kPaper);
  const plot::Axes a{cv::Rect(left + 24, kTop, width, height), 0.0, t_max, 0.0, 360.0};
  colour.copyTo(img(a.area));
  plot::title(img, "heading likelihood against time (" + std::filesystem::path(path).stem().string() + ")");
  plot::legend(img, {a.area.x, 24}, {{"true centre-heading", cv::Scalar(255, 255, 0), plot::Marker::kDot}});
  plot::axes(img, a, t_max > 30.0 ? 10.0 : 2.0, 90.0, "time (s)", "centre-heading (deg)");
  plot::colourBar(img, cv::Rect(a.area.x + width + kBarGap, kTop, kBarW, height), cv::COLORMAP_INFERNO, 0.0, 1.0,
                  5, "likelihood / peak", 2);
  return img;
}

}  // namespace natlm::demo
