// natlm track: the multi-hypothesis filter over a dataset's sequence, pose estimates as JSON Lines.
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "natlm/cli/options.hpp"
#include "natlm/cli/registry.hpp"
#include "natlm/core/atomic_file.hpp"
#include "natlm/core/config.hpp"
#include "natlm/core/error.hpp"
#include "natlm/core/install_dirs.hpp"
#include "natlm/mhkf/params.hpp"
#include "natlm/mhkf/simulated_heading.hpp"
#include "natlm/mhkf/track.hpp"
#include "track_dataset.hpp"
#ifdef NATLM_MHKF_HAVE_EVAL
#include "natlm/eval/sequence_scoring.hpp"
#endif
#ifdef NATLM_MHKF_HAVE_VISION
#include "vision_heading.hpp"
#endif

namespace {

namespace po = natlm::cli::po;

#ifdef NATLM_MHKF_HAVE_EVAL
// The evidence behind a recovery: the last change of the robot's output between the event and the
// start of its good stretch (its origin names the test or signal that brought that hypothesis in).
std::string evidenceFor(const natlm::mhkf::TrackSummary& sum, int robot, double t0_s,
                        std::optional<double> recover_s) {
  if (!recover_s) return "-";
  const double t1 = t0_s + *recover_s + 1e-6;
  const natlm::mhkf::OutputSwitch* last = nullptr;
  for (const auto& w : sum.switches)
    if (w.robot == robot && w.t_s >= t0_s - 1e-6 && w.t_s <= t1) last = &w;
  if (!last)
    return *recover_s < 1e-6 ? "none needed (the output was right)"
                             : "no switch (the updates moved the output)";
  char buf[160];
  if (last->origin_nats > 0.0)
    std::snprintf(buf, sizeof buf, "%s, %.1f nats, at %.2f s", natlm::mhkf::originName(last->origin),
                  last->origin_nats, last->t_s);
  else
    std::snprintf(buf, sizeof buf, "%s, at %.2f s", natlm::mhkf::originName(last->origin), last->t_s);
  return buf;
}

void printRecoveries(const natlm::dataset::Dataset& ds, const natlm::mhkf::TrackSummary& sum) {
  std::vector<natlm::eval::PoseRecord> poses;
  poses.reserve(sum.estimates.size());
  for (const auto& e : sum.estimates) {
    natlm::eval::PoseRecord r;
    r.t_s = e.t_s;
    r.robot = e.robot;
    r.x_m = e.x_m;
    r.y_m = e.y_m;
    r.heading_deg = e.heading_deg;
    poses.push_back(r);
  }
  const natlm::eval::SequenceScores sc = natlm::eval::scoreSequence(ds, poses);
  std::cout << "\n";
  natlm::eval::printSequenceTable(std::cout, sc);
  if (sc.kidnaps.empty() && sc.flips.empty()) return;
  std::cout
      << "\nrecoveries: per kidnap or flip, the time to recovery and the evidence behind the output that "
         "recovered\n";
  std::printf("%-6s %8s  %-15s %10s  %s\n", "robot", "t s", "event", "recover s", "evidence");
  for (const auto& k : sc.kidnaps)
    std::printf("%-6d %8.2f  %-15s %10s  %s\n", k.robot, k.t_s, k.mirrored ? "kidnap (mirror)" : "kidnap",
                k.recover_s ? std::to_string(*k.recover_s).substr(0, 5).c_str() : "never",
                evidenceFor(sum, k.robot, k.t_s, k.recover_s).c_str());
  for (const auto& f : sc.flips)
    std::printf("%-6d %8.2f  %-15s %10s  %s\n", f.robot, f.t_s, "flip",
                f.recover_s ? std::to_string(*f.recover_s).substr(0, 5).c_str() : "never",
                evidenceFor(sum, f.robot, f.t_s, f.recover_s).c_str());
}
#endif

/// mhkf.yml in $NATLM_CONFIG_DIR, else the installed or source config folder (install_dirs.hpp).
std::string defaultConfig() {
  if (const char* d = std::getenv("NATLM_CONFIG_DIR"); d && *d) return std::string(d) + "/mhkf.yml";
  return natlm::defaultConfigDir() + "/mhkf.yml";
}

int track(const std::vector<std::string>& args) {
  po::options_description desc("natlm track");
  po::variables_map vm;
  std::string dataset, ring, out_path, config, method;
  double sim_sigma = 0.0;
  std::uint64_t seed = 1;
  desc.add_options()("dataset", po::value(&dataset)->required(),
                     "dataset folder with a sequence (sequence.csv)")(
      "ring", po::value(&ring), "ring file (natlm ring build) for rows with images")(
      "out", po::value(&out_path)->required(), "pose estimates, JSON Lines (one per sequence row)")(
      "no-heading", "ignore heading likelihoods (the symmetric baseline)")(
      "config", po::value(&config)->default_value(defaultConfig()), "filter parameters (config/mhkf.yml)")(
      "method", po::value(&method)->default_value("default"), "heading estimator for rows with images")(
      "simulated-heading", po::value(&sim_sigma),
      "SIMULATION AID (off by default): synthesise likelihoods from the truth centre_heading_deg with this "
      "noise, degrees, plus wrong modes and flat frames")("seed", po::value(&seed)->default_value(1),
                                                          "random seed of --simulated-heading");
  if (auto rc =
          natlm::cli::parseOptions(args, desc, vm,
                                   "natlm track --dataset DIR --ring RING --out POSES.jsonl [--no-heading] "
                                   "[--simulated-heading SIGMA_DEG] [--config FILE]"))
    return *rc;
  try {
    natlm::mhkf::MhkfParams params = natlm::mhkf::loadParams(natlm::Config::load(config));
    if (vm.count("no-heading")) params.use_heading = false;
    const natlm::dataset::Dataset ds = natlm::dataset::loadDataset(dataset);
    const natlm::mhkf::DatasetTrack input = natlm::mhkf::trackInputFrom(ds);
    for (const auto& e : ds.row_errors) std::cerr << "natlm track: skipped row: " << e << "\n";
    if (ds.sequence.empty()) {
      std::cerr << "natlm track: " << dataset << " has no sequence (dataset.yml must name sequence: ...)\n";
      return 1;
    }
    if (!ring.empty()) {
#ifdef NATLM_MHKF_HAVE_VISION
      // The ring's distances (if it knows them) drive the centre-heading model (docs/mhkf.md).
      std::cerr << "natlm track: "
                << natlm::mhkf::applyRingDistances(params, natlm::mhkf::ringDistances(ring)) << "\n";
#endif
    } else {
      std::cerr << "natlm track: centre-heading model: configured, "
                << natlm::mhkf::describeSurround(params.surround) << " (no --ring)\n";
    }
    std::unique_ptr<natlm::mhkf::HeadingSource> source;
    if (vm.count("simulated-heading")) {
      if (!(sim_sigma > 0.0 && sim_sigma <= 90.0)) {
        std::cerr << "natlm track: --simulated-heading must be in (0, 90] degrees\n";
        return 2;
      }
      natlm::mhkf::SimulatedHeadingParams sp;
      sp.sigma_deg = sim_sigma;
      sp.seed = seed;
      source = std::make_unique<natlm::mhkf::SimulatedHeadingSource>(sp);
    } else if (!ring.empty()) {
#ifdef NATLM_MHKF_HAVE_VISION
      // horizon.yml and heading.yml from the folder of mhkf.yml, as natlm locate reads them.
      std::string dir = std::filesystem::path(config).parent_path().string();
      if (dir.empty()) dir = ".";
      source = natlm::mhkf::makeVisionHeading(ds, ring, method, dir);
#else
      std::cerr << "natlm track: this build has no horizon/ring/heading modules; use --simulated-heading\n";
      return 1;
#endif
    } else if (params.use_heading) {
      std::cerr << "natlm track: no --ring and no --simulated-heading: running without heading likelihoods\n";
    }
    std::vector<std::string> inputs = natlm::dataset::inputFiles(ds);
    inputs.push_back(ring);
    inputs.push_back(config);
    natlm::refuseOutputOverInput(out_path, inputs, "--out");
    natlm::AtomicFile out(out_path);  // (renamed over out_path at the end; throws naming it)
    const auto sum = natlm::mhkf::runTrack(input.input, params, source.get(), out.stream());
    out.commit();
    std::cout << "natlm track: " << sum.rows << " rows, " << sum.feature_updates << " feature updates, "
              << sum.heading_updates << " heading updates, " << sum.reseeds << " re-seeds ("
              << sum.heading_reseeds << " by the heading's test, " << sum.feature_reseeds
              << " by the features'), " << sum.twins << " mirrored twins by the heading's test, "
              << sum.rejected_inputs << " rejected inputs -> " << out_path << "\n";
    if (input.unknown_feature_kinds)
      std::cerr << "natlm track: " << input.unknown_feature_kinds
                << " observations of unknown kind ignored\n";
    if (sum.with_truth > 0) {
      using natlm::mhkf::quantile;
      std::printf(
          "truth on %zu rows: position error median %.3f m, p95 %.3f m; heading error median %.2f deg, "
          "p95 %.2f deg; correct half %.2f %%\n",
          sum.with_truth, quantile(sum.position_error_m, 0.5), quantile(sum.position_error_m, 0.95),
          quantile(sum.heading_error_deg, 0.5), quantile(sum.heading_error_deg, 0.95),
          100.0 * static_cast<double>(sum.correct_half) / static_cast<double>(sum.with_truth));
#ifdef NATLM_MHKF_HAVE_EVAL
      printRecoveries(ds, sum);
#endif
    }
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "natlm track: " << e.what() << "\n";
    return 1;
  }
}

}  // namespace

NATLM_REGISTER_COMMAND("track",
                       "Run the multi-hypothesis filter over a sequence; pose estimates as JSON Lines",
                       track);
