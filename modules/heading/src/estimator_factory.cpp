#include <stdexcept>

#include "natlm/core/config.hpp"
#include "natlm/heading/baselines.hpp"
#include "natlm/heading/estimator.hpp"

namespace natlm::heading {

std::vector<std::string> methodNames() { return {"binning", "xcorr"}; }

std::unique_ptr<Estimator> makeEstimator(std::string_view method, const Config* params) {
  if (method == "binning") {
    RegionBinning::Params p;
    if (params && params->has("binning")) {
      const Config c = params->section("binning");
      p.regions = c.integer("regions", 2, 3600);
      p.equal_threshold = static_cast<float>(c.number("equal_threshold", 0.0, 765.0));
    }
    return std::make_unique<RegionBinning>(p);
  }
  if (method == "xcorr") return std::make_unique<CrossCorrelation>(CrossCorrelation::Params{});
  throw std::invalid_argument("unknown heading method '" + std::string(method) + "' (known: binning, xcorr, default)");
}

}  // namespace natlm::heading
