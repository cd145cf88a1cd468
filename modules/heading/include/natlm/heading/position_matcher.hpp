#pragma once
// PositionMatcher: the "default" method. With a ring that does not know distances it is the
// HorizonMatcher. With a ring that knows them (Ring::distance_m, from triangulated landmarks or a
// survey), parallax is no longer searched for but predicted: for each of a grid of field positions the
// ring is warped into the panorama a robot there would see (every surroundings point moved to its
// bearing from that position, magnified vertically by how much nearer it is, nearer surfaces hiding
// farther ones), a HorizonMatcher with only small residual magnifications matches the view against
// each panorama, and the best score of every heading is mapped to the centre-heading its optical
// axis meets (docs/heading.md, "A ring that knows distances").
#include <memory>
#include <vector>

#include "natlm/heading/horizon_matcher.hpp"

namespace natlm::heading {

class PositionMatcher final : public Estimator {
 public:
  struct Params {
    HorizonMatcher::Params plain;   ///< without distances: the whole estimator
    HorizonMatcher::Params warped;  ///< against each position's panorama (scales near 1)
    double spacing_m = 1.5;         ///< grid of hypothesised positions, metres apart (0: never warp)
    double half_length_m = 4.5;     ///< grid extent along x, metres from the centre
    double half_width_m = 3.0;      ///< grid extent along y, metres from the centre
    double min_clearance_m = 0.5;   ///< positions nearer the surroundings than this are skipped, m
    double min_coverage = 0.8;      ///< share of ring bins with a distance needed to warp
    int keep_positions =
        0;  ///< >0: only the best this many positions on a horizon-row look are matched fully
  };
  explicit PositionMatcher(const Params& p);
  [[nodiscard]] std::string_view name() const override { return "default"; }
  void prepare(const ring::Ring& ring) override;
  void estimate(const HorizonScan& scan, HeadingLikelihood& out) override;
  void setRowFocalPx(double focal_px) override;
  /// Hypothesised positions in use (empty: the ring knows no distances, the plain matcher runs).
  [[nodiscard]] const std::vector<std::pair<double, double>>& positions() const { return positions_; }

 private:
  struct Position {
    std::unique_ptr<HorizonMatcher> matcher;
    std::vector<int> centre_bin;  // [work bin of the robot's heading] -> work bin of the centre-heading
  };
  Params p_;
  HorizonMatcher plain_;
  std::vector<Position> at_;
  std::vector<std::pair<double, double>> positions_;
  std::vector<double> best_;
  std::vector<std::pair<double, std::size_t>> screened_;  // (horizon-row score, position)
  int n_ = 0;
};

/// The panorama seen from (x, y) given a ring that knows distances (unknown bins: `fallback_m`):
/// same bins, rows and row offsets as `ring`, indexed by bearing from (x, y). `centre_deg[k]` is the
/// centre-heading of the surroundings point seen at bearing k * resolution from (x, y).
ring::Ring warpRing(const ring::Ring& ring, double x_m, double y_m, double fallback_m,
                    std::vector<float>& centre_deg);

/// The "default" method's parameters from a heading config (config/heading.yml; null: built-in
/// defaults), as makeEstimator("default", params) uses them. Throws ConfigError naming a bad key,
/// or a key of the file no estimator reads.
PositionMatcher::Params loadDefaultParams(const Config* params);

}  // namespace natlm::heading
