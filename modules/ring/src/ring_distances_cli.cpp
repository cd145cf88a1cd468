// natlm ring distances: the distances of the surroundings from a dataset's calibration frames, by
// ground contact (floor_distance.hpp), as the CSV `natlm ring build --distances` reads.
#include <cmath>
#include <cstdio>
#include <iostream>

#include "natlm/cli/options.hpp"
#include "natlm/cli/progress.hpp"
#include "natlm/cli/registry.hpp"
#include "natlm/core/atomic_file.hpp"
#include "natlm/core/config.hpp"
#include "natlm/core/error.hpp"
#include "natlm/dataset/csv.hpp"
#include "natlm/dataset/dataset.hpp"
#include "natlm/ring/floor_params.hpp"
#include "natlm/ring/ring_recorder.hpp"

namespace natlm::ring::cli {
namespace {

/// Per-bin truth (bearing_deg,distance_m) for the comparison; bins without a row stay 0.
std::vector<double> readTruth(const std::string& path, int bins, double res) {
  const auto t = dataset::CsvTable::read(path);
  for (const auto& e : t.skipped()) std::cerr << "warning: " << e << " (row skipped)\n";
  t.requireColumns({"bearing_deg", "distance_m"});
  std::vector<double> out(static_cast<std::size_t>(bins), 0.0);
  for (std::size_t r = 0; r < t.rows(); ++r) {
    const double b = t.number(r, "bearing_deg");
    const auto d = t.optionalNumber(r, "distance_m");
    if (!d || !(b >= 0.0 && b < 360.0)) continue;
    out[static_cast<std::size_t>(static_cast<int>(std::lround(b / res)) % bins)] = *d;
  }
  return out;
}

int ringDistances(const std::vector<std::string>& args) {
  namespace po = natlm::cli::po;
  po::options_description desc("natlm ring distances");
  std::string dataset_dir, out, truth, config_dir = natlm::cli::defaultConfigDir();
  desc.add_options()("dataset", po::value(&dataset_dir)->required(),
                     "dataset folder (dataset.yml, ring_frames.csv)")(
      "out", po::value(&out)->required(), "CSV to write: bearing_deg,distance_m (empty = unknown)")(
      "truth", po::value(&truth),
      "a CSV of true distances (the simulator's surroundings.csv): print the error")(
      "config-dir", po::value(&config_dir), "folder with ring.yml (resolution_deg, floor)");
  po::variables_map vm;
  if (auto rc = natlm::cli::parseOptions(args, desc, vm, "natlm ring distances --dataset DIR --out CSV"))
    return *rc;

  const Config cfg = Config::load(config_dir + "/ring.yml");
  const double res = cfg.number("resolution_deg", 0.01, 10.0);
  FloorParams params = loadFloorParams(cfg);
  (void)loadRecorderParams(cfg);  // the rest of ring.yml, so that an unknown key anywhere in it is refused
  const dataset::Dataset ds = dataset::loadDataset(dataset_dir);
  for (const auto& e : ds.row_errors) std::cerr << "warning: " << e << "\n";
  if (ds.ring_frames.empty())
    throw InputError(dataset_dir + "/dataset.yml", 0, "ring_frames", "no calibration frames");
  const std::string csv = ds.pathOf("ring_frames.csv");
  std::vector<cv::Mat> images;
  std::vector<FloorView> views;
  images.reserve(ds.ring_frames.size());
  natlm::cli::Progress progress("frames", ds.ring_frames.size());
  for (const auto& rf : ds.ring_frames) {
    try {
      images.push_back(dataset::loadImage(ds, rf.image, rf.line, csv));
      const cv::Mat& m = images.back();
      views.push_back({{m.data, m.cols, m.rows, m.step[0], PixelFormat::kBgr8},
                       rf.horizon,
                       rf.heading_deg,
                       rf.x_m,
                       rf.y_m});
    } catch (const InputError& e) {
      std::cerr << "warning: skipped calibration frame: " << e.what() << "\n";
    }
    progress.step();
  }
  progress.finish();
  if (views.empty()) throw InputError(csv, 0, "", "no usable calibration frame");
  FloorReport rep;
  std::vector<float> d;
  try {
    // Static surroundings stand outside the field's lines (dataset.yml field:).
    params.field_half_length_m = 0.5 * ds.field_length_m;
    params.field_half_width_m = 0.5 * ds.field_width_m;
    d = floorDistances(views, ds.camera, res, params, &rep);
  } catch (const std::invalid_argument& e) {
    throw InputError(dataset_dir + "/dataset.yml", 0, "camera", e.what());
  }
  refuseOutputOverInput(out, dataset::inputFiles(ds), "--out");
  AtomicFile file(out);
  std::ostream& o = file.stream();
  o << "bearing_deg,distance_m\n";
  char line[64];
  for (std::size_t k = 0; k < d.size(); ++k) {
    if (d[k] > 0.0f)
      std::snprintf(line, sizeof line, "%.3f,%.3f\n", static_cast<double>(k) * res,
                    static_cast<double>(d[k]));
    else
      std::snprintf(line, sizeof line, "%.3f,\n", static_cast<double>(k) * res);
    o << line;
  }
  file.commit();
  std::printf(
      "distances by ground contact: %d of %zu bins known (%.1f%%) from %zu frames, %d columns "
      "(%d more inside the field's lines, dropped); floor beyond the carpet YUV %.0f %.0f %.0f\nwrote %s\n",
      rep.known_bins, d.size(), 100.0 * rep.known_bins / static_cast<double>(d.size()), views.size(),
      rep.columns, rep.inside_field, rep.floor_y, rep.floor_u, rep.floor_v, out.c_str());
  if (!truth.empty()) {
    const std::vector<double> t = readTruth(truth, static_cast<int>(d.size()), res);
    std::vector<double> err;
    int within = 0;
    for (std::size_t k = 0; k < d.size(); ++k) {
      if (!(d[k] > 0.0f) || !(t[k] > 0.0)) continue;
      const double e = std::fabs(static_cast<double>(d[k]) - t[k]);
      err.push_back(e);
      if (e <= 0.1 * t[k]) ++within;
    }
    if (err.empty()) {
      std::printf("against %s: no bin to compare\n", truth.c_str());
    } else {
      std::sort(err.begin(), err.end());
      std::printf("against %s: %zu bins, median error %.2f m, p90 %.2f m, within 10%%: %.1f%%\n",
                  truth.c_str(), err.size(), err[err.size() / 2], err[err.size() * 9 / 10],
                  100.0 * within / static_cast<double>(err.size()));
    }
  }
  return 0;
}

}  // namespace
}  // namespace natlm::ring::cli

NATLM_REGISTER_COMMAND("ring distances",
                       "Distances of the surroundings from a dataset's calibration frames (ground contact)",
                       natlm::ring::cli::ringDistances);
