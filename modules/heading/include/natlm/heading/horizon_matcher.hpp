#pragma once
// HorizonMatcher: the project's "default" heading estimator (docs/heading.md gives the reasons).
// Zero-mean normalised correlation of colour and gradient features between the current horizon and
// the ring, at several magnifications (parallax away from the centre), with centre-weighted columns,
// turned into a calibrated distribution by a temperature; flat when the view carries no information.
#include <array>
#include <vector>

#include "natlm/heading/estimator.hpp"

namespace natlm::heading {

class HorizonMatcher final : public Estimator {
 public:
  static constexpr int kChannels = 4;  // Y, U, V, dY/dbearing
  struct Params {
    int bins = HeadingLikelihood::kDefaultBins;  ///< output bins (and correlation shifts)
    /// Magnifications of the view against the ring searched (parallax away from the centre).
    std::vector<double> scales{0.55, 0.7, 0.85, 1.0, 1.2, 1.45, 1.8, 2.3};
    double view_half_deg = 40.0;     ///< half view angle the warps are tabulated for, degrees
    double centre_sigma_deg = 18.0;  ///< Gaussian column weight around the optical axis, view degrees
    int band_half_rows = 1;          ///< scan rows either side of the horizon row averaged together
    double temperature = 0.06;       ///< score units per e-fold of probability
    double uniform_floor = 0.02;     ///< share of a uniform distribution mixed in (the view may mislead)
    double min_contrast = 4.0;       ///< line std (0..255 units) below which a channel carries no information
    std::array<double, kChannels> channel_weight{1.0, 1.0, 1.0, 1.0};
  };
  explicit HorizonMatcher(const Params& p);
  [[nodiscard]] std::string_view name() const override { return "default"; }
  void prepare(const ring::Ring& ring) override;
  void estimate(const HorizonScan& scan, HeadingLikelihood& out) override;

 private:
  void lineFeatures(const HorizonScan& scan);
  /// A parallax warp (one per scale): line sample j (ring offset j bins from the centre-heading) is seen at view
  /// bearing beta_deg[j - jmin]; footprint_deg is the view angle one ring bin covers there.
  struct Warp {
    int jmin = 0, jmax = -1;
    std::vector<float> beta_deg, footprint_deg;
  };
  void buildWarps();
  void scoreWarp(const Warp& w);

  Params p_;
  int n_ = 0;          // ring bins at the output resolution
  double step_ = 1.0;  // degrees per bin
  int pad_ = 0;        // ring copies this many bins either side to avoid modulo
  std::array<std::vector<float>, kChannels> ring_;     // [n_ + 2 pad_], padded circularly
  std::array<std::vector<double>, kChannels> prefix_;  // prefix sums of ring_ and of its squares
  std::array<std::vector<double>, kChannels> prefix2_;
  // per-frame buffers
  std::vector<float> colBearing_;
  std::array<std::vector<float>, kChannels> col_;
  std::vector<unsigned char> colValid_;
  std::array<std::vector<float>, kChannels> line_;
  std::vector<float> lineW_;
  std::vector<double> score_, best_;
  std::vector<Warp> warps_;
};

}  // namespace natlm::heading
