// The survey map as a picture (demo_plots.hpp, renderSurveyPlot).
#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>
#include <vector>

#include <opencv2/imgproc.hpp>

#include "natlm/core/angles.hpp"
#include "natlm/core/error.hpp"
#include "natlm/core/plot.hpp"
#include "natlm/demo/demo_plots.hpp"

namespace natlm::demo {
namespace {

struct Row {
  std::string kind;
  double a = 0.0, b = 0.0, c = 0.0;
};

/// `kind,a,b[,c]` rows after a header line; a malformed row throws naming the file and line.
std::vector<Row> readRows(const std::string& path, bool with_kind) {
  std::ifstream in(path);
  if (!in) throw InputError(path + ": cannot read");
  std::vector<Row> rows;
  std::string line;
  int n = 0;
  while (std::getline(in, line)) {
    if (++n == 1 || line.empty()) continue;  // the header
    std::stringstream ss(line);
    Row r;
    std::string cell;
    std::vector<std::string> cells;
    while (std::getline(ss, cell, ',')) cells.push_back(cell);
    const std::size_t off = with_kind ? 1 : 0;
    if (cells.size() < off + 2) throw InputError(path, n, "", "expected " + std::to_string(off + 2) + " fields");
    if (with_kind) r.kind = cells[0];
    try {
      r.a = std::stod(cells[off]);
      r.b = cells[off + 1].empty() ? 0.0 : std::stod(cells[off + 1]);  // surroundings.csv: empty = unknown
      if (cells.size() > off + 2) r.c = std::stod(cells[off + 2]);
    } catch (const std::exception&) {
      throw InputError(path, n, "", "not a number");
    }
    rows.push_back(r);
  }
  return rows;
}

}  // namespace

cv::Mat renderSurveyPlot(const std::string& survey_csv, const std::string& surroundings_csv,
                         const sim::FieldSpec& field, double px_per_m) {
  const std::vector<Row> map = readRows(survey_csv, true);
  const std::vector<Row> truth = readRows(surroundings_csv, false);
  // Metres shown around the centre: the farthest true distance, at least the carpet.
  double reach = 0.5 * field.length_m + field.border_m;
  for (const Row& r : truth)
    if (std::isfinite(r.b) && r.b < 30.0) reach = std::max(reach, r.b);
  reach += 0.5;
  const double scale = px_per_m * 0.6;
  const int size = static_cast<int>(std::lround(2 * reach * scale));
  // Margins: title and legend above, the axes (metres from the centre spot) left and under.
  constexpr int kLeft = 56, kTop = 52, kRight = 14, kBottom = 48;
  cv::Mat img(kTop + size + kBottom, std::max(kLeft + size + kRight, 700), CV_8UC3, plot::kPaper);
  const plot::Axes a{cv::Rect(kLeft, kTop, size, size), -reach, reach, -reach, reach};
  img(a.area).setTo(cv::Scalar(30, 30, 30));
  auto px = [&](double x, double y) { return a.at(x, y); };
  auto polar = [&](double bearing_deg, double d) { return px(d * std::cos(bearing_deg * kRadPerDeg), d * std::sin(bearing_deg * kRadPerDeg)); };
  const double hx = 0.5 * field.length_m + field.border_m, hy = 0.5 * field.width_m + field.border_m;
  cv::rectangle(img, px(-hx, hy), px(hx, -hy), cv::Scalar(40, 110, 40), cv::FILLED);
  cv::rectangle(img, px(-0.5 * field.length_m, 0.5 * field.width_m), px(0.5 * field.length_m, -0.5 * field.width_m),
                cv::Scalar(235, 235, 235), 1);
  for (const Row& r : truth)
    if (r.b > 0.0) cv::circle(img, polar(r.a, r.b), 1, cv::Scalar(150, 150, 150), cv::FILLED);
  for (const Row& r : map) {
    if (r.kind == "ring") cv::circle(img, polar(r.a, r.b), 1, cv::Scalar(0, 140, 255), cv::FILLED);
    if (r.kind == "landmark")
      cv::circle(img, px(r.a, r.b), 2 + static_cast<int>(std::min(4.0, r.c / 2.0)), cv::Scalar(255, 255, 255), 1,
                 cv::LINE_AA);
    if (r.kind == "pose") cv::circle(img, px(r.a, r.b), 4, cv::Scalar(255, 255, 0), cv::FILLED);
  }
  plot::title(img, "the team's survey map around the field");
  plot::legend(img, {kLeft, 24},
               {{"true surroundings", cv::Scalar(150, 150, 150), plot::Marker::kDot},
                {"map: ring distances", cv::Scalar(0, 140, 255), plot::Marker::kDot},
                {"landmarks (white circles; larger: more support)", cv::Scalar(90, 90, 90), plot::Marker::kBox},
                {"survey poses", cv::Scalar(255, 255, 0), plot::Marker::kDot}});
  plot::AxesStyle plain;
  plain.frame = false;
  plot::axes(img, a, 2.0, 2.0, "x (m)", "y (m)", plain);
  return img;
}

}  // namespace natlm::demo
