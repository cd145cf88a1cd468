#pragma once
// Distances of the surroundings from the centre, for a ring that knows them: a CSV file with columns
// bearing_deg, distance_m (empty distance = unknown), as natlm sim frames writes (surroundings.csv,
// ground truth) or as triangulated from landmarks.
#include <string>
#include <vector>

namespace natlm::heading::cli {

/// Distance (m) for each of `bins` ring bins at `resolution_deg`: linear interpolation in bearing
/// between the file's known entries no more than `max_gap_deg` apart; 0 where unknown. Throws
/// InputError naming the file and line for a malformed row, a bearing outside [0, 360) or a
/// distance that is not positive.
std::vector<float> loadSurroundings(const std::string& path, int bins, double resolution_deg,
                                    double max_gap_deg = 10.0);

}  // namespace natlm::heading::cli
