// findRingProblem (ring.hpp): what a ring assembled outside loadRing() may get wrong.
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "natlm/ring/ring.hpp"

namespace natlm::ring {
namespace {

std::optional<RingProblem> checkArray(const std::vector<float>& v, std::size_t n, const char* field,
                                      bool nonNegative) {
  if (v.size() != n)
    return RingProblem{field, "holds " + std::to_string(v.size()) + " values, expected " + std::to_string(n)};
  for (std::size_t i = 0; i < v.size(); ++i) {
    if (!std::isfinite(v[i])) return RingProblem{field, "value " + std::to_string(i) + " is not finite"};
    if (nonNegative && v[i] < 0.0f) return RingProblem{field, "value " + std::to_string(i) + " is negative"};
  }
  return std::nullopt;
}

}  // namespace

std::optional<RingProblem> findRingProblem(const Ring& ring) {
  if (ring.bins < 1 || ring.rows < 1) return RingProblem{"bins", "the ring has no bins or no rows"};
  if (!(std::fabs(ring.bins * ring.resolution_deg - 360.0) <= 1e-6))
    return RingProblem{"resolution_deg", "bins * resolution_deg must be 360 (" + std::to_string(ring.bins) +
                                             " bins of " + std::to_string(ring.resolution_deg) + " deg)"};
  const auto bins = static_cast<std::size_t>(ring.bins), cells = bins * static_cast<std::size_t>(ring.rows);
  if (auto p = checkArray(ring.row_offset_px, static_cast<std::size_t>(ring.rows), "row_offset_px", false))
    return p;
  if (auto p = checkArray(ring.y, cells, "y", false)) return p;
  if (auto p = checkArray(ring.u, cells, "u", false)) return p;
  if (auto p = checkArray(ring.v, cells, "v", false)) return p;
  if (auto p = checkArray(ring.weight, bins, "weight", true)) return p;
  if (!ring.stability.empty())
    if (auto p = checkArray(ring.stability, bins, "stability", true)) return p;
  if (!ring.distance_m.empty())
    if (auto p = checkArray(ring.distance_m, bins, "distance_m", true)) return p;
  return std::nullopt;
}

void requireUsableRing(const Ring& ring, std::string_view who) {
  if (const auto problem = findRingProblem(ring))
    throw std::invalid_argument(std::string(who) + ": the ring's " + problem->field + " " + problem->message);
}

}  // namespace natlm::ring
