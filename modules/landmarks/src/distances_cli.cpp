// natlm landmarks distances: the ring distances this module triangulates for a simulated world,
// written as the CSV `natlm ring build --distances` reads (docs/landmarks.md, "Ring distances to a
// file"). The world is given as `natlm sim frames` takes it; the map comes from this command's own
// simulated mapping pairs (drawn from --seed), never from a frames dataset.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "eval_map.hpp"
#include "eval_scene.hpp"
#include "natlm/cli/options.hpp"
#include "natlm/cli/registry.hpp"
#include "natlm/core/median.hpp"
#include "natlm/landmarks/params.hpp"
#include "natlm/landmarks/ring_distance.hpp"
#include "natlm/landmarks/ring_distance_io.hpp"

namespace natlm::landmarks::eval {
namespace {

double median(const std::vector<double>& v) { return upperMedian(v, 0.0); }

int distancesCommand(const std::vector<std::string>& args) {
  namespace po = natlm::cli::po;
  po::options_description desc("natlm landmarks distances");
  std::string config = natlm::cli::defaultConfigDir() + "/landmarks.yml", out, world_file, preset = "lab",
              style = "lab";
  std::int64_t random_world = -1;
  double resolution_deg = 0.25;
  EvalOptions opt;
  opt.mapping_pairs = 128;
  bool no_occluders = false;
  desc.add_options()("world", po::value(&world_file), "sim world file (YAML), as natlm sim frames --world")(
      "preset", po::value(&preset), "sim preset world (default lab), as natlm sim frames --preset")(
      "random-world", po::value(&random_world), "a random sim world from this seed, as natlm sim frames")(
      "style", po::value(&style), "with --random-world: lab (default), lab-uncluttered, venue, blank")(
      "out", po::value(&out)->required(), "CSV to write: bearing_deg,distance_m (empty = unknown)")(
      "resolution", po::value(&resolution_deg), "bin width of the file, degrees (default 0.25, the ring's)")(
      "seed", po::value(&opt.seed), "seed of the mapping poses, occluders and noise (default 1)")(
      "no-occluders", po::bool_switch(&no_occluders), "no robots or people in the mapping frames")(
      "config", po::value(&config), "landmarks config (default <config-dir>/landmarks.yml)");
  addMappingOptions(desc, opt);
  po::variables_map vm;
  if (auto rc = natlm::cli::parseOptions(
          args, desc, vm,
          "natlm landmarks distances [--preset NAME | --random-world SEED [--style S] "
          "| --world CFG] --out FILE.csv"))
    return *rc;
  if (opt.mapping_pairs < 1 || opt.map_views < 1 || !(resolution_deg > 0.0 && resolution_deg <= 90.0)) {
    std::cerr << "natlm: --pairs and --map-views must be >= 1, --resolution in (0, 90]\n";
    return 2;
  }
  std::string spec = preset;
  if (!world_file.empty())
    spec = "file:" + world_file;
  else if (random_world >= 0)
    spec = "random:" + std::to_string(random_world) + ":" + style;
  try {
    const LandmarksParams params = loadParams(config);
    std::unique_ptr<Scene> scene = makeSimScene(spec, !no_occluders);
    if (!scene) {
      std::cerr << "natlm: built without the sim module: no world to map\n";
      return 2;
    }
    Draw draw(opt.seed);
    SceneStats st;
    std::vector<Landmark> ring_map, reloc_map;
    splitMaps(mapScene(*scene, params, opt, draw, st), params, ring_map, reloc_map);
    const int bins = static_cast<int>(std::lround(360.0 / resolution_deg));
    const std::vector<float> dist = ringDistances(ring_map, bins, resolution_deg, params.ring_distance);
    writeRingDistances(out, dist, resolution_deg);
    const RingAccuracy acc = ringAccuracy(*scene, dist, resolution_deg);
    std::printf(
        "%s: %d pairs x %d views, %zu landmarks (%zu for the ring, support >= %d), landmark error median "
        "%.3f m (n = %zu, within %.0f m of both robots)\n",
        scene->name().c_str(), opt.mapping_pairs, opt.map_views, st.err_clean_all.size(), ring_map.size(),
        params.map.min_support, median(st.err_clean), st.err_clean.size(), opt.near_m);
    std::printf(
        "ring distances: coverage %.1f%% of %d bins, median error %.3f m against the true distances "
        "(n = %d) -> %s\n",
        100.0 * acc.coverage, bins, acc.median_error_m, acc.compared, out.c_str());
  } catch (const std::exception& e) {
    std::cerr << "natlm: " << e.what() << "\n";
    return 1;
  }
  return 0;
}

}  // namespace
}  // namespace natlm::landmarks::eval

NATLM_REGISTER_COMMAND(
    "landmarks distances",
    "Ring distances triangulated from the landmark map of a simulated world, as a CSV for ring build",
    natlm::landmarks::eval::distancesCommand);
