#pragma once
// Plots like the source report's Figures 2 and 3 (section 4.3): the frame with its kinematic horizon,
// under it each method's distribution over 0..360 deg with the truth (red) and the argmax (green);
// and a summary: the argmax error histogram and the reliability diagram. Every panel has a title, its
// axes with their units and a legend of its marks (natlm/core/plot.hpp). Drawn with OpenCV.
#include <string>
#include <vector>

#include <opencv2/core/mat.hpp>

#include "natlm/dataset/dataset.hpp"
#include "natlm/eval/heading_scoring.hpp"
#include "natlm/eval/results_io.hpp"
#include "natlm/ring/ring.hpp"

namespace natlm::eval {

struct PlotStyle {
  int width_px = 720;       ///< width of every plot, pixels
  int panel_height_px = 190;  ///< height of one method's distribution panel (title, legend, axes), pixels
};

/// The image (scaled to the plot width) with the horizon line, then one panel per entry of `scores`
/// that has a result for `frame`. With a `ring`, strips of the ring as the centre spot sees it over
/// the camera's columns (scale 1, no parallax): under the image at the true centre-heading, under
/// each panel at that method's argmax, so a miss shows what the view was taken for. An image that
/// cannot be read is replaced by a grey box and `warning` set (the plot is still useful). BGR8.
cv::Mat renderFramePlot(const dataset::Dataset& ds, const dataset::FrameRecord& frame,
                        const ResultsFile& results, const std::vector<HeadingScores>& scores,
                        std::string& warning, const PlotStyle& style = {}, const ring::Ring* ring = nullptr);

/// Left: histogram of the argmax error (5 deg bins over 0..180) per method; right: reliability diagram
/// (mean mass within 5 deg of the argmax vs observed hit rate per calibration bin). BGR8.
cv::Mat renderSummaryPlot(const std::vector<HeadingScores>& scores, const PlotStyle& style = {});

/// The frames to plot: the first `k` of frames.csv that at least one of `scores` scored or described
/// (a frame without ground truth is plotted without the truth, and with the ring at the second mode).
std::vector<const dataset::FrameRecord*> framesToPlot(const dataset::Dataset& ds,
                                                      const std::vector<HeadingScores>& scores, int k);

/// The frames the first of `scores` misses at the global maximum, the most confident first (the
/// misses that cost the most confident half), at most `k`.
std::vector<const dataset::FrameRecord*> missesToPlot(const dataset::Dataset& ds,
                                                      const std::vector<HeadingScores>& scores, int k);

/// A file name for a frame's plot: "<index>_<image stem, [A-Za-z0-9_-] only>.png".
std::string framePlotName(int index, const std::string& image);

/// Writes `img` as PNG (dataset::writePng); throws InputError naming the path on failure.
using dataset::writePng;

}  // namespace natlm::eval
