#pragma once
// Ring distances to a file: the CSV `natlm ring build --distances FILE` reads (docs/landmarks.md,
// "Ring distances to a file"), the same layout as the simulator's surroundings.csv, so a ring can
// be given the distances this module triangulates instead of the simulator's truth.
#include <iosfwd>
#include <string>
#include <vector>

namespace natlm::landmarks {

/// Writes header `bearing_deg,distance_m`, then one row per bin: bearing k * resolution_deg
/// (3 decimals, in [0, 360)) and the distance in metres (3 decimals), empty where unknown (<= 0 or
/// not finite, as ringDistances marks it).
void writeRingDistances(std::ostream& os, const std::vector<float>& distance_m, double resolution_deg);

/// The same into `path`; throws InputError naming the file when it cannot be written.
void writeRingDistances(const std::string& path, const std::vector<float>& distance_m, double resolution_deg);

}  // namespace natlm::landmarks
