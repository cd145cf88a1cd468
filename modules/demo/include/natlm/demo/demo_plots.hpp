#pragma once
// The demo's PNG plots (OpenCV): true and estimated paths on the field, one colour per robot; and
// one robot's heading likelihood against time as a heat map (time x bins, the true centre-heading
// drawn over it), the picture of source report section 4.3's distributions over a whole match.
#include <string>
#include <vector>

#include <opencv2/core/mat.hpp>

#include "natlm/dataset/dataset.hpp"
#include "natlm/eval/results_io.hpp"
#include "natlm/sim/world.hpp"

namespace natlm::demo {

/// Field (lines, centre circle) with each robot's true path (solid, broken at kidnaps) and its
/// estimates (dots, lighter). BGR8.
cv::Mat renderPathsPlot(const dataset::Dataset& ds, const std::vector<eval::PoseRecord>& poses,
                        const sim::FieldSpec& field, double px_per_m);

/// The survey map (survey_map.csv, survey.hpp) in the room around the field: the true distances of
/// the surroundings from the centre (`surroundings_csv`, dataset-format.md; grey), the map's ring
/// distances (orange), its landmarks (white dots, larger with more support) and the survey poses
/// (cyan). BGR8. Throws InputError naming a file that is missing or malformed.
cv::Mat renderSurveyPlot(const std::string& survey_csv, const std::string& surroundings_csv,
                         const sim::FieldSpec& field, double px_per_m);

/// Reads heading_r<R>.f32 (robot_process.hpp) and draws it: x = time, y = centre-heading 0..360
/// (0 at the bottom), colour = likelihood relative to the frame's peak; cyan dots = truth. Throws
/// InputError naming the file when it is missing, truncated or empty.
cv::Mat renderHeadingHeatmap(const std::string& path, double seconds);

}  // namespace natlm::demo
