// The picture of a ring (ring_picture.hpp), drawn with OpenCV.
#include "natlm/ring/ring_picture.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>

#include <opencv2/imgproc.hpp>

#include "natlm/core/angles.hpp"
#include "natlm/core/plot.hpp"
#include "natlm/horizon/yuv.hpp"

namespace natlm::ring {
namespace {

constexpr int kTitleH = 20, kTickH = 18, kStabilityH = 30, kDistanceH = 40, kGapPx = 6, kAxisLabelH = 18,
              kLegendH = 28;
const cv::Scalar kText(30, 30, 30);
const cv::Vec3b kGap(40, 40, 220);

std::size_t sz(int i) { return static_cast<std::size_t>(i); }

cv::Vec3b bgrOf(float y, float u, float v) {
  float b = 0, g = 0, r = 0;
  horizon::yuvToBgr({y, u, v}, b, g, r);
  auto c = [](float x) { return cv::saturate_cast<std::uint8_t>(std::lround(x)); };
  return {c(b), c(g), c(r)};
}

void label(cv::Mat& img, const std::string& text, int x, int y) {
  int base = 0;
  const cv::Size t = cv::getTextSize(text, cv::FONT_HERSHEY_SIMPLEX, 0.4, 1, &base);
  cv::rectangle(img, {x - 1, y - t.height - 1}, {x + t.width + 1, y + base}, cv::Scalar(245, 245, 245),
                cv::FILLED);
  cv::putText(img, text, {x, y}, cv::FONT_HERSHEY_SIMPLEX, 0.4, kText, 1, cv::LINE_AA);
}

int binAt(const Ring& ring, double deg) {
  return std::clamp(static_cast<int>(std::floor(wrap360(deg) / ring.resolution_deg)), 0, ring.bins - 1);
}

// Rows [y0, y0 + h) of img: column x shows bin binOf[x] of every ring row, gaps hatched.
void drawBand(const Ring& ring, const std::vector<int>& binOf, cv::Mat& img, int y0, int h) {
  for (int yy = 0; yy < h; ++yy) {
    const int r = std::min(ring.rows - 1, yy * ring.rows / h);
    auto* px = img.ptr<cv::Vec3b>(y0 + yy);
    for (std::size_t x = 0; x < binOf.size(); ++x) {
      const std::size_t i = ring.at(r, binOf[x]);
      px[x] = bgrOf(ring.y[i], ring.u[i], ring.v[i]);
      // Gaps: interpolated, not recorded; hatched so that the fill is not mistaken for data.
      if (!ring.valid(binOf[x]) && ((static_cast<int>(x) + yy) / kGapPx) % 2 == 0) px[x] = kGap;
    }
  }
}

}  // namespace

cv::Mat renderRingView(const Ring& ring, const std::vector<double>& bearing_deg, int height_px) {
  requireUsableRing(ring, "renderRingView");
  if (bearing_deg.empty() || height_px < 1 || height_px > 2000)
    throw std::invalid_argument("renderRingView: no bearings, or a height outside [1, 2000]");
  std::vector<int> binOf(bearing_deg.size());
  for (std::size_t x = 0; x < bearing_deg.size(); ++x) binOf[x] = binAt(ring, bearing_deg[x]);
  cv::Mat img(height_px, static_cast<int>(bearing_deg.size()), CV_8UC3);
  drawBand(ring, binOf, img, 0, height_px);
  return img;
}

int ringPictureColumn(double deg, const RingPictureStyle& style) {
  const int w = 360 * style.px_per_deg;
  return std::clamp(static_cast<int>(std::floor((360.0 - wrap360(deg)) * style.px_per_deg)), 0, w - 1);
}

cv::Mat renderRingPicture(const Ring& ring, const RingPictureStyle& style) {
  requireUsableRing(ring, "renderRingPicture");
  if (style.px_per_deg < 1 || style.px_per_deg > 40 || style.band_height_px < 8 ||
      style.band_height_px > 2000)
    throw std::invalid_argument(
        "renderRingPicture: px_per_deg must be in [1, 40], band_height_px in [8, 2000]");
  const int w = 360 * style.px_per_deg, bandH = style.band_height_px;
  const bool distances = ring.distance_m.size() == sz(ring.bins);
  const bool stability = ring.stability.size() == sz(ring.bins);
  const int y0 = kTitleH, yTicks = y0 + bandH, yStab = yTicks + kTickH, yDist = yStab + kStabilityH + 4;
  const int yAxisLabel = yDist + (distances ? kDistanceH + kTickH : 0), yLegend = yAxisLabel + kAxisLabelH;
  const int h = yLegend + kLegendH;
  cv::Mat img(h, w, CV_8UC3, cv::Scalar(245, 245, 245));

  // Bin shown at each column: the bearing at the column's centre.
  std::vector<int> binOf(sz(w));
  for (int x = 0; x < w; ++x) binOf[sz(x)] = binAt(ring, 360.0 - (x + 0.5) / style.px_per_deg);
  drawBand(ring, binOf, img, y0, bandH);
  int gapBins = 0;
  for (int k = 0; k < ring.bins; ++k) gapBins += ring.valid(k) ? 0 : 1;
  double meanStability = 0.0;
  if (stability)
    for (float s : ring.stability) meanStability += static_cast<double>(s) / ring.bins;
  char title[200];
  std::snprintf(title, sizeof title, "ring: %d bins of %.3f deg, %d rows; gaps %.1f deg; mean stability %.2f",
                ring.bins, ring.resolution_deg, ring.rows, gapBins * ring.resolution_deg, meanStability);
  plot::title(img, title, 4, 15);

  // Ticks every 30 degrees, under the panorama and the distance panel.
  auto ticks = [&](int yTop, int yLine) {
    for (int deg = 0; deg < 360; deg += 30) {
      const int x = ringPictureColumn(deg, style);
      cv::line(img, {x, yTop}, {x, yLine}, kText, 1);
      char t[8];
      std::snprintf(t, sizeof t, "%d", deg);
      label(img, t, std::clamp(x - 10, 0, w - 24), yLine + 12);
    }
  };
  ticks(yTicks, yTicks + 4);

  if (stability) {
    for (int x = 0; x < w; ++x) {
      const float s = std::clamp(ring.stability[sz(binOf[sz(x)])], 0.0f, 1.0f);
      const int bar = static_cast<int>(std::lround(s * (kStabilityH - 2)));
      const cv::Scalar c(40, 200 * s + 20, 220 * (1.0f - s) + 20);
      cv::line(img, {x, yStab + kStabilityH - 1}, {x, yStab + kStabilityH - 1 - bar}, c, 1);
    }
    label(img, "stability 0..1", 4, yStab + 11);
  }
  if (distances) {
    float dmax = 0.0f;
    for (float d : ring.distance_m) dmax = std::max(dmax, std::isfinite(d) ? d : 0.0f);
    if (dmax > 0.0f) {
      for (int x = 0; x < w; ++x) {
        const float d = ring.distance_m[sz(binOf[sz(x)])];
        if (!(d > 0.0f) || !std::isfinite(d)) continue;  // unknown distance: left blank
        const int yy = yDist + kDistanceH - 1 - static_cast<int>(std::lround(d / dmax * (kDistanceH - 2)));
        img.at<cv::Vec3b>(yy, x) = cv::Vec3b(160, 60, 20);
      }
      char t[64];
      std::snprintf(t, sizeof t, "distance 0..%.1f m", static_cast<double>(dmax));
      label(img, t, 4, yDist + 11);
    }
    ticks(yDist + kDistanceH, yDist + kDistanceH + 4);
  }
  plot::text(img, "bearing from the centre spot (deg, counter-clockwise from +x; 360 at the left)",
             {4, yAxisLabel + 13});
  std::vector<plot::LegendEntry> legend{
      {"gap (no frame: interpolated)", cv::Scalar(kGap[0], kGap[1], kGap[2]), plot::Marker::kHatch}};
  if (stability) {
    legend.push_back({"stability 1 (frames agree)", cv::Scalar(40, 220, 20), plot::Marker::kBar});
    legend.push_back({"stability 0", cv::Scalar(40, 20, 240), plot::Marker::kBar});
  }
  if (distances) legend.push_back({"distance (m)", cv::Scalar(160, 60, 20), plot::Marker::kDot});
  plot::legend(img, {4, yLegend + 2}, legend);
  return img;
}

}  // namespace natlm::ring
