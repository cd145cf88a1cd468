// natlm landmarks eval: the cooperative-landmark figures (docs/landmarks.md) on simulated scenes.
#include <algorithm>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "eval_map.hpp"
#include "eval_run.hpp"
#include "eval_scene.hpp"
#include "natlm/cli/options.hpp"
#include "natlm/cli/progress.hpp"
#include "natlm/cli/registry.hpp"
#include "natlm/core/median.hpp"
#include "natlm/core/atomic_file.hpp"
#include "natlm/core/error.hpp"
#include "natlm/landmarks/params.hpp"

namespace natlm::landmarks::eval {
namespace {

double median(const std::vector<double>& v) { return upperMedian(v, 0.0); }
double mean(const std::vector<double>& v) {
  double s = 0.0;
  for (double x : v) s += x;
  return v.empty() ? 0.0 : s / static_cast<double>(v.size());
}
double share(const std::vector<double>& v, double thr) {
  if (v.empty()) return 0.0;
  return 100.0 *
         static_cast<double>(std::count_if(v.begin(), v.end(), [thr](double x) { return x <= thr; })) /
         static_cast<double>(v.size());
}
double pct(int a, int b) { return b > 0 ? 100.0 * a / b : 0.0; }

void append(SceneStats& all, const SceneStats& s) {
  auto cat = [](std::vector<double>& a, const std::vector<double>& b) {
    a.insert(a.end(), b.begin(), b.end());
  };
  cat(all.err_clean, s.err_clean);
  cat(all.err_clean_centres, s.err_clean_centres);
  cat(all.err_clean_edges, s.err_clean_edges);
  cat(all.err_report, s.err_report);
  cat(all.err_clean_all, s.err_clean_all);
  cat(all.ch_err_distances, s.ch_err_distances);
  cat(all.ch_err_constant, s.ch_err_constant);
  cat(all.ch_err_heading, s.ch_err_heading);
  all.raw_candidates.insert(all.raw_candidates.end(), s.raw_candidates.begin(), s.raw_candidates.end());
  all.map_size += s.map_size;
  all.trials += s.trials;
  all.ok += s.ok;
  all.ok_noheading += s.ok_noheading;
  all.dominant += s.dominant;
  all.no_candidates += s.no_candidates;
  all.ok_when_dominant += s.ok_when_dominant;
  all.ring_coverage += s.ring_coverage;
  all.ring_median_error_m += s.ring_median_error_m;
}

void printRow(std::ostream& os, const std::string& name, const SceneStats& s, int scenes, bool no_heading) {
  char buf[640];
  int mx = 0;
  for (int c : s.raw_candidates) mx = std::max(mx, c);
  std::snprintf(
      buf, sizeof buf,
      "%-18s lm %5zu  med %.3f m (centres %.3f, edges %.3f; report %.3f n=%zu) | reloc %5.1f%%  "
      "dominant %5.1f%%  no-dominant %5.1f%%  none %4.1f%%  cand<=%d%s | ring cov %3.0f%% err %.2f m | "
      "centre-heading >2 m: <=5deg %5.1f%% / %5.1f%% / %5.1f%%, mean %.1f / %.1f / %.1f deg "
      "(distances / constant / none)\n",
      name.c_str(), s.err_clean.size(), median(s.err_clean), median(s.err_clean_centres),
      median(s.err_clean_edges), median(s.err_report), s.err_report.size(), pct(s.ok, s.trials),
      pct(s.dominant, s.trials), 100.0 - pct(s.dominant, s.trials), pct(s.no_candidates, s.trials), mx,
      no_heading
          ? (" no-heading " + std::to_string(static_cast<int>(pct(s.ok_noheading, s.trials) + 0.5)) + "%")
                .c_str()
          : "",
      100.0 * s.ring_coverage / scenes, s.ring_median_error_m / scenes, share(s.ch_err_distances, 5.0),
      share(s.ch_err_constant, 5.0), share(s.ch_err_heading, 5.0), mean(s.ch_err_distances),
      mean(s.ch_err_constant), mean(s.ch_err_heading));
  os << buf;
}

int evalCommand(const std::vector<std::string>& args) {
  namespace po = natlm::cli::po;
  po::options_description desc("natlm landmarks eval");
  std::string source = "auto", config = natlm::cli::defaultConfigDir() + "/landmarks.yml", out;
  std::vector<std::string> presets, worlds;
  int randoms = 3;
  EvalOptions opt;
  bool no_occluders = false, skip_noheading = false;
  desc.add_options()("source", po::value(&source),
                     "sim, flat (the module's own flat world) or auto (sim if built)")(
      "preset", po::value(&presets)->multitoken(), "sim preset world(s), e.g. lab (repeatable)")(
      "world", po::value(&worlds)->multitoken(), "sim world file(s) (.yml)")(
      "random", po::value(&randoms), "number of random worlds (seeds seed..seed+N-1), default 3")(
      "trials", po::value(&opt.trials), "relocalisation trials per world (default 100)")(
      "seed", po::value(&opt.seed), "random seed (default 1)")(
      "views", po::value(&opt.views), "frames per relocalisation: 1, 3 (head pan +-40 deg) or 5 (+-40, +-80 deg)")(
      "heading-sigma", po::value(&opt.heading_sigma_deg),
      "error of the heading given to relocalisation, deg (3)")(
      "pose-noise-m", po::value(&opt.pose_noise_m), "error of the mapping robots' known positions, m (0)")(
      "pose-noise-deg", po::value(&opt.pose_noise_deg), "error of their known headings, deg (0)")(
      "no-occluders", po::bool_switch(&no_occluders), "sim: no robots or people in the frames")(
      "no-circles", po::bool_switch(&skip_noheading), "skip the relocalisation without heading")(
      "verbose", po::bool_switch(&opt.verbose), "per pair and trial details on stderr")(
      "config", po::value(&config), "landmarks config (default <config-dir>/landmarks.yml)")(
      "out", po::value(&out), "also write the table to this file");
  addMappingOptions(desc, opt);
  po::variables_map vm;
  if (auto rc = natlm::cli::parseOptions(args, desc, vm,
                                         "natlm landmarks eval [--preset NAME|--world CFG] [--random N] "
                                         "[--trials N] [--seed S] [--source sim|flat]"))
    return *rc;
  opt.no_heading = !skip_noheading;
  if (opt.trials < 1 || opt.mapping_pairs < 1 || opt.map_views < 1 || randoms < 0) {
    std::cerr << "natlm: --trials and --pairs must be >= 1, --random >= 0\n";
    return 2;
  }
  if (opt.views != 1 && opt.views != 3 && opt.views != 5) {
    std::cerr << "natlm: --views must be 1, 3 or 5 (got " << opt.views << ")\n";
    return 2;
  }
  LandmarksParams params;
  try {
    params = loadParams(config);
  } catch (const std::exception& e) {
    std::cerr << "natlm: " << e.what() << "\n";
    return 1;
  }
  // The scenes: sim presets / files / random worlds, or flat worlds.
  std::vector<std::unique_ptr<Scene>> scenes;
  try {
    const bool want_sim = source != "flat";
    std::vector<std::string> specs = presets;
    specs.insert(specs.end(), worlds.begin(), worlds.end());
    if (specs.empty() && want_sim) specs.push_back("lab");
    for (int i = 0; i < randoms; ++i)
      specs.push_back("random:" + std::to_string(opt.seed + static_cast<std::uint64_t>(i)));
    for (const std::string& s : specs) {
      std::unique_ptr<Scene> sc = want_sim ? makeSimScene(s, !no_occluders) : nullptr;
      if (!sc && source == "sim") {
        std::cerr << "natlm: built without the sim module; use --source flat\n";
        return 2;
      }
      if (!sc) {
        if (s.rfind("random:", 0) != 0) continue;  // presets and files are sim worlds
        sc = makeFlatScene(std::stoull(s.substr(7)), 3.0);
      }
      scenes.push_back(std::move(sc));
    }
  } catch (const std::exception& e) {
    std::cerr << "natlm: " << e.what() << "\n";
    return 1;
  }
  if (scenes.empty()) {
    std::cerr << "natlm: no scenes to evaluate\n";
    return 2;
  }
  std::optional<AtomicFile> file;  // (renamed over `out` after the table: a failed run leaves it alone)
  if (!out.empty()) {
    try {
      file.emplace(out);
    } catch (const WriteError& e) {
      std::cerr << "natlm: " << e.what() << "\n";
      return 1;
    }
  }
  SceneStats all;
  natlm::cli::Progress progress("landmarks eval", scenes.size());
  std::vector<std::pair<std::string, SceneStats>> rows;
  for (auto& sc : scenes) {
    EvalOptions o = opt;
    o.seed = opt.seed * 1000003ULL + rows.size();
    try {
      rows.emplace_back(sc->name(), runScene(*sc, params, o));
    } catch (const std::exception& e) {
      // Keep what was computed for the other scenes.
      std::cerr << "natlm: " << sc->name() << ": " << e.what() << "\n";
      progress.step();
      continue;
    }
    append(all, rows.back().second);
    progress.step();
  }
  progress.finish();
  for (const auto& [name, s] : rows) {
    printRow(std::cout, name, s, 1, opt.no_heading);
    if (file) printRow(file->stream(), name, s, 1, opt.no_heading);
  }
  printRow(std::cout, "all", all, static_cast<int>(rows.size()), opt.no_heading);
  if (file) {
    printRow(file->stream(), "all", all, static_cast<int>(rows.size()), opt.no_heading);
    try {
      file->commit();
    } catch (const WriteError& e) {
      std::cerr << "natlm: " << e.what() << "\n";
      return 1;
    }
  }
  return rows.size() == scenes.size() ? 0 : 1;
}

}  // namespace
}  // namespace natlm::landmarks::eval

NATLM_REGISTER_COMMAND(
    "landmarks eval",
    "Cooperative landmarks: triangulation error, relocalisation rate, ring distances (simulated)",
    natlm::landmarks::eval::evalCommand);
