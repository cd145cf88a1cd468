#pragma once
// The heading estimator interface: a HorizonScan and a ring in, a HeadingLikelihood out.
// Methods: "binning" and "xcorr" (the source report's, faithful), "default" (the project's).
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "natlm/interfaces/heading_likelihood.hpp"
#include "natlm/interfaces/horizon_scan.hpp"
#include "natlm/ring/ring.hpp"

namespace natlm {
class Config;
}

namespace natlm::heading {

class Estimator {
 public:
  virtual ~Estimator() = default;
  [[nodiscard]] virtual std::string_view name() const = 0;
  /// Start-up work against a ring (precomputed features, FFTs, buffers). Called before estimate().
  /// Throws std::invalid_argument naming the ring's field when it is unusable (ring::findRingProblem).
  virtual void prepare(const ring::Ring& ring) = 0;
  /// Per-frame: writes a distribution with out.p.size() bins (360 unless configured). Allocates
  /// nothing once `out` has its size. A scan without samples (the horizon outside the image) gives a
  /// flat distribution; a scan whose arrays do not match its rows and cols throws
  /// std::invalid_argument (requireConsistentScan).
  virtual void estimate(const HorizonScan& scan, HeadingLikelihood& out) = 0;
  /// The focal length, in the units of the scans' row offsets, for HeadingLikelihood::
  /// horizon_offset_deg: config/horizon.yml's reference_focal_px (the camera's fx when that is 0).
  /// Methods that do not estimate the horizon ignore it; the default method assumes 300 (the shipped
  /// horizon.yml) until told. Throws std::invalid_argument unless > 0.
  virtual void setRowFocalPx(double focal_px);
};

/// Names accepted by makeEstimator ("binning", "xcorr", "default", ...).
std::vector<std::string> methodNames();
/// Creates a method. `params` may be null (built-in defaults), else it is the whole heading config
/// (config/heading.yml): every method's section is checked and a key no method reads is refused
/// (ConfigError). Unknown method names throw std::invalid_argument.
std::unique_ptr<Estimator> makeEstimator(std::string_view method, const Config* params = nullptr);

/// Every method's prepare() calls it first (ring.hpp).
using ring::requireUsableRing;

/// Throws std::invalid_argument "<who>: the scan's <array> ..." when an array of `scan` does not
/// match its rows and cols, or, unless `scan.finite` is set (the horizon sampler's scans), holds a NaN
/// or an infinity: a scan filled by a firmware's own code. O(1) for the sampler's scans.
void requireConsistentScan(const HorizonScan& scan, std::string_view who);

/// Fills confidence and top modes of `h` from its bins (shared by every method).
void summarise(HeadingLikelihood& h);

}  // namespace natlm::heading
