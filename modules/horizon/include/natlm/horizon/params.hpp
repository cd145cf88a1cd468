#pragma once
#include "natlm/core/config.hpp"
#include "natlm/horizon/horizon_sampler.hpp"

namespace natlm::horizon {
/// Reads config/horizon.yml's keys (band_rows, row_spacing_px, column_step_px, max_cols, the optional
/// ones and the occluders section); `c` is the whole file: any other key is refused
/// (Config::rejectUnknownKeys).
SamplerParams loadSamplerParams(const Config& c);
}  // namespace natlm::horizon
