#pragma once
// SimulatedHeading: a SIMULATION AID, off by default. For sequences without images (the match
// simulator's long runs) it synthesises a heading likelihood from the ground-truth centre-heading:
// a Gaussian peak with noise, occasional wrong modes, occasional flat (uninformative) frames.
// It never sees anything but the truth column it is given; never use it to score a real estimator.
#include <cstdint>
#include <random>

#include "natlm/interfaces/heading_likelihood.hpp"
#include "natlm/mhkf/track.hpp"

namespace natlm::mhkf {

struct SimulatedHeadingParams {
  double sigma_deg = 5.0;         ///< peak noise and width, degrees
  double wrong_mode_prob = 0.05;  ///< share of frames whose main peak lies at a random wrong place
  double second_mode_prob = 0.2;  ///< share of frames with a weaker second peak at a random place
  double flat_prob = 0.1;         ///< share of flat frames (confidence 0)
  double floor_mass = 0.1;        ///< uniform mass under every peaked frame
  int bins = HeadingLikelihood::kDefaultBins;
  std::uint64_t seed = 1;
};

class SimulatedHeading {
 public:
  explicit SimulatedHeading(const SimulatedHeadingParams& params);
  /// Writes a normalised likelihood with confidence and modes (no allocation once `out` is sized).
  void make(double true_centre_heading_deg, std::int64_t stamp_us, std::uint8_t player, HeadingLikelihood& out);

 private:
  double uniform();   // [0, 1), portable (no std distribution: golden outputs must not vary)
  double gaussian();  // Box-Muller
  SimulatedHeadingParams params_;
  std::mt19937_64 rng_;
};

/// The simulation aid as a HeadingSource for runTrack: one likelihood per row that has a truth
/// centre_heading_deg (`natlm track --simulated-heading SIGMA_DEG`).
class SimulatedHeadingSource final : public HeadingSource {
 public:
  explicit SimulatedHeadingSource(const SimulatedHeadingParams& params) : sim_(params) {}
  bool headingFor(std::size_t row_index, const TrackRow& row, std::int64_t stamp_us,
                  HeadingLikelihood& out) override;

 private:
  SimulatedHeading sim_;
};

}  // namespace natlm::mhkf
