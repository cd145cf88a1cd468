#pragma once
// Ring: the 360-degree ring of horizon pixels recorded on the centre spot (source report, 3.1 and 4.1).
// Bin k holds the colour seen from the field centre at bearing k * resolution_deg (CCW from +x).
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "natlm/interfaces/horizon_scan.hpp"

namespace natlm::ring {

struct Ring {
  double resolution_deg = 0.25;
  int bins = 0;
  int rows = 1;  ///< band rows kept per bin (row r at row_offset_px[r] from the horizon)
  std::vector<float> row_offset_px;
  std::vector<float> y, u, v;     ///< [rows*bins], index r * bins + k; 0..255
  std::vector<float> weight;      ///< [bins] how much calibration data fell in the bin (0 = gap)
  std::vector<float> stability;   ///< [bins] 0..1, agreement between overlapping frames (1 = stable)
  std::vector<float> distance_m;  ///< [bins] distance of the surroundings from the centre; empty = unknown

  [[nodiscard]] std::size_t at(int r, int k) const {
    return static_cast<std::size_t>(r) * static_cast<std::size_t>(bins) + static_cast<std::size_t>(k);
  }
  [[nodiscard]] bool valid(int k) const { return weight[static_cast<std::size_t>(k)] > 0.0f; }
  /// Index of the band row closest to the horizon (offset 0).
  [[nodiscard]] int centreRow() const { return rows / 2; }
};

/// One calibration view: a scan with the heading of the optical axis it was taken at.
struct CalibrationView {
  const HorizonScan* scan = nullptr;
  double heading_deg = 0.0;
  /// Photometric correction applied while stitching (view_alignment.hpp): Y / y_gain, U - u_offset,
  /// V - v_offset, so that frames taken at another exposure or white balance agree at the seams.
  double y_gain = 1.0, u_offset = 0.0, v_offset = 0.0;
  /// Where the view's horizon lies below its kinematic line, in the scan's row units (view_alignment.hpp
  /// measures it from the overlaps): the ring's row at offset o takes the view's band at o + horizon_px.
  double horizon_px = 0.0;
};

struct RingBuildReport {
  int gap_bins = 0;  ///< bins that no frame covered (filled by interpolation, weight 0)
  double largest_gap_deg = 0.0;
  double mean_overlap_disagreement = 0.0;  ///< mean |dY|+|dU|+|dV| where frames overlap
};

/// Stitches calibration views into a ring at `resolution_deg`, averaging where frames overlap.
Ring buildRing(const std::vector<CalibrationView>& views, double resolution_deg,
               RingBuildReport* report = nullptr);

/// Empty when a band of `band_rows` rows `row_spacing_px` apart (the horizon sampler's) covers the
/// rows the ring was recorded with; else a message saying what differs. A ring recorded with a
/// taller band than the one sampled now cannot be matched (its outer template rows fall outside).
std::string bandMismatch(const Ring& ring, int band_rows, double row_spacing_px);

/// What makes a ring unusable, with the field it is in.
struct RingProblem {
  std::string field, message;
};
/// The first problem of `ring`: no bins or rows, bins * resolution_deg not 360, an array whose size
/// does not match bins and rows, a non-finite value, a negative weight or distance. Nothing when the
/// ring can be matched and saved. `stability` and `distance_m` may be empty (unknown). Every
/// estimator's prepare() and saveRing() check this; a ring from loadRing() always passes.
std::optional<RingProblem> findRingProblem(const Ring& ring);
/// Throws std::invalid_argument "<who>: the ring's <field> <problem>" when findRingProblem finds one.
void requireUsableRing(const Ring& ring, std::string_view who);

/// Saves as OpenCV FileStorage YAML (or .yml.gz / .json by extension; .xml is refused). Throws
/// InputError naming the array whose size does not match `bins` and `rows` (nothing is written
/// then); an empty `stability` is saved as 1 (stable) in every bin.
void saveRing(const Ring& ring, const std::string& path);
/// Loads a ring; throws InputError naming the file and the field for a corrupt, truncated or
/// inconsistent file (sizes that do not match `bins`, non-finite values, unknown version).
Ring loadRing(const std::string& path);
/// loadRing from a ring file's text (YAML or JSON, read by libyaml; XML is refused; not gzip);
/// `origin` names it in errors, with the line where it can.
Ring parseRing(const std::string& text, const std::string& origin);

}  // namespace natlm::ring
