#pragma once
// The source report's two methods, kept faithful as the baselines every figure is compared with.
#include <vector>

#include "natlm/heading/estimator.hpp"
#include "natlm/heading/line_resample.hpp"

namespace natlm::heading {

/// Region Binning (report, 3.2): the ring is split into `regions` equal arcs; every horizon pixel
/// gives each region one vote per ring pixel of that region it "equals" (|dY|+|dU|+|dV| <= threshold).
/// The normalised votes are the distribution; between region centres it is linearly interpolated.
class RegionBinning final : public Estimator {
 public:
  struct Params {
    int regions = 36;
    float equal_threshold = 30.0f;  ///< |dY|+|dU|+|dV| at or below which two pixels are "equal"
    int bins = HeadingLikelihood::kDefaultBins;
  };
  explicit RegionBinning(const Params& p) : p_(p) {}
  [[nodiscard]] std::string_view name() const override { return "binning"; }
  void prepare(const ring::Ring& ring) override;
  void estimate(const HorizonScan& scan, HeadingLikelihood& out) override;

 private:
  Params p_;
  const ring::Ring* ring_ = nullptr;
  std::vector<double> votes_;
};

/// Cross-Correlation (report, 3.3): for every displacement i of the ring,
/// cross_corr[i] = sum_j diff(ring[(i + j) % N], line[j]) with diff = |dY|+|dU|+|dV|, the line taken at
/// the ring's angular resolution. The minimum is the best match; the distribution is the inverted
/// function, max(cross_corr) - cross_corr[i], normalised (and summed into the output bins).
class CrossCorrelation final : public Estimator {
 public:
  struct Params {
    int bins = HeadingLikelihood::kDefaultBins;
  };
  explicit CrossCorrelation(const Params& p) : p_(p) {}
  [[nodiscard]] std::string_view name() const override { return "xcorr"; }
  void prepare(const ring::Ring& ring) override;
  void estimate(const HorizonScan& scan, HeadingLikelihood& out) override;

 private:
  Params p_;
  const ring::Ring* ring_ = nullptr;
  std::vector<double> cc_;
  ResampledLine line_;
};

}  // namespace natlm::heading
