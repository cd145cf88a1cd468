// Drawing helpers of natlm's plots (plot.hpp).
#include "natlm/core/plot.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

namespace natlm::plot {
namespace {

constexpr int kFont = cv::FONT_HERSHEY_SIMPLEX;
constexpr int kSwatchW = 22, kPad = 5, kEntryGap = 14, kLineH = 16;

int px(double v) { return static_cast<int>(std::lround(v)); }

std::string number(double v, int decimals, const std::string& suffix) {
  char buf[48];
  std::snprintf(buf, sizeof buf, "%.*f", std::clamp(decimals, 0, 6), v);
  std::string s(buf);
  if (s.find_first_not_of("-0.") == std::string::npos && s[0] == '-') s.erase(0, 1);  // no "-0"
  return s + suffix;
}

// Values k * step within [lo, hi] (a little slack for rounding), at most 200 of them.
std::vector<double> tickValues(double lo, double hi, double step) {
  std::vector<double> out;
  if (!(step > 0.0) || !std::isfinite(lo) || !std::isfinite(hi) || hi < lo) return out;
  const double eps = 1e-9 * std::max(1.0, std::fabs(hi - lo));
  for (double k = std::ceil((lo - eps) / step); k * step <= hi + eps && out.size() < 200; k += 1.0)
    out.push_back(k * step);
  return out;
}

void swatch(cv::Mat& img, cv::Point left_mid, const LegendEntry& e) {
  const int x0 = left_mid.x, x1 = left_mid.x + kSwatchW, y = left_mid.y;
  switch (e.marker) {
    case Marker::kLine:
      cv::line(img, {x0, y}, {x1, y}, e.colour, 1, cv::LINE_AA);
      break;
    case Marker::kThickLine:
      cv::line(img, {x0, y}, {x1, y}, e.colour, 3, cv::LINE_AA);
      break;
    case Marker::kDot:
      cv::circle(img, {(x0 + x1) / 2, y}, 3, e.colour, cv::FILLED, cv::LINE_AA);
      break;
    case Marker::kTriangle: {
      const std::vector<cv::Point> tri{
          {(x0 + x1) / 2 - 5, y - 4}, {(x0 + x1) / 2 + 5, y - 4}, {(x0 + x1) / 2, y + 5}};
      cv::fillConvexPoly(img, tri, e.colour, cv::LINE_AA);
      break;
    }
    case Marker::kBar:
      cv::rectangle(img, {x0 + 4, y - 5}, {x1 - 4, y + 5}, e.colour, cv::FILLED);
      break;
    case Marker::kBox:
      cv::rectangle(img, {x0 + 2, y - 5}, {x1 - 2, y + 5}, e.colour, 1);
      break;
    case Marker::kHatch:
      for (int x = x0; x < x1; x += 4) cv::line(img, {x, y + 5}, {std::min(x + 5, x1), y - 5}, e.colour, 2);
      break;
  }
}

}  // namespace

void text(cv::Mat& img, const std::string& s, cv::Point org, double scale, const cv::Scalar& colour,
          int thickness) {
  cv::putText(img, s, org, kFont, scale, colour, thickness, cv::LINE_AA);
}

cv::Size textSize(const std::string& s, double scale) {
  int base = 0;
  return cv::getTextSize(s, kFont, scale, 1, &base);
}

void verticalText(cv::Mat& img, const std::string& s, cv::Point centre, double scale,
                  const cv::Scalar& colour) {
  int base = 0;
  const cv::Size t = cv::getTextSize(s, kFont, scale, 1, &base);
  // Drawn flat on a copy of the pixels it will cover (turned back), then turned into place.
  const cv::Rect target(centre.x - (t.height + base) / 2, centre.y - t.width / 2, t.height + base + 2,
                        t.width + 2);
  const cv::Rect clipped = target & cv::Rect(0, 0, img.cols, img.rows);
  if (clipped.area() <= 0 || clipped != target) return;  // (no room: the caller's layout is wrong)
  cv::Mat flat;
  cv::rotate(img(target), flat, cv::ROTATE_90_CLOCKWISE);
  cv::putText(flat, s, {1, t.height + 1}, kFont, scale, colour, 1, cv::LINE_AA);
  cv::Mat turned;
  cv::rotate(flat, turned, cv::ROTATE_90_COUNTERCLOCKWISE);
  turned.copyTo(img(target));
}

void title(cv::Mat& img, const std::string& s, int x_px, int baseline_px) {
  text(img, s, {x_px, baseline_px}, kTitleScale, kInk, 1);
}

double Axes::xPx(double x) const {
  const double span = x_max - x_min;
  return area.x + (span != 0.0 ? (x - x_min) / span : 0.0) * (area.width - 1);
}

double Axes::yPx(double y) const {
  const double span = y_max - y_min;
  return area.y + area.height - 1 - (span != 0.0 ? (y - y_min) / span : 0.0) * (area.height - 1);
}

cv::Point Axes::at(double x, double y) const { return {px(xPx(x)), px(yPx(y))}; }

void axes(cv::Mat& img, const Axes& a, double x_step, double y_step, const std::string& x_label,
          const std::string& y_label, const AxesStyle& style) {
  const int left = a.area.x, right = a.area.x + a.area.width - 1, top = a.area.y,
            bottom = a.area.y + a.area.height - 1;
  const cv::Scalar grid(215, 215, 215);
  int widest = style.y_tick_label_px;
  for (double v : tickValues(std::min(a.y_min, a.y_max), std::max(a.y_min, a.y_max), y_step)) {
    const int y = px(a.yPx(v));
    if (style.grid) cv::line(img, {left, y}, {right, y}, grid, 1);
    cv::line(img, {left - 4, y}, {left, y}, kInk, 1);
    const std::string s = number(v, style.y_decimals, style.y_suffix);
    const cv::Size t = textSize(s, kTickScale);
    widest = std::max(widest, t.width);
    text(img, s, {left - 6 - t.width, y + t.height / 2}, kTickScale);
  }
  for (double v : tickValues(std::min(a.x_min, a.x_max), std::max(a.x_min, a.x_max), x_step)) {
    const int x = px(a.xPx(v));
    if (style.grid) cv::line(img, {x, top}, {x, bottom}, grid, 1);
    cv::line(img, {x, bottom}, {x, bottom + 4}, kInk, 1);
    const std::string s = number(v, style.x_decimals, style.x_suffix);
    const cv::Size t = textSize(s, kTickScale);
    text(img, s, {std::clamp(x - t.width / 2, 0, std::max(0, img.cols - t.width)), bottom + 6 + t.height},
         kTickScale);
  }
  if (style.frame) cv::rectangle(img, {left, top}, {right, bottom}, kInk, 1);
  if (!x_label.empty()) {
    const cv::Size t = textSize(x_label);
    text(img, x_label, {std::max(0, left + (a.area.width - t.width) / 2), bottom + 16 + 2 * t.height});
  }
  if (!y_label.empty()) {
    const int h = textSize(y_label).height;
    verticalText(img, y_label, {std::max(h, left - 10 - widest - h), top + a.area.height / 2});
  }
}

cv::Size legendSize(const std::vector<LegendEntry>& entries, bool horizontal) {
  int w = 0, h = 0;
  for (const auto& e : entries) {
    const int ew = kSwatchW + 4 + textSize(e.label).width;
    if (horizontal) {
      w += ew + (w > 0 ? kEntryGap : 0);
      h = kLineH;
    } else {
      w = std::max(w, ew);
      h += kLineH;
    }
  }
  return {w + 2 * kPad, h + 2 * kPad - 2};
}

cv::Rect legend(cv::Mat& img, cv::Point top_left, const std::vector<LegendEntry>& entries, bool horizontal) {
  const cv::Size size = legendSize(entries, horizontal);
  const cv::Rect box = cv::Rect(top_left, size) & cv::Rect(0, 0, img.cols, img.rows);
  if (box.area() <= 0) return box;
  cv::rectangle(img, box, kLegendPaper, cv::FILLED);
  cv::rectangle(img, box, cv::Scalar(190, 190, 190), 1);
  int x = top_left.x + kPad, y = top_left.y + kPad + kLineH / 2 - 1;
  for (const auto& e : entries) {
    swatch(img, {x, y}, e);
    text(img, e.label, {x + kSwatchW + 4, y + textSize(e.label).height / 2}, kLabelScale);
    if (horizontal)
      x += kSwatchW + 4 + textSize(e.label).width + kEntryGap;
    else
      y += kLineH;
  }
  return box;
}

void colourBar(cv::Mat& img, const cv::Rect& bar, int colormap, double v_min, double v_max, int ticks,
               const std::string& label, int decimals) {
  const cv::Rect inside = bar & cv::Rect(0, 0, img.cols, img.rows);
  if (inside != bar || bar.height < 2 || bar.width < 1) return;
  cv::Mat ramp(bar.height, 1, CV_8UC1);
  for (int y = 0; y < bar.height; ++y)
    ramp.at<std::uint8_t>(y) =
        cv::saturate_cast<std::uint8_t>(255.0 * (bar.height - 1 - y) / (bar.height - 1));
  cv::Mat colour;
  cv::applyColorMap(ramp, colour, colormap);
  cv::repeat(colour, 1, bar.width, img(bar));
  cv::rectangle(img, bar, kInk, 1);
  const int n = std::max(ticks, 2);
  int widest = 0;
  for (int k = 0; k < n; ++k) {
    const double f = static_cast<double>(k) / (n - 1);
    const int y = bar.y + bar.height - 1 - px(f * (bar.height - 1));
    cv::line(img, {bar.x + bar.width, y}, {bar.x + bar.width + 4, y}, kInk, 1);
    const std::string s = number(v_min + f * (v_max - v_min), decimals, "");
    const cv::Size t = textSize(s, kTickScale);
    widest = std::max(widest, t.width);
    text(img, s, {bar.x + bar.width + 6, y + t.height / 2}, kTickScale);
  }
  if (!label.empty()) {
    const int h = textSize(label).height;
    verticalText(img, label, {bar.x + bar.width + 12 + widest + h, bar.y + bar.height / 2});
  }
}

}  // namespace natlm::plot
