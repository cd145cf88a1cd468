#pragma once
// Writes simulated frames in the heading dataset format (dataset-format.md): dataset.yml,
// ring_frames.csv (the report's calibration: nine centre-spot frames whose left borders face
// 0, 40, ..., 320 degrees), frames.csv (random poses with ground truth) and PNG images.
#include <cstdint>
#include <functional>
#include <ostream>
#include <string>

#include <opencv2/core/mat.hpp>

#include "natlm/dataset/dataset.hpp"
#include "natlm/sim/sim_config.hpp"
#include "natlm/sim/world.hpp"

namespace natlm::sim {

/// Seed of sub-stream `index` of a run with `seed` (splitmix64): frame i's randomness does not
/// depend on how many frames come before it or on the frame count.
std::uint64_t subSeed(std::uint64_t seed, std::uint64_t index);

/// Renders and writes the nine (360 / ring_step_deg) calibration frames into `dir`: images/ring_NN.png
/// and ring_frames.csv. Level camera at the centre spot, heading = k * step - hfov/2.
void writeRingFrames(const World& world, const SimParams& params, std::uint64_t seed, const std::string& dir);
/// Ground truth for rings that know distances: surroundings.csv, `bearing_deg,distance_m` every
/// `step_deg` from the field centre at camera height (empty distance: nothing is hit). Written beside
/// ring_frames.csv; `natlm ring build --distances` reads it (or a file triangulated by the landmarks
/// module in the same format).
void writeSurroundings(const World& world, double height_m, double step_deg, const std::string& path);

struct FramesOptions {
  std::uint64_t seed = 1;
  int frames = 100;
  std::string name = "sim";
  std::function<void()> on_frame;  ///< called after each written frame (progress bars)
};

/// The full dataset: ring frames, then `frames` random poses. Throws InputError when `dir` cannot
/// be written; rows written before an error stay on disk.
void writeFramesDataset(const World& world, const SimParams& params, const FramesOptions& opt,
                        const std::string& dir);

/// Writes a PNG (dataset::writePng). Throws InputError naming the path.
using dataset::writePng;

/// Formats `v` with 3 decimals ("-0.000" printed as "0.000").
std::string fmt3(double v);
/// An angle wrapped to [0, 360) with 3 decimals (never "360.000").
std::string fmtDeg(double deg);

}  // namespace natlm::sim
