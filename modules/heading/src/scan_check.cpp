// requireConsistentScan (estimator.hpp): what a scan filled by a firmware's own code may get wrong,
// checked on the per-frame path before any method reads the scan.
#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <string>
#include <vector>

#include "natlm/heading/estimator.hpp"

namespace natlm::heading {
namespace {

// 1 when some value is a NaN or an infinity (all exponent bits set): an integer reduction the
// compiler vectorises (under one instruction per value; about a microsecond for a 45 x 320 band).
#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__)
__attribute__((target_clones("avx2", "default")))
#endif
std::uint32_t
anyNonFinite(const float* x, std::size_t n) {
  constexpr std::uint32_t kExp = 0x7f800000u;
  std::uint32_t any = 0;
  for (std::size_t i = 0; i < n; ++i) {
    std::uint32_t b;
    std::memcpy(&b, x + i, sizeof b);
    any |= static_cast<std::uint32_t>((b & kExp) == kExp);
  }
  return any;
}

std::uint32_t anyNonFinite(const std::vector<float>& v) { return anyNonFinite(v.data(), v.size()); }

}  // namespace

void requireConsistentScan(const HorizonScan& scan, std::string_view who) {
  const auto cells =
      static_cast<std::size_t>(std::max(scan.rows, 0)) * static_cast<std::size_t>(std::max(scan.cols, 0));
  const char* bad = scan.rows < 0 || scan.cols < 0                                     ? "rows and cols"
                    : scan.row_offset_px.size() != static_cast<std::size_t>(scan.rows) ? "row_offset_px"
                    : scan.bearing_deg.size() != static_cast<std::size_t>(scan.cols)   ? "bearing_deg"
                    : scan.y.size() != cells                                           ? "y"
                    : scan.u.size() != cells                                           ? "u"
                    : scan.v.size() != cells                                           ? "v"
                    : scan.valid.size() != cells                                       ? "valid"
                                                                                       : nullptr;
  if (bad)  // (a message only on the way out: nothing is built on the per-frame path otherwise)
    throw std::invalid_argument(std::string(who) + ": the scan's " + bad + " does not match its " +
                                std::to_string(scan.rows) + " rows and " + std::to_string(scan.cols) +
                                " cols");
  if (scan.finite) return;  // (the horizon sampler's: finite by construction)
  const char* nonFinite = anyNonFinite(scan.y)               ? "y"
                          : anyNonFinite(scan.u)             ? "u"
                          : anyNonFinite(scan.v)             ? "v"
                          : anyNonFinite(scan.bearing_deg)   ? "bearing_deg"
                          : anyNonFinite(scan.row_offset_px) ? "row_offset_px"
                                                             : nullptr;
  if (nonFinite)
    throw std::invalid_argument(std::string(who) + ": the scan's " + nonFinite +
                                " holds a NaN or an infinity");
}

}  // namespace natlm::heading
