#include "natlm/landmarks/ring_distance_io.hpp"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <ostream>
#include <string>

#include "natlm/core/atomic_file.hpp"
#include "natlm/core/error.hpp"

namespace natlm::landmarks {

void writeRingDistances(std::ostream& os, const std::vector<float>& distance_m, double resolution_deg) {
  os << "bearing_deg,distance_m\n";
  char buf[64];
  for (std::size_t k = 0; k < distance_m.size(); ++k) {
    double b = std::fmod(static_cast<double>(k) * resolution_deg, 360.0);
    if (b < 0.0) b += 360.0;
    // 359.9996 would print as 360.000, which the reader rejects: it is the seam, 0.
    std::snprintf(buf, sizeof buf, "%.3f", b);
    if (std::string(buf) == "360.000") std::snprintf(buf, sizeof buf, "%.3f", 0.0);
    os << buf << ',';
    const float d = distance_m[k];
    if (std::isfinite(d) && d > 0.0f) {
      std::snprintf(buf, sizeof buf, "%.3f", static_cast<double>(d));
      os << buf;
    }
    os << '\n';
  }
}

void writeRingDistances(const std::string& path, const std::vector<float>& distance_m, double resolution_deg) {
  AtomicFile f(path);
  writeRingDistances(f.stream(), distance_m, resolution_deg);
  f.commit();
}

}  // namespace natlm::landmarks
