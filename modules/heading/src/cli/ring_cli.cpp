// natlm ring build: calibrate a ring from a dataset's centre-spot frames (report, 4.1).
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <iostream>

#include "natlm/cli/options.hpp"
#include "natlm/cli/progress.hpp"
#include "natlm/cli/registry.hpp"
#include "natlm/horizon/params.hpp"
#include "natlm/ring/ring.hpp"
#include "natlm/ring/view_alignment.hpp"
#include "pipeline.hpp"
#include "surroundings.hpp"

namespace natlm::heading::cli {
namespace {

int ringBuild(const std::vector<std::string>& args) {
  natlm::cli::po::options_description desc("natlm ring build");
  std::string datasetDir, out, distances, configDir = natlm::cli::defaultConfigDir();
  desc.add_options()("dataset", natlm::cli::po::value(&datasetDir)->required(),
                     "dataset folder (dataset.yml)")("out", natlm::cli::po::value(&out)->required(),
                                                     "ring file to write (.yml, .yml.gz or .json)")(
      "config-dir", natlm::cli::po::value(&configDir), "folder with horizon.yml, ring.yml, heading.yml")(
      "distances", natlm::cli::po::value(&distances),
      "CSV bearing_deg,distance_m of the surroundings from the centre (e.g. the dataset's surroundings.csv): "
      "a ring that knows distances");
  natlm::cli::po::variables_map vm;
  if (auto rc = natlm::cli::parseOptions(args, desc, vm, "natlm ring build --dataset DIR --out RING"))
    return *rc;

  const Configs cfg = loadConfigs(configDir);
  const horizon::HorizonSampler sampler(horizon::loadSamplerParams(cfg.horizon));
  const double resolution = cfg.ring.number("resolution_deg", 0.01, 10.0);
  const dataset::Dataset ds = dataset::loadDataset(datasetDir);
  for (const auto& e : ds.row_errors) std::cerr << "warning: " << e << "\n";
  if (ds.ring_frames.empty())
    throw InputError(datasetDir + "/dataset.yml", 0, "ring_frames", "no calibration frames");
  const std::string csv = ds.pathOf("ring_frames.csv");
  std::vector<HorizonScan> scans;
  std::vector<ring::CalibrationView> views;
  scans.reserve(ds.ring_frames.size());
  natlm::cli::Progress progress("ring", ds.ring_frames.size());
  for (const auto& rf : ds.ring_frames) {
    scans.emplace_back();
    try {
      scanRow(ds, sampler, rf.image, rf.horizon, rf.line, csv, scans.back());
      views.push_back({nullptr, rf.heading_deg});
    } catch (const InputError& e) {
      std::cerr << "warning: skipped calibration frame: " << e.what() << "\n";
      scans.pop_back();
    }
    if (std::hypot(rf.x_m, rf.y_m) > 0.05)
      std::cerr << "warning: " << csv << ":" << rf.line << ": calibration frame taken "
                << std::hypot(rf.x_m, rf.y_m) << " m from the centre spot; the ring assumes the centre\n";
    progress.step();
  }
  progress.finish();
  if (views.empty()) throw InputError(csv, 0, "", "no usable calibration frame");
  for (std::size_t i = 0; i < views.size(); ++i) views[i].scan = &scans[i];
  // Register the views by their overlaps (ring.yml align:): recorded headings are off by degrees.
  const ring::AlignParams align = ring::loadAlignParams(cfg.ring);
  if (align.enabled && views.size() > 1) {
    const ring::AlignReport ar = ring::alignViews(views, align);
    ring::applyAlignment(ar, views);
    std::fputs(ring::describe(ar).c_str(), stdout);
  }
  ring::RingBuildReport report;
  ring::Ring ring = ring::buildRing(views, resolution, &report);
  if (!distances.empty()) {
    ring.distance_m = loadSurroundings(distances, ring.bins, ring.resolution_deg);
    const auto known =
        std::count_if(ring.distance_m.begin(), ring.distance_m.end(), [](float d) { return d > 0; });
    std::printf("distances: %.1f%% of the ring's bins from %s\n",
                100.0 * static_cast<double>(known) / ring.bins, distances.c_str());
  }
  ring::saveRing(ring, out);
  std::printf(
      "ring: %d bins at %.3f deg from %zu frames; %d gap bins (%.2f deg of 360, largest %.2f deg); "
      "mean overlap disagreement %.1f (|dY|+|dU|+|dV|)\nwrote %s\n",
      ring.bins, ring.resolution_deg, views.size(), report.gap_bins, report.gap_bins * ring.resolution_deg,
      report.largest_gap_deg, report.mean_overlap_disagreement, out.c_str());
  if (report.gap_bins > 0)
    std::cerr << "warning: the calibration frames leave gaps; record more headings to cover the circle\n";
  return 0;
}

}  // namespace
}  // namespace natlm::heading::cli

NATLM_REGISTER_COMMAND("ring build", "Calibrate a 360-degree ring from a dataset's centre-spot frames",
                       natlm::heading::cli::ringBuild);
