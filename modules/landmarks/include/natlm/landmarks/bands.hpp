#pragma once
// Edges and colour bands along the horizon (source report, appendix 8.1.1 steps 3-5).
// An edge lies between neighbouring samples whose colour differs by |dY|+|dU|+|dV| >= threshold
// (the report found 30 a good value). A run of consecutive edge samples (a thick, blurred edge)
// becomes one edge at its strongest gradient; the stretches between edges are colour bands, and
// bands narrower than a minimum width are dropped as noise.
#include <cstdint>
#include <vector>

#include "natlm/interfaces/horizon_scan.hpp"

namespace natlm::landmarks {

struct BandParams {
  double edge_threshold = 30.0;  ///< |dY|+|dU|+|dV| between neighbouring samples for an edge (report: 30)
  int min_band_px = 4;           ///< bands narrower than this many samples are noise and dropped
  bool centre_row_only = false;  ///< true: use only the band row at the horizon; false: mean over valid rows
  int max_bands = 128;           ///< capacity reserved for bands (no allocation per frame below it)
  bool normalise_gain = false;   ///< scale each scan so its median Y is 128 (exposure / lighting differences)
};

/// One edge: between samples `col` and `col + 1` of the scan.
struct Edge {
  int col = 0;              ///< left sample of the pair (columns run left to right in the image)
  float strength = 0.0f;    ///< |dY|+|dU|+|dV| at the edge
  float bearing_deg = 0.0f; ///< bearing of the edge, midway between the two samples, relative to the optical axis
};

/// A colour band between two edges (or an edge and the end of the valid scan).
struct ColourBand {
  int first_col = 0, last_col = 0;    ///< inclusive sample range
  float bearing_left_deg = 0.0f;      ///< bearing of the left boundary (larger bearing: CCW is left)
  float bearing_right_deg = 0.0f;     ///< bearing of the right boundary
  float y = 0.0f, u = 0.0f, v = 0.0f; ///< mean colour, 0..255
  bool open_left = false;             ///< true when the left boundary is the image border / invalid data, not an edge
  bool open_right = false;
  [[nodiscard]] float centreDeg() const { return 0.5f * (bearing_left_deg + bearing_right_deg); }
  [[nodiscard]] float widthDeg() const { return bearing_left_deg - bearing_right_deg; }
  [[nodiscard]] int widthPx() const { return last_col - first_col + 1; }
};

/// |dY|+|dU|+|dV| between two band colours (the report's distance).
float colourDistance(const ColourBand& a, const ColourBand& b);

/// Finds edges and bands in a horizon scan. Buffers are reserved at construction and reused,
/// so extract() allocates nothing for scans up to `max_cols` columns and `max_bands` bands.
class BandExtractor {
 public:
  explicit BandExtractor(const BandParams& params, int max_cols = 1024);
  /// Fills `bands` (cleared first, capacity reused). Returns the number of bands.
  int extract(const HorizonScan& scan, std::vector<ColourBand>& bands);
  /// Edges found by the last extract(), after thick-edge suppression (before band-width filtering).
  [[nodiscard]] const std::vector<Edge>& edges() const { return edges_; }
  [[nodiscard]] const BandParams& params() const { return params_; }

 private:
  void profile(const HorizonScan& scan);
  void findEdges(const HorizonScan& scan);
  BandParams params_;
  std::vector<float> py_, pu_, pv_;  // per-column colour profile
  std::vector<std::uint8_t> pvalid_;
  std::vector<float> scratch_;       // median of Y for the gain normalisation
  std::vector<float> grad_;          // gradient between column c and c+1; < 0 where undefined
  std::vector<Edge> edges_;
};

}  // namespace natlm::landmarks
