// natlm evaluate: scores heading results (and pose sequences) against a dataset's ground truth.
// Thin glue: options, reading, printing; the figures come from heading_scoring / sequence_scoring.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <optional>

#include "natlm/cli/options.hpp"
#include "natlm/cli/progress.hpp"
#include "natlm/cli/registry.hpp"
#include "natlm/core/atomic_file.hpp"
#include "natlm/core/error.hpp"
#include "natlm/eval/heading_scoring.hpp"
#include "natlm/eval/plots.hpp"
#include "natlm/eval/results_io.hpp"
#include "natlm/eval/sequence_scoring.hpp"

namespace natlm::eval::cli {
namespace {

constexpr std::size_t kMaxMessages = 20;  // per kind; the rest are counted

void report(const std::vector<std::string>& msgs, const char* kind, const char* consequence) {
  for (std::size_t i = 0; i < msgs.size() && i < kMaxMessages; ++i)
    std::cerr << kind << ": " << msgs[i] << consequence << "\n";
  if (msgs.size() > kMaxMessages)
    std::cerr << kind << ": ... and " << msgs.size() - kMaxMessages << " more\n";
}

struct PlotOptions {
  std::string dir;
  int frames = 12;
  bool misses = false;
  std::string ringPath;
};

void writePlots(const dataset::Dataset& ds, const ResultsFile& results,
                const std::vector<HeadingScores>& scores, const PlotOptions& po) {
  const std::string& dir = po.dir;
  std::optional<ring::Ring> ring;
  if (!po.ringPath.empty()) ring = ring::loadRing(po.ringPath);  // (before any plot: a bad file fails first)
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw InputError(dir, 0, "", "cannot create plot folder: " + ec.message());
  const auto frames = po.misses ? missesToPlot(ds, scores, po.frames) : framesToPlot(ds, scores, po.frames);
  natlm::cli::Progress progress("plots", frames.size() + 1);
  std::size_t imageWarnings = 0;
  for (std::size_t i = 0; i < frames.size(); ++i) {
    std::string warning;
    const cv::Mat img =
        renderFramePlot(ds, *frames[i], results, scores, warning, {}, ring ? &*ring : nullptr);
    if (!warning.empty() && imageWarnings++ < kMaxMessages)
      std::cerr << "\nwarning: " << warning << " (grey box)\n";
    writePng((std::filesystem::path(dir) / framePlotName(static_cast<int>(i), frames[i]->image)).string(),
             img);
    progress.step();
  }
  writePng((std::filesystem::path(dir) / "summary.png").string(), renderSummaryPlot(scores));
  progress.step();
  progress.finish();
  std::cerr << "plots: " << frames.size() << (po.misses ? " missed" : "") << " frame(s) and summary.png in "
            << dir << "\n";
}

bool g_filtered = false;  // --min-distance dropped frames: their results are unmatched on purpose

int headings(const dataset::Dataset& ds, const std::string& resultsPath, std::vector<std::string> methods,
             const PlotOptions& plots, const std::string& jsonPath) {
  std::vector<std::string> inputs = dataset::inputFiles(ds);
  inputs.push_back(resultsPath);
  inputs.push_back(plots.ringPath);
  if (!jsonPath.empty()) refuseOutputOverInput(jsonPath, inputs, "--json");
  const ResultsFile results = readResults(resultsPath);
  report(results.errors, "error", " (line skipped)");
  report(results.warnings, "warning", "");
  const std::vector<std::string> present = methodsIn(results);
  if (methods.empty()) methods = present;
  if (methods.empty()) {
    std::cerr << "natlm evaluate: no usable line in " << resultsPath << "\n";
    // A common slip: a pose file from natlm track given as --results.
    std::ifstream in(resultsPath);
    std::string first;
    if (std::getline(in, first) && first.find("\"t_s\"") != std::string::npos &&
        first.find("\"robot\"") != std::string::npos)
      std::cerr << "natlm evaluate: " << resultsPath << " holds pose estimates (t_s, robot): use --poses\n";
    return 1;
  }
  std::vector<HeadingScores> scores;
  for (const auto& m : methods) {
    if (std::find(present.begin(), present.end(), m) == present.end()) {
      std::cerr << "natlm evaluate: no results for method \"" << m << "\" in " << resultsPath << "\n";
      return 1;
    }
    scores.push_back(scoreHeading(ds, results, m));
    const auto& s = scores.back();
    if (s.results_unmatched && !g_filtered)
      std::cerr << "warning: " << s.results_unmatched << " result(s) of \"" << m
                << "\" name images not in frames.csv\n";
  }
  std::cout << "dataset " << ds.name << ": " << ds.frames.size() << " frames, "
            << scores.front().frames_with_truth << " with a true centre-heading; results " << resultsPath
            << ": " << results.records.size() << " lines used, " << results.errors.size() << " skipped\n\n";
  printHeadingTable(std::cout, scores);
  if (!jsonPath.empty()) {
    AtomicFile os(jsonPath);
    writeHeadingJson(os.stream(), scores, ds.name);
    os.commit();
  }
  if (!plots.dir.empty()) writePlots(ds, results, scores, plots);
  std::size_t scored = 0, described = 0;
  for (const auto& s : scores) {
    scored += s.frames_scored;
    described += s.unscored.size();
  }
  if (scored == 0)
    std::cerr << "natlm evaluate: nothing scored: "
              << (scores.front().frames_with_truth == 0
                      ? "no frame of " + ds.pathOf("frames.csv") + " has a centre_heading_deg (ground truth)"
                      : std::string("no result matches a frame with ground truth"))
              << (described ? "; the last table says what each method found in the frames without it" : "")
              << "\n";
  return scored || described ? 0 : 1;
}

int sequence(const dataset::Dataset& ds, const std::string& posesPath, const std::string& jsonPath) {
  std::vector<std::string> inputs = dataset::inputFiles(ds);
  inputs.push_back(posesPath);
  if (!jsonPath.empty()) refuseOutputOverInput(jsonPath, inputs, "--json");
  const PosesFile poses = readPoses(posesPath);
  report(poses.errors, "error", " (line skipped)");
  const SequenceScores s = scoreSequence(ds, poses.poses);
  std::cout << "dataset " << ds.name << ": " << ds.sequence.size() << " sequence rows; poses " << posesPath
            << ": " << poses.poses.size() << " lines used, " << poses.errors.size() << " skipped\n\n";
  printSequenceTable(std::cout, s);
  if (!jsonPath.empty()) {
    AtomicFile os(jsonPath);
    writeSequenceJson(os.stream(), s, ds.name);
    os.commit();
  }
  return s.overall.scored ? 0 : 1;
}

int evaluate(const std::vector<std::string>& args) {
  namespace po = natlm::cli::po;
  po::options_description desc("natlm evaluate");
  std::string datasetDir, resultsPath, posesPath, jsonPath;
  std::vector<std::string> methods;
  PlotOptions plots;
  double minDistance = -1.0;
  desc.add_options()("dataset", po::value(&datasetDir)->required(), "dataset folder (dataset.yml)")(
      "results", po::value(&resultsPath), "heading results from 'natlm locate' (JSON Lines)")(
      "poses", po::value(&posesPath), "pose estimates of a sequence (JSON Lines)")(
      "method", po::value(&methods)->multitoken(),
      "methods to score (repeatable; default: all in the results)")(
      "plots", po::value(&plots.dir), "folder for per-frame plots and summary.png")(
      "plot-frames", po::value(&plots.frames), "how many frames to plot (default 12)")(
      "plot-misses", po::bool_switch(&plots.misses),
      "plot the frames the first method misses at the global maximum, the most confident first")(
      "ring", po::value(&plots.ringPath),
      "the ring the results came from: the plots then show it at the truth and at each argmax")(
      "json", po::value(&jsonPath), "write every figure to this JSON file")(
      "min-distance", po::value(&minDistance),
      "score only frames whose true position is more than this many metres from the centre (parallax)");
  po::variables_map vm;
  const std::string usage =
      "natlm evaluate --dataset DIR --results RESULTS.jsonl [--method NAME ...] [--plots DIR [--plot-frames "
      "K] [--plot-misses] [--ring RING]] [--json FILE]\n       natlm evaluate --dataset DIR --poses "
      "POSES.jsonl [--json FILE]";
  if (auto rc = natlm::cli::parseOptions(args, desc, vm, usage)) return *rc;
  if (resultsPath.empty() == posesPath.empty()) {
    std::cerr << "natlm evaluate: give exactly one of --results or --poses\nusage: " << usage << "\n";
    return 2;
  }
  if (plots.frames < 0 || plots.frames > 10000) {
    std::cerr << "natlm evaluate: --plot-frames must be in 0..10000\n";
    return 2;
  }
  dataset::Dataset ds = dataset::loadDataset(datasetDir);
  report(ds.row_errors, "error", " (row skipped)");
  if (vm.count("min-distance")) {
    if (!(minDistance >= 0.0)) {
      std::cerr << "natlm evaluate: --min-distance must be >= 0\n";
      return 2;
    }
    const std::size_t before = ds.frames.size();
    g_filtered = true;
    std::erase_if(ds.frames, [&](const dataset::FrameRecord& f) {
      return !f.truth || std::hypot(f.truth->x_m, f.truth->y_m) <= minDistance;
    });
    std::cerr << "natlm evaluate: " << ds.frames.size() << " of " << before << " frames are more than "
              << minDistance << " m from the centre\n";
  }
  if ((plots.misses || !plots.ringPath.empty()) && plots.dir.empty()) {
    std::cerr << "natlm evaluate: --plot-misses and --ring draw plots: give --plots DIR too\n";
    return 2;
  }
  if (!resultsPath.empty()) return headings(ds, resultsPath, methods, plots, jsonPath);
  return sequence(ds, posesPath, jsonPath);
}

}  // namespace
}  // namespace natlm::eval::cli

NATLM_REGISTER_COMMAND("evaluate", "Score heading results or pose sequences against a dataset's truth",
                       natlm::eval::cli::evaluate);
