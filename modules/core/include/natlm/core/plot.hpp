#pragma once
// Drawing helpers every PNG plot of natlm uses (OpenCV, BGR8 images): a title, axes with ticks and
// labelled units, a legend with a sample of each mark, a colour bar. The plots themselves live with
// their modules (eval/plots.hpp, ring/ring_picture.hpp, demo/demo_plots.hpp); these keep them alike:
// dark ink on a light margin, the same fonts and sizes.
#include <string>
#include <vector>

#include <opencv2/core/mat.hpp>
#include <opencv2/core/types.hpp>

namespace natlm::plot {

inline const cv::Scalar kInk(30, 30, 30);             ///< text, ticks, frames
inline const cv::Scalar kPaper(255, 255, 255);        ///< margins
inline const cv::Scalar kLegendPaper(248, 248, 248);  ///< a legend's box

constexpr double kTitleScale = 0.5;  ///< font scale of titles (FONT_HERSHEY_SIMPLEX)
constexpr double kLabelScale = 0.4;  ///< axis labels and legend entries
constexpr double kTickScale = 0.35;  ///< tick labels

/// Text with its baseline's left end at `org`.
void text(cv::Mat& img, const std::string& s, cv::Point org, double scale = kLabelScale,
          const cv::Scalar& colour = kInk, int thickness = 1);
/// Width and height (above the baseline) of `s` at `scale`, pixels.
cv::Size textSize(const std::string& s, double scale = kLabelScale);
/// Text turned a quarter left (read bottom to top), centred on `centre`: a y-axis label.
void verticalText(cv::Mat& img, const std::string& s, cv::Point centre, double scale = kLabelScale,
                  const cv::Scalar& colour = kInk);
/// The plot's title, its baseline `baseline_px` from the top, starting at `x_px`.
void title(cv::Mat& img, const std::string& s, int x_px = 6, int baseline_px = 16);

/// A data area of an image and the ranges it shows: x grows to the right, y upwards.
struct Axes {
  cv::Rect area;  ///< the data area, pixels
  double x_min = 0.0, x_max = 1.0, y_min = 0.0, y_max = 1.0;
  [[nodiscard]] double xPx(double x) const;
  [[nodiscard]] double yPx(double y) const;
  [[nodiscard]] cv::Point at(double x, double y) const;
};

struct AxesStyle {
  int x_decimals = 0, y_decimals = 0;  ///< digits after the point of tick labels
  bool frame = true;                   ///< a line around the data area
  bool grid = false;                   ///< light lines at the ticks across the data area
  std::string x_suffix, y_suffix;      ///< appended to every tick label (e.g. " s")
  int y_tick_label_px = 0;             ///< at least this room left for y tick labels (the caller's own)
};

/// Ticks every `x_step` / `y_step` (<= 0: none on that axis) with their values, and the axis labels
/// (`x_label` centred under the tick labels, `y_label` turned, left of them; give the unit in them,
/// "time (s)"). Needs about 36 px under the area and 44 px left of it.
void axes(cv::Mat& img, const Axes& a, double x_step, double y_step, const std::string& x_label,
          const std::string& y_label, const AxesStyle& style = {});

/// How a legend entry shows its mark.
enum class Marker { kLine, kThickLine, kDot, kTriangle, kBar, kBox, kHatch };
struct LegendEntry {
  std::string label;
  cv::Scalar colour;
  Marker marker = Marker::kLine;
};

/// A boxed legend with its top-left corner at `top_left`, entries side by side (`horizontal`) or one
/// per line. Returns the box drawn (clipped to the image).
cv::Rect legend(cv::Mat& img, cv::Point top_left, const std::vector<LegendEntry>& entries,
                bool horizontal = true);
/// The size legend() would draw.
cv::Size legendSize(const std::vector<LegendEntry>& entries, bool horizontal = true);

/// A vertical colour bar in `bar` (cv::applyColorMap's `colormap`, `v_min` at the bottom), a tick
/// and its value at `ticks` (>= 2) evenly spaced values on its right, `label` turned beside them
/// (about 50 px right of the bar are used).
void colourBar(cv::Mat& img, const cv::Rect& bar, int colormap, double v_min, double v_max, int ticks,
               const std::string& label, int decimals = 1);

}  // namespace natlm::plot
