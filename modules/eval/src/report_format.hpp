#pragma once
// Formatting helpers shared by the table printers (private header).
#include <cmath>
#include <cstdio>
#include <string>


namespace natlm::eval::detail {

/// Fixed-point with `prec` decimals, "-" for NaN (an undefined figure).
inline std::string fmt(double x, int prec = 2) {
  if (!std::isfinite(x)) return "-";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", prec, x);
  return buf;
}

/// Right-aligned in `width` columns (left-aligned when width < 0).
inline std::string pad(const std::string& s, int width) {
  const auto w = static_cast<std::size_t>(width < 0 ? -width : width);
  if (s.size() >= w) return s;
  return width < 0 ? s + std::string(w - s.size(), ' ') : std::string(w - s.size(), ' ') + s;
}


}  // namespace natlm::eval::detail
