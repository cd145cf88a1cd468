// natlm ring build: calibrate a ring from a dataset's centre-spot frames (report, 4.1).
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <iostream>

#include "natlm/cli/options.hpp"
#include "natlm/cli/progress.hpp"
#include "natlm/cli/registry.hpp"
#include "natlm/core/atomic_file.hpp"
#include "natlm/dataset/dataset.hpp"
#include "natlm/horizon/params.hpp"
#include "natlm/ring/ring.hpp"
#include "natlm/ring/ring_picture.hpp"
#include "natlm/ring/ring_recorder.hpp"
#include "pipeline.hpp"
#include "surroundings.hpp"

namespace natlm::heading::cli {
namespace {

int ringBuild(const std::vector<std::string>& args) {
  natlm::cli::po::options_description desc("natlm ring build");
  std::string datasetDir, out, distances, picture, configDir = natlm::cli::defaultConfigDir();
  bool noOccluders = false;
  desc.add_options()("dataset", natlm::cli::po::value(&datasetDir)->required(),
                     "dataset folder (dataset.yml)")("out", natlm::cli::po::value(&out)->required(),
                                                     "ring file to write (.yml, .yml.gz or .json)")(
      "config-dir", natlm::cli::po::value(&configDir), "folder with horizon.yml, ring.yml, heading.yml")(
      "distances", natlm::cli::po::value(&distances),
      "CSV bearing_deg,distance_m of the surroundings from the centre (e.g. the dataset's surroundings.csv): "
      "a ring that knows distances")(
      "picture", natlm::cli::po::value(&picture),
      "also write a PNG of the ring to check by eye: the panorama, its gaps, the frames' agreement "
      "(natlm ring show draws one for a ring built before)")(
      "no-occluders", natlm::cli::po::bool_switch(&noOccluders),
      "ignore ring_frames.csv's occluders column (the detectors' boxes of people and robots in the "
      "calibration frames; used when present)");
  natlm::cli::po::variables_map vm;
  if (auto rc = natlm::cli::parseOptions(args, desc, vm, "natlm ring build --dataset DIR --out RING"))
    return *rc;

  const Configs cfg = loadConfigs(configDir);
  const horizon::HorizonSampler sampler(horizon::loadSamplerParams(cfg.horizon));
  const dataset::Dataset ds = dataset::loadDataset(datasetDir);
  {
    std::vector<std::string> inputs = dataset::inputFiles(ds);
    inputs.push_back(distances);
    refuseOutputOverInput(out, inputs, "--out");
    if (!picture.empty()) {
      refuseOutputOverInput(picture, inputs, "--picture");
      refuseOutputOverInput(picture, {out}, "--picture");
    }
  }
  ring::RecorderParams rp = ring::loadRecorderParams(cfg.ring);
  rp.max_frames = std::max<int>(1, static_cast<int>(ds.ring_frames.size()));  // every row of the file
  ring::RingRecorder recorder(rp);
  for (const auto& e : ds.row_errors) std::cerr << "warning: " << e << "\n";
  if (ds.ring_frames.empty())
    throw InputError(datasetDir + "/dataset.yml", 0, "ring_frames", "no calibration frames");
  const std::string csv = ds.pathOf("ring_frames.csv");
  HorizonScan scan;
  std::vector<const dataset::RingFrameRecord*> kept;  // the recorder's frames, in its order
  natlm::cli::Progress progress("ring", ds.ring_frames.size());
  for (const auto& rf : ds.ring_frames) {
    try {
      scanRow(ds, sampler, rf.image, rf.horizon, rf.line, csv, scan, nullptr,
              noOccluders ? nullptr : &rf.occluders);
      if (const std::string why = recorder.add(scan, rf.heading_deg); !why.empty())
        throw InputError(csv, rf.line, "image", why);
      kept.push_back(&rf);
    } catch (const InputError& e) {
      std::cerr << "warning: skipped calibration frame: " << e.what() << "\n";
    }
    if (std::hypot(rf.x_m, rf.y_m) > 0.05)
      std::cerr << "warning: " << csv << ":" << rf.line << ": calibration frame taken "
                << std::hypot(rf.x_m, rf.y_m) << " m from the centre spot; the ring assumes the centre\n";
    progress.step();
  }
  progress.finish();
  if (recorder.frames() == 0) throw InputError(csv, 0, "", "no usable calibration frame");
  // Registered by their overlaps (ring.yml align:; recorded headings are off by degrees), then stitched.
  ring::RingBuildReport report;
  ring::AlignReport aligned;
  ring::Ring ring = recorder.build(&report, &aligned);
  if (!aligned.correction_deg.empty()) std::fputs(ring::describe(aligned).c_str(), stdout);
  for (int v : ring::unmatchedViews(aligned)) {
    const dataset::RingFrameRecord& rf = *kept[static_cast<std::size_t>(v)];
    std::cerr << "warning: " << csv << ":" << rf.line << ": calibration frame " << rf.image << " (view " << v
              << ") matches none of its neighbours where they overlap: something moved (a person walking "
                 "by, the robot still turning) or the overlap is blank; look at the ring picture, and record "
                 "that heading again if it shows\n";
  }
  if (!distances.empty()) {
    ring.distance_m = loadSurroundings(distances, ring.bins, ring.resolution_deg);
    const auto known =
        std::count_if(ring.distance_m.begin(), ring.distance_m.end(), [](float d) { return d > 0; });
    std::printf("distances: %.1f%% of the ring's bins from %s\n",
                100.0 * static_cast<double>(known) / ring.bins, distances.c_str());
  }
  ring::saveRing(ring, out);
  std::printf(
      "ring: %d bins at %.3f deg from %d frames; %d gap bins (%.2f deg of 360, largest %.2f deg); "
      "mean overlap disagreement %.1f (|dY|+|dU|+|dV|)\nwrote %s\n",
      ring.bins, ring.resolution_deg, recorder.frames(), report.gap_bins,
      report.gap_bins * ring.resolution_deg, report.largest_gap_deg, report.mean_overlap_disagreement,
      out.c_str());
  if (!picture.empty()) {
    dataset::writePng(picture,
                      ring::renderRingPicture(ring));  // (after the ring is saved: a bad path loses nothing)
    std::printf("wrote %s\n", picture.c_str());
  }
  if (report.gap_bins > 0) {
    const ring::Coverage cov = recorder.coverage();
    std::fprintf(stderr,
                 "warning: the calibration frames leave gaps (%.1f of 360 deg seen); record more headings to "
                 "cover the circle: the widest gap starts at %.1f deg and is %.1f deg wide (a frame with its "
                 "optical axis at %.1f deg covers its middle)\n",
                 cov.covered_deg, cov.missing.empty() ? 0.0 : cov.missing.front().from_deg,
                 cov.missing.empty() ? 0.0 : cov.missing.front().width_deg, cov.next_heading_deg);
  }
  return 0;
}

int ringShow(const std::vector<std::string>& args) {
  natlm::cli::po::options_description desc("natlm ring show");
  std::string ringPath, out;
  ring::RingPictureStyle style;
  desc.add_options()("ring", natlm::cli::po::value(&ringPath)->required(),
                     "ring file from 'natlm ring build'")("out", natlm::cli::po::value(&out)->required(),
                                                          "PNG to write")(
      "px-per-deg", natlm::cli::po::value(&style.px_per_deg)->default_value(style.px_per_deg),
      "picture columns per degree, [1, 40]")(
      "height", natlm::cli::po::value(&style.band_height_px)->default_value(style.band_height_px),
      "panorama height, pixels, [8, 2000]");
  natlm::cli::po::variables_map vm;
  if (auto rc = natlm::cli::parseOptions(args, desc, vm, "natlm ring show --ring RING --out PICTURE.png"))
    return *rc;
  if (style.px_per_deg < 1 || style.px_per_deg > 40)
    throw InputError("--px-per-deg must be in [1, 40], got " + std::to_string(style.px_per_deg));
  if (style.band_height_px < 8 || style.band_height_px > 2000)
    throw InputError("--height must be in [8, 2000], got " + std::to_string(style.band_height_px));
  refuseOutputOverInput(out, {ringPath}, "--out");
  const ring::Ring ring = ring::loadRing(ringPath);
  dataset::writePng(out, ring::renderRingPicture(ring, style));
  std::printf("wrote %s (%d bins at %.3f deg, %d rows)\n", out.c_str(), ring.bins, ring.resolution_deg,
              ring.rows);
  return 0;
}

}  // namespace
}  // namespace natlm::heading::cli

NATLM_REGISTER_COMMAND("ring build", "Calibrate a 360-degree ring from a dataset's centre-spot frames",
                       natlm::heading::cli::ringBuild);
NATLM_REGISTER_COMMAND("ring show",
                       "Draw a ring as a PNG: the panorama, its gaps, the frames' agreement, its distances",
                       natlm::heading::cli::ringShow);
