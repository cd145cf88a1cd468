#pragma once
// A heading likelihood as a few von Mises modes plus a uniform floor: the compact form a team
// summary carries (the 360 bins do not fit in 128 bytes), and its reconstruction on receipt.
#include <span>

#include "natlm/interfaces/heading_likelihood.hpp"
#include "natlm/interfaces/representations.hpp"

namespace natlm::team {

struct VonMisesFitParams {
  int max_modes = TeamSummary::kMaxModes;
  double window_deg = 45.0;          ///< half-width of the arc a mode is measured over, degrees
  double min_separation_deg = 30.0;  ///< two modes closer than this are one, degrees
  double min_weight = 0.02;          ///< modes lighter than this are left to the uniform floor
};

/// Fits up to `out.size()` modes to `h.p`: the floor (10th percentile of the bins) becomes the
/// uniform part; each peak of what lies above it gets weight = its mass above the floor,
/// mean = circular mean and kappa = A1^-1(R) of that mass over +-window (Best & Fisher 1981
/// approximation). Returns the mode count, heaviest first. Allocates nothing.
int fitVonMises(std::span<const float> p, std::span<VonMisesMode> out, const VonMisesFitParams& params = {});

/// Writes sum_i w_i vM(mean_i, kappa_i) + (1 - sum_i w_i) / N into `p` (N = p.size() bins, bin k
/// centred on k * 360 / N degrees), normalised to sum 1.
void reconstructLikelihood(std::span<const VonMisesMode> modes, std::span<float> p);

/// A1^-1: the von Mises concentration whose mean resultant length is R (0 <= R < 1).
double kappaFromResultant(double r);

}  // namespace natlm::team
