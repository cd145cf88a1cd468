// Frame and summary plots (source report section 4.3, Figures 2 and 3). OpenCV drawing only.
#include "natlm/eval/plots.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iterator>
#include <limits>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "natlm/core/angles.hpp"
#include "natlm/core/error.hpp"
#include "natlm/core/plot.hpp"
#include "natlm/ring/ring_picture.hpp"

namespace natlm::eval {
namespace {

const cv::Scalar kWhite(255, 255, 255), kBlack(0, 0, 0), kGrey(170, 170, 170), kLight(235, 235, 235);
const cv::Scalar kRed(0, 0, 220), kGreen(0, 160, 0), kBar(150, 90, 30), kYellow(0, 220, 255);
const cv::Scalar kPalette[] = {{180, 100, 30}, {30, 140, 230}, {60, 160, 60},
                               {160, 60, 160}, {40, 40, 200},  {120, 120, 0}};
// A distribution panel's margins around its data area, pixels (title and legend above, axes left and under).
// The frame plot's title strip over the image, pixels.
constexpr int kFrameTitleH = 28;
constexpr int kPanelLeft = 58, kPanelRight = 10, kPanelTop = 52, kPanelBottom = 38;

cv::Point pt(double x, double y) {
  return {static_cast<int>(std::lround(x)), static_cast<int>(std::lround(y))};
}

void text(cv::Mat& img, const std::string& s, double x, double y, double scale = 0.4,
          const cv::Scalar& c = kBlack, int thick = 1) {
  cv::putText(img, s, pt(x, y), cv::FONT_HERSHEY_SIMPLEX, scale, c, thick, cv::LINE_AA);
}

// The frame's score, or its description when it has no ground truth (truth_deg NaN).
const FrameScore* findFrame(const HeadingScores& s, const std::string& image) {
  for (const auto& f : s.frames)
    if (f.image == image) return &f;
  for (const auto& f : s.unscored)
    if (f.image == image) return &f;
  return nullptr;
}

// The runner-up: the local maximum at least 15 deg from the argmax with the most mass within 5 deg
// of it, if that is at least 5% (a frame without ground truth shows the ring there too). NaN: none.
double secondModeDeg(const std::vector<double>& p, double argmax_deg) {
  double best = std::numeric_limits<double>::quiet_NaN(), bestMass = 0.05;
  for (double m : localMaximaDeg(p)) {
    if (angularDistance(m, argmax_deg) < 15.0) continue;
    const double mass = massWithinDeg(p, m, kHitToleranceDeg);
    if (mass >= bestMass) {
      bestMass = mass;
      best = m;
    }
  }
  return best;
}

// One method's distribution over 0..360 deg: bars, truth, argmax, axes, legend, title.
cv::Mat panel(const std::vector<double>& p, const FrameScore& f, const std::string& method,
              const PlotStyle& st) {
  cv::Mat img(st.panel_height_px, st.width_px, CV_8UC3, kWhite);
  const double left = kPanelLeft, right = st.width_px - kPanelRight, top = kPanelTop,
               bottom = st.panel_height_px - kPanelBottom;
  const double w = right - left, h = bottom - top;
  auto xOf = [&](double deg) { return left + deg / 360.0 * w; };
  const double pmax = std::max(*std::max_element(p.begin(), p.end()), 1e-300);
  cv::rectangle(img, pt(left, top), pt(right, bottom), kLight, cv::FILLED);
  for (int d = 0; d <= 360; d += 45) cv::line(img, pt(xOf(d), top), pt(xOf(d), bottom), kWhite, 1);
  const double binDeg = 360.0 / static_cast<double>(p.size());
  for (std::size_t k = 0; k < p.size(); ++k) {
    const double c = binCentreDeg(k, p.size());
    const double x0 = std::max(xOf(c - binDeg / 2), left), x1 = std::min(xOf(c + binDeg / 2), right);
    const double y = bottom - p[k] / pmax * h;
    if (p[k] > 0.0) cv::rectangle(img, pt(x0, y), pt(std::max(x1 - 1, x0), bottom), kBar, cv::FILLED);
    if (k == 0) {  // bin 0 straddles 0/360: draw its other half at the right edge
      cv::rectangle(img, pt(xOf(360 - binDeg / 2), y), pt(right, bottom), kBar, cv::FILLED);
    }
  }
  const bool truth = std::isfinite(f.truth_deg);
  if (truth) cv::line(img, pt(xOf(f.truth_deg), top), pt(xOf(f.truth_deg), bottom), kRed, 2);
  const double ax = xOf(f.argmax_deg);
  const std::vector<cv::Point> tri{pt(ax - 5, top - 9), pt(ax + 5, top - 9), pt(ax, top)};
  cv::fillConvexPoly(img, tri, kGreen, cv::LINE_AA);
  // (the data area's width in pixels is right - left + 1: Axes maps 360 deg onto `right` exactly)
  const plot::Axes axes{cv::Rect(pt(left, top), pt(right + 1, bottom + 1)), 0.0, 360.0, 0.0, pmax};
  plot::AxesStyle axes_style;
  axes_style.y_decimals = 3;
  plot::axes(img, axes, 45.0, pmax / 2, "centre-heading (deg)", "p per bin", axes_style);
  const char* verdict = f.global_hit ? "global HIT" : f.local_hit ? "local hit" : "miss";
  char title[160];
  if (truth)
    std::snprintf(title, sizeof title, "%s: %s  (argmax %.0f, truth %.1f, err %.1f deg)", method.c_str(),
                  verdict, f.argmax_deg, f.truth_deg, f.error_deg);
  else
    std::snprintf(title, sizeof title,
                  "%s: argmax %.0f deg, %.0f%% of the mass within 5 deg (no ground truth)", method.c_str(),
                  f.argmax_deg, 100.0 * f.mass_near_peak);
  text(img, title, left, 14, 0.45,
       !truth         ? kBlack
       : f.global_hit ? kGreen
       : f.local_hit  ? cv::Scalar(0, 120, 200)
                      : kRed,
       1);
  std::vector<plot::LegendEntry> legend{{"likelihood", kBar, plot::Marker::kBar}};
  if (truth) legend.push_back({"truth", kRed, plot::Marker::kThickLine});
  legend.push_back({"argmax", kGreen, plot::Marker::kTriangle});
  plot::legend(img, {static_cast<int>(right) - plot::legendSize(legend).width, 16}, legend);
  return img;
}

// The ring over the camera's columns at centre-heading `heading_deg` (plot column x is image column
// (x + 0.5) / scale - 0.5), under a one-line caption.
cv::Mat ringStrip(const ring::Ring& ring, const dataset::Dataset& ds, double scale, double heading_deg,
                  const std::string& caption, const PlotStyle& st) {
  constexpr int kCaptionH = 16, kStripH = 36;
  std::vector<double> bearings(static_cast<std::size_t>(st.width_px));
  const double fx = ds.camera.fx > 0 ? ds.camera.fx : 1.0;
  for (int x = 0; x < st.width_px; ++x)
    bearings[static_cast<std::size_t>(x)] =
        heading_deg + std::atan2(ds.camera.cx - ((x + 0.5) / scale - 0.5), fx) * kDegPerRad;
  cv::Mat out(kCaptionH + kStripH, st.width_px, CV_8UC3, kWhite);
  ring::renderRingView(ring, bearings, kStripH).copyTo(out(cv::Rect(0, kCaptionH, st.width_px, kStripH)));
  text(out, caption, 6, 12, 0.38, kBlack);
  return out;
}

}  // namespace

std::vector<const dataset::FrameRecord*> missesToPlot(const dataset::Dataset& ds,
                                                      const std::vector<HeadingScores>& scores, int k) {
  std::vector<const dataset::FrameRecord*> out;
  if (scores.empty()) return out;
  std::vector<const FrameScore*> misses;
  for (const auto& f : scores.front().frames)
    if (!f.global_hit) misses.push_back(&f);
  std::stable_sort(misses.begin(), misses.end(),
                   [](const FrameScore* a, const FrameScore* b) { return a->confidence > b->confidence; });
  for (const FrameScore* m : misses) {
    if (static_cast<int>(out.size()) >= k) break;
    for (const auto& fr : ds.frames)
      if (fr.image == m->image) {
        out.push_back(&fr);
        break;
      }
  }
  return out;
}

std::string framePlotName(int index, const std::string& image) {
  std::string stem = std::filesystem::path(image).stem().string();
  for (char& c : stem)
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '_' && c != '-') c = '_';
  char buf[16];
  std::snprintf(buf, sizeof buf, "%03d_", index);
  return buf + stem + ".png";
}

std::vector<const dataset::FrameRecord*> framesToPlot(const dataset::Dataset& ds,
                                                      const std::vector<HeadingScores>& scores, int k) {
  std::vector<const dataset::FrameRecord*> out;
  for (const auto& fr : ds.frames) {
    if (static_cast<int>(out.size()) >= k) break;
    for (const auto& s : scores)
      if (findFrame(s, fr.image)) {
        out.push_back(&fr);
        break;
      }
  }
  return out;
}

cv::Mat renderFramePlot(const dataset::Dataset& ds, const dataset::FrameRecord& frame,
                        const ResultsFile& results, const std::vector<HeadingScores>& scores,
                        std::string& warning, const PlotStyle& st, const ring::Ring* ring) {
  warning.clear();
  const int camW = std::max(ds.camera.width, 1), camH = std::max(ds.camera.height, 1);
  const double scale = static_cast<double>(st.width_px) / camW;
  const int imgH = static_cast<int>(std::lround(camH * scale));
  cv::Mat top(imgH + kFrameTitleH, st.width_px, CV_8UC3, kWhite);
  cv::Mat view = top(cv::Rect(0, kFrameTitleH, st.width_px, imgH));
  try {
    const cv::Mat img = dataset::loadImage(ds, frame.image, frame.line, "frames.csv");
    cv::resize(img, view, view.size(), 0, 0, cv::INTER_NEAREST);
  } catch (const InputError& e) {
    view.setTo(kGrey);
    text(view, "image not available", 10, 30, 0.6);
    warning = e.what();
  }
  // The kinematic horizon, extended across the image.
  const auto& hl = frame.horizon;
  if (std::fabs(hl.u1 - hl.u0) > 1e-9) {
    const double slope = (hl.v1 - hl.v0) / (hl.u1 - hl.u0);
    const double vl = hl.v0 - slope * hl.u0, vr = hl.v0 + slope * (camW - 1 - hl.u0);
    cv::line(view, pt(0, vl * scale), pt(st.width_px - 1, vr * scale), kYellow, 1, cv::LINE_AA);
  }
  // The detector's occluder boxes (frames.csv occluders column): the band inside them was ignored.
  for (const ImageBox& b : frame.occluders)
    cv::rectangle(view, pt(b.u0 * scale, b.v0 * scale), pt((b.u1 + 1) * scale - 1, (b.v1 + 1) * scale - 1),
                  kRed, 1);
  plot::title(top, frame.image, 6, 18);
  std::vector<plot::LegendEntry> legend{{"kinematic horizon", kYellow, plot::Marker::kThickLine}};
  if (!frame.occluders.empty()) legend.push_back({"occluder boxes (ignored)", kRed, plot::Marker::kBox});
  plot::legend(top, {st.width_px - 4 - plot::legendSize(legend).width, 2}, legend);
  std::vector<cv::Mat> parts{top};
  char caption[160];
  bool truthShown = false;
  for (const auto& s : scores) {
    const FrameScore* f = findFrame(s, frame.image);
    if (!f) continue;
    if (ring && !truthShown && std::isfinite(f->truth_deg)) {
      std::snprintf(caption, sizeof caption, "the ring at the truth, %.1f deg (as the centre spot sees it)",
                    f->truth_deg);
      parts.push_back(ringStrip(*ring, ds, scale, f->truth_deg, caption, st));
      truthShown = true;
    }
    parts.push_back(panel(results.records[f->record].likelihood, *f, s.method, st));
    if (ring) {
      std::snprintf(caption, sizeof caption, "the ring at %s's argmax, %.0f deg", s.method.c_str(),
                    f->argmax_deg);
      parts.push_back(ringStrip(*ring, ds, scale, f->argmax_deg, caption, st));
      // Without a truth to compare with, the runner-up too: which of the two does the view look like?
      if (const double second = secondModeDeg(results.records[f->record].likelihood, f->argmax_deg);
          !std::isfinite(f->truth_deg) && std::isfinite(second)) {
        std::snprintf(caption, sizeof caption, "the ring at %s's second mode, %.0f deg", s.method.c_str(),
                      second);
        parts.push_back(ringStrip(*ring, ds, scale, second, caption, st));
      }
    }
  }
  cv::Mat out;
  cv::vconcat(parts, out);
  return out;
}

cv::Mat renderSummaryPlot(const std::vector<HeadingScores>& scores, const PlotStyle& st) {
  const int half = std::max(st.width_px / 2, 480), H = 360;
  cv::Mat img(H, 2 * half, CV_8UC3, kWhite);
  // Left: argmax error histogram, 5 deg bins over 0..180, as one line per method (share of frames).
  constexpr int kBins = 36;
  const double l = 58, r = half - 12.0, t = 30, b = H - 44.0;
  std::vector<std::vector<double>> share(scores.size(), std::vector<double>(kBins, 0.0));
  double smax = 1e-9;
  for (std::size_t m = 0; m < scores.size(); ++m) {
    for (const auto& f : scores[m].frames)
      share[m][static_cast<std::size_t>(std::clamp(static_cast<int>(f.error_deg / 5.0), 0, kBins - 1))] +=
          1.0;
    for (double& v : share[m]) {
      v /= std::max<double>(1.0, static_cast<double>(scores[m].frames.size()));
      smax = std::max(smax, v);
    }
  }
  cv::rectangle(img, pt(l, t), pt(r, b), kLight, cv::FILLED);
  std::vector<plot::LegendEntry> lines, dots;
  for (std::size_t m = 0; m < scores.size(); ++m) {
    const cv::Scalar c = kPalette[m % std::size(kPalette)];
    for (int k = 0; k < kBins; ++k) {
      const double x0 = l + k * (r - l) / kBins, x1 = l + (k + 1) * (r - l) / kBins;
      // Square-root scale: the first bins of a good method would flatten everything else.
      auto yOf = [&](int bin) {
        return b - std::sqrt(share[m][static_cast<std::size_t>(bin)] / smax) * (b - t);
      };
      const double y = yOf(k);
      cv::line(img, pt(x0, y), pt(x1, y), c, 2);
      if (k + 1 < kBins) cv::line(img, pt(x1, y), pt(x1, yOf(k + 1)), c, 1);
    }
    lines.push_back({scores[m].method, c, plot::Marker::kThickLine});
    dots.push_back({scores[m].method, c, plot::Marker::kDot});
  }
  // (y ticks on the square-root scale: the share at 1/4 and all of the largest)
  const plot::Axes hist{cv::Rect(pt(l, t), pt(r + 1, b + 1)), 0.0, 180.0, 0.0, 1.0};
  plot::AxesStyle hist_style;
  hist_style.y_tick_label_px = 26;
  plot::axes(img, hist, 45.0, 0.0, "argmax error (deg)", "share per 5 deg (sqrt)", hist_style);
  for (const double f : {0.0, 0.25, 1.0}) {
    char v[32];
    std::snprintf(v, sizeof v, "%.2f", f * smax);
    const int y = static_cast<int>(std::lround(hist.yPx(std::sqrt(f))));
    cv::line(img, pt(l - 4, y), pt(l, y), kBlack);
    text(img, v, l - 6 - plot::textSize(v, plot::kTickScale).width, y + 4, plot::kTickScale);
  }
  plot::title(img, "argmax error histogram", static_cast<int>(l), 20);
  if (!lines.empty())
    plot::legend(img,
                 {static_cast<int>(r) - plot::legendSize(lines, false).width - 4, static_cast<int>(t) + 4},
                 lines, false);
  // Right: reliability diagram over [0,1] x [0,1] with the diagonal.
  const double L = half + 58.0, R = 2 * half - 12.0, T = 30, B = H - 44.0;
  cv::rectangle(img, pt(L, T), pt(R, B), kLight, cv::FILLED);
  cv::line(img, pt(L, B), pt(R, T), kGrey, 1, cv::LINE_AA);
  const plot::Axes rel{cv::Rect(pt(L, T), pt(R + 1, B + 1)), 0.0, 1.0, 0.0, 1.0};
  plot::AxesStyle rel_style;
  rel_style.x_decimals = rel_style.y_decimals = 1;
  plot::axes(img, rel, 0.2, 0.2, "predicted: mass within 5 deg of the argmax", "observed hit rate",
             rel_style);
  for (std::size_t m = 0; m < scores.size(); ++m) {
    const cv::Scalar c = kPalette[m % std::size(kPalette)];
    cv::Point prev(-1, -1);
    for (const auto& cb : scores[m].calibration) {
      if (!cb.frames) continue;
      const cv::Point q = pt(L + cb.mean_predicted * (R - L), B - cb.hit_rate * (B - T));
      if (prev.x >= 0) cv::line(img, prev, q, c, 1, cv::LINE_AA);
      cv::circle(img, q, 2 + static_cast<int>(std::min<std::size_t>(cb.frames, 40) / 8), c, cv::FILLED,
                 cv::LINE_AA);
      prev = q;
    }
  }
  plot::title(img, "reliability (dot size: frames per bin)", static_cast<int>(L), 20);
  dots.push_back({"calibrated (diagonal)", kGrey, plot::Marker::kLine});
  plot::legend(img, {static_cast<int>(L) + 4, static_cast<int>(T) + 4}, dots, false);
  // Nothing scored (a venue's recording): say so where the curves would be.
  const bool scored =
      std::any_of(scores.begin(), scores.end(), [](const HeadingScores& s) { return !s.frames.empty(); });
  if (!scored)
    for (const double x : {l + 10, L + 10}) {
      text(img, "no frame with ground truth: nothing to score", x, 0.5 * (t + b) - 8, 0.45, kRed);
      text(img, "(the frame plots and the table's last part say what each method found)", x,
           0.5 * (t + b) + 12, 0.36);
    }
  return img;
}

}  // namespace natlm::eval
