#pragma once
// A dataset's sequence (sequence.csv, observations.csv; read by the dataset module) as the filter's
// TrackInput. The command line side of `natlm track`: the filter library itself reads no files.
#include <cstddef>

#include "natlm/dataset/dataset.hpp"
#include "natlm/mhkf/track.hpp"

namespace natlm::mhkf {

struct DatasetTrack {
  TrackInput input;
  std::size_t unknown_feature_kinds = 0;  ///< observations of a kind the filter does not know (skipped)
};

/// Row i of the result is ds.sequence[i]; observations keep their order.
DatasetTrack trackInputFrom(const dataset::Dataset& ds);

}  // namespace natlm::mhkf
