#pragma once
// The heading source of `natlm track` for rows with an image: horizon sampler + ring + estimator.
// Built only when the horizon, ring and heading modules are (NATLM_MHKF_HAVE_VISION).
#include <memory>
#include <string>
#include <vector>

#include "natlm/dataset/dataset.hpp"
#include "natlm/mhkf/track.hpp"

namespace natlm::mhkf {

/// Row i of the track input is ds.sequence[i] (trackInputFrom). The sampler and the estimator read
/// `config_dir`/horizon.yml and heading.yml, as `natlm locate` does (a ring built with one band must be
/// matched with the same band). Throws InputError for an unreadable ring or config; per-row image errors are
/// reported by headingFor's caller.
std::unique_ptr<HeadingSource> makeVisionHeading(const dataset::Dataset& ds, const std::string& ring_path,
                                                 const std::string& method, const std::string& config_dir);

/// The ring's per-bin distances (ring::Ring::distance_m; empty when the ring knows none), for the
/// filter's centre-heading model. Throws InputError for an unreadable ring.
std::vector<float> ringDistances(const std::string& ring_path);

}  // namespace natlm::mhkf
