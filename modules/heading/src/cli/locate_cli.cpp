// natlm locate: a heading likelihood for every frame of a dataset, per method, as JSON Lines.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <iostream>

#include "natlm/cli/options.hpp"
#include "natlm/cli/progress.hpp"
#include "natlm/cli/registry.hpp"
#include "natlm/core/atomic_file.hpp"
#include "natlm/dataset/results_writer.hpp"
#include "natlm/heading/estimator.hpp"
#include "natlm/horizon/params.hpp"
#include "natlm/ring/ring.hpp"
#include "pipeline.hpp"

namespace natlm::heading::cli {
namespace {

std::vector<std::string> expandMethods(const std::vector<std::string>& asked) {
  std::vector<std::string> out;
  for (const auto& m : asked) {
    if (m == "all") {
      for (const auto& n : methodNames())
        if (std::find(out.begin(), out.end(), n) == out.end()) out.push_back(n);
    } else if (std::find(out.begin(), out.end(), m) == out.end()) {
      out.push_back(m);
    }
  }
  return out;
}

int locate(const std::vector<std::string>& args) {
  namespace po = natlm::cli::po;
  po::options_description desc("natlm locate");
  std::string datasetDir, ringPath, out, configDir = natlm::cli::defaultConfigDir();
  std::vector<std::string> methods;
  bool noOccluders = false;
  desc.add_options()("dataset", po::value(&datasetDir)->required(), "dataset folder (dataset.yml)")(
      "ring", po::value(&ringPath)->required(), "ring file from 'natlm ring build'")(
      "method", po::value(&methods)->multitoken(),
      "binning, xcorr, default, all (repeatable; default: default)")("out", po::value(&out)->required(),
                                                                     "results file to write (JSON Lines)")(
      "config-dir", po::value(&configDir), "folder with horizon.yml, ring.yml, heading.yml")(
      "no-occluders", po::bool_switch(&noOccluders),
      "ignore frames.csv's occluders column (the detectors' boxes; used when present)");
  po::variables_map vm;
  if (auto rc =
          natlm::cli::parseOptions(args, desc, vm,
                                   "natlm locate --dataset DIR --ring RING --method NAME [--method NAME ...] "
                                   "--out RESULTS.jsonl"))
    return *rc;
  if (methods.empty()) methods = {"default"};
  methods = expandMethods(methods);

  const Configs cfg = loadConfigs(configDir);
  const horizon::HorizonSampler sampler(horizon::loadSamplerParams(cfg.horizon));
  const int bins = cfg.heading.integer("bins", 8, 3600);
  const ring::Ring ring = loadRingFor(sampler, ringPath);
  const dataset::Dataset ds = dataset::loadDataset(datasetDir);
  std::vector<std::unique_ptr<Estimator>> est;
  for (const auto& m : methods) {
    est.push_back(makeEstimator(m, &cfg.heading));
    // (the scans' row offsets are reference pixels, or the camera's own when there is no reference)
    const double ref = sampler.params().reference_focal_px;
    est.back()->setRowFocalPx(ref > 0.0 ? ref : ds.camera.fx);
    est.back()->prepare(ring);
  }
  std::vector<std::string> inputs = dataset::inputFiles(ds);
  inputs.push_back(ringPath);
  refuseOutputOverInput(out, inputs, "--out");
  AtomicFile results(out);  // (renamed over `out` at the end: a failed run leaves an old file as it was)
  std::ostream& os = results.stream();
  int errors = static_cast<int>(ds.row_errors.size());
  for (const auto& e : ds.row_errors) std::cerr << "error: " << e << " (row skipped)\n";
  const std::string csv = ds.pathOf("frames.csv");
  HorizonScan scan;
  HeadingLikelihood h;
  h.p.assign(static_cast<std::size_t>(bins), 0.0f);
  std::vector<double> total(est.size(), 0.0);
  std::vector<std::vector<double>> horizon(est.size());  // each method's horizon offsets, degrees
  double sampling = 0.0;  // the horizon sampler's time, which a firmware pays once per frame
  std::size_t sampled = 0;
  std::size_t done = 0, blind = 0, boxedFrames = 0;
  long long boxedSamples = 0, boxedTotal = 0;  // band samples the occluder boxes removed, of all
  natlm::cli::Progress progress("locate", ds.frames.size());
  for (const auto& fr : ds.frames) {
    progress.step();
    try {
      double sampleUs = 0.0;
      scanRow(ds, sampler, fr.image, fr.horizon, fr.line, csv, scan, &sampleUs,
              noOccluders ? nullptr : &fr.occluders);
      sampling += sampleUs;
      ++sampled;
      if (!noOccluders && !fr.occluders.empty()) {
        ++boxedFrames;
        boxedSamples += sampler.boxedSamples();
        boxedTotal += static_cast<long long>(scan.rows) * scan.cols;
      }
    } catch (const horizon::NoHorizonInView& e) {
      // The view says nothing about the heading: every method's answer is a flat distribution.
      if (blind++ < 3)
        std::cerr << "\nnote: " << csv << ":" << fr.line << ": " << e.what() << ": flat likelihood written\n";
      h.p.assign(static_cast<std::size_t>(bins), 1.0f / static_cast<float>(bins));
      h.n_modes = 0;
      for (std::size_t m = 0; m < est.size(); ++m) dataset::writeResultLine(os, fr.image, methods[m], h, 0.0);
      ++done;
      continue;
    } catch (const InputError& e) {
      std::cerr << "\nerror: " << e.what() << " (frame skipped)\n";
      ++errors;
      continue;
    }
    for (std::size_t m = 0; m < est.size(); ++m) {
      h.p.assign(static_cast<std::size_t>(bins), 0.0f);
      const auto t0 = std::chrono::steady_clock::now();
      est[m]->estimate(scan, h);
      const double us =
          std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count();
      total[m] += us;
      if (h.horizon_offset_deg != 0.0f) horizon[m].push_back(h.horizon_offset_deg);
      dataset::writeResultLine(os, fr.image, methods[m], h, us);
    }
    results.check();  // (a full disk stops the run, naming the file)
    ++done;
  }
  progress.finish();
  results.commit();
  std::printf("located %zu of %zu frames (%d errors) -> %s\n", done, ds.frames.size(), errors, out.c_str());
  if (blind > 0)
    std::printf(
        "  %zu frame(s) show no horizon (outside the image, or rolled past 78 deg): flat likelihood\n",
        blind);
  if (boxedFrames > 0)
    std::printf("  %zu frame(s) with occluder boxes: %.1f%% of their band samples ignored\n", boxedFrames,
                100.0 * static_cast<double>(boxedSamples) / static_cast<double>(std::max(1LL, boxedTotal)));
  if (sampled > 0)
    std::printf("  sampling the band (before any method) mean %.1f us per frame\n",
                sampling / static_cast<double>(sampled));
  for (std::size_t m = 0; m < est.size(); ++m)
    std::printf("  %-10s mean %.1f us per frame\n", methods[m].c_str(),
                done ? total[m] / static_cast<double>(done) : 0.0);
  for (std::size_t m = 0; m < est.size(); ++m) {
    // The horizon the method found against the kinematic one: a steady offset is a head calibration
    // that is off (or a ring recorded with the horizon elsewhere).
    auto& v = horizon[m];
    if (v.empty()) continue;
    std::sort(v.begin(), v.end());
    auto q = [&](double f) {
      return v[std::min(v.size() - 1, static_cast<std::size_t>(f * static_cast<double>(v.size())))];
    };
    std::printf(
        "  %-10s horizon found %+.2f deg below the kinematic one (median of %zu frames; 10-90%%: %+.2f to "
        "%+.2f)\n",
        methods[m].c_str(), q(0.5), v.size(), q(0.1), q(0.9));
  }
  if (errors > 0)
    std::fprintf(stderr, "natlm locate: %d frame(s) or row(s) failed (named above); the %zu others are in %s\n",
                 errors, done, out.c_str());
  return errors > 0 ? 1 : 0;
}

}  // namespace
}  // namespace natlm::heading::cli

NATLM_REGISTER_COMMAND("locate", "Estimate a heading likelihood for every frame of a dataset, per method",
                       natlm::heading::cli::locate);
