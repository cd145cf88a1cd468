#pragma once
// What the heading subcommands share: loading the module configs and turning a dataset row into a scan.
#include <string>

#include "natlm/core/config.hpp"
#include "natlm/dataset/dataset.hpp"
#include "natlm/horizon/horizon_sampler.hpp"
#include "natlm/interfaces/horizon_scan.hpp"
#include "natlm/ring/ring.hpp"

namespace natlm::heading::cli {

struct Configs {
  Config horizon, ring, heading;
};
Configs loadConfigs(const std::string& dir);

/// Loads a ring and refuses one recorded with a taller band than `sampler` samples (InputError
/// naming the file).
ring::Ring loadRingFor(const horizon::HorizonSampler& sampler, const std::string& path);

/// Loads the image named on a CSV row and samples it; throws InputError naming the CSV and line.
/// `sample_us` (optional) gets the time the sampling alone took (not the image's decoding);
/// `occluders` (optional) are the frame's occluder boxes (frames.csv's `occluders` column).
void scanRow(const dataset::Dataset& ds, const horizon::HorizonSampler& sampler, const std::string& image,
             const HorizonLine& line, long csvLine, const std::string& csv, HorizonScan& out,
             double* sample_us = nullptr, const std::vector<ImageBox>* occluders = nullptr);

}  // namespace natlm::heading::cli
