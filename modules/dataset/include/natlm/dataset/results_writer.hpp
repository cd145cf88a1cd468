#pragma once
// Writes heading likelihoods as JSON Lines (dataset-format.md, "Results").
#include <ostream>
#include <string>

#include "natlm/interfaces/heading_likelihood.hpp"

namespace natlm::dataset {

/// One line: {"image": ..., "method": ..., "likelihood": [...], "elapsed_us": ..., "confidence": ...,
/// "modes": [[deg, mass, spread], ...]}. The likelihood is renormalised in double so it sums to 1.
void writeResultLine(std::ostream& out, const std::string& image, const std::string& method,
                     const HeadingLikelihood& h, double elapsed_us);

/// JSON string escaping (quotes, backslashes, control characters).
std::string jsonEscape(const std::string& s);

}  // namespace natlm::dataset
