#pragma once
// How a heading likelihood (a distribution over the centre-heading) scores a hypothesis.
#include "natlm/interfaces/heading_likelihood.hpp"

namespace natlm::mhkf {

/// The likelihood's density (per degree) at `centre_deg`, smoothed with a Gaussian of `sigma_deg`
/// (the hypothesis' own centre-heading uncertainty): sum_k p_k g_k / (bin_deg * sum_k g_k) over the
/// bins within 4 sigma. A flat likelihood gives exactly 1/360 whatever sigma is.
double smoothedDensity(const HeadingLikelihood& h, double centre_deg, double sigma_deg);

/// Weight multiplier of a hypothesis (1 = no information): eps + (1 - eps) * 360 * density with
/// eps = uniform_mix (the likelihood may be wrong), capped at max_mult. A flat likelihood gives 1, so
/// an estimator that says it does not know changes nothing.
double headingMultiplier(double density_per_deg, double uniform_mix, double max_mult);

/// The top modes of `h` when the producer did not fill them: the arg-max bin, its mass within
/// +-spread_deg, spread_deg. Returns the number of modes written (0 for an empty likelihood).
int fallbackModes(const HeadingLikelihood& h, double spread_deg, HeadingMode& out);

}  // namespace natlm::mhkf
