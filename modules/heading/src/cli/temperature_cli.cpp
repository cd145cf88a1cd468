// natlm heading temperature: fit the default method's temperature to a team's own frames with known
// centre-headings (a lab or venue recording with a pose reference), so that its likelihoods are as
// honest on that camera and field as the shipped value is on the project's simulated worlds.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <sstream>

#include "natlm/cli/options.hpp"
#include "natlm/cli/progress.hpp"
#include "natlm/cli/registry.hpp"
#include "natlm/core/angles.hpp"
#include "natlm/core/error.hpp"
#include "natlm/heading/position_matcher.hpp"
#include "natlm/horizon/params.hpp"
#include "natlm/ring/ring.hpp"
#include "pipeline.hpp"

namespace natlm::heading::cli {
namespace {

// Negative log density per degree at the truth, and whether the maximum is within 5 degrees of it:
// the definitions of `natlm evaluate` (modules/eval/src/heading_scoring.cpp; the CLI test checks
// that both print the same NLL).
struct Score {
  double nll = 0.0, peakMass = 0.0;
  bool hit = false;
};
Score scoreAt(const std::vector<float>& p, double truthDeg) {
  const int n = static_cast<int>(p.size());
  const double binDeg = 360.0 / n;
  const int k = static_cast<int>(std::floor(wrap360(truthDeg) / binDeg + 0.5)) % n;
  Score s;
  s.nll = -std::log(std::max(static_cast<double>(p[static_cast<std::size_t>(k)]), 1e-12) / binDeg);
  const auto top = static_cast<int>(std::max_element(p.begin(), p.end()) - p.begin());
  s.hit = angularDistance(top * binDeg, truthDeg) <= 5.0 + 1e-9;
  const int w = static_cast<int>(std::floor(5.0 / binDeg + 1e-9));
  for (int d = -w; d <= w; ++d) s.peakMass += p[static_cast<std::size_t>(wrapIndex(top + d, n))];
  return s;
}

std::vector<double> parseList(const std::string& text) {
  std::vector<double> out;
  std::stringstream ss(text);
  std::string item;
  while (std::getline(ss, item, ',')) {
    std::size_t used = 0;
    double v = 0.0;
    try {
      v = std::stod(item, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used == 0 || !(v > 0.0 && v <= 100.0))
      throw InputError("--temperatures", 0, item, "each temperature must be a number in (0, 100]");
    out.push_back(v);
  }
  return out;
}

int temperature(const std::vector<std::string>& args) {
  namespace po = natlm::cli::po;
  po::options_description desc("natlm heading temperature");
  std::string datasetDir, ringPath, configDir = natlm::cli::defaultConfigDir(),
                                    list = "0.4,0.5,0.6,0.7,0.8,0.9,1.0,1.1,1.2,1.4,1.6,2.0";
  desc.add_options()(
      "dataset", po::value(&datasetDir)->required(),
      "dataset folder whose frames.csv has centre_heading_deg (a recording with a pose reference)")(
      "ring", po::value(&ringPath)->required(), "ring file from 'natlm ring build'")(
      "config-dir", po::value(&configDir), "folder with horizon.yml, ring.yml, heading.yml")(
      "temperatures", po::value(&list), "comma-separated temperatures to try (the configured one is added)");
  po::variables_map vm;
  if (auto rc = natlm::cli::parseOptions(
          args, desc, vm, "natlm heading temperature --dataset DIR --ring RING [--temperatures 0.6,0.8,1.0]"))
    return *rc;
  const Configs cfg = loadConfigs(configDir);
  const PositionMatcher::Params base = loadDefaultParams(&cfg.heading);
  std::vector<double> temps = parseList(list);
  temps.push_back(base.plain.temperature);
  std::sort(temps.begin(), temps.end());
  temps.erase(std::unique(temps.begin(), temps.end()), temps.end());

  const horizon::HorizonSampler sampler(horizon::loadSamplerParams(cfg.horizon));
  const ring::Ring ring = loadRingFor(sampler, ringPath);
  const dataset::Dataset ds = dataset::loadDataset(datasetDir);
  const std::string csv = ds.pathOf("frames.csv");
  // Every frame with a truth is sampled once and kept (a few hundred kB per frame).
  std::vector<HorizonScan> scans;
  std::vector<double> truths;
  std::size_t noTruth = 0, skipped = 0;
  {
    natlm::cli::Progress progress("sampling", ds.frames.size());
    for (const auto& fr : ds.frames) {
      progress.step();
      if (!fr.centre_heading_deg) {
        ++noTruth;
        continue;
      }
      HorizonScan scan;
      try {
        scanRow(ds, sampler, fr.image, fr.horizon, fr.line, csv, scan, nullptr, &fr.occluders);
      } catch (const horizon::NoHorizonInView&) {
        ++skipped;  // a flat likelihood at every temperature: says nothing about it
        continue;
      } catch (const InputError& e) {
        std::cerr << "\nerror: " << e.what() << " (frame skipped)\n";
        ++skipped;
        continue;
      }
      scans.push_back(std::move(scan));
      truths.push_back(*fr.centre_heading_deg);
    }
    progress.finish();
  }
  if (scans.empty())
    throw InputError(
        csv, 0, "centre_heading_deg",
        noTruth > 0 ? "no frame has a true centre-heading: the temperature needs frames with a pose reference"
                    : "no frame could be sampled");
  std::printf("%zu frames with a true centre-heading (%zu without, %zu skipped) in %s\n", scans.size(),
              noTruth, skipped, csv.c_str());
  std::printf("%-12s %-9s %-11s %-22s\n", "temperature", "NLL/deg", "global max", "mass 5 deg at the peak");
  double bestT = base.plain.temperature, bestNll = 1e300, shippedNll = 0.0;
  natlm::cli::Progress progress("temperatures", temps.size() * scans.size());
  for (double t : temps) {
    PositionMatcher::Params p = base;
    p.plain.temperature = p.warped.temperature = t;
    PositionMatcher est(p);
    est.prepare(ring);
    HeadingLikelihood h;
    h.p.assign(static_cast<std::size_t>(p.plain.bins), 0.0f);
    double nll = 0.0, mass = 0.0;
    int hits = 0;
    for (std::size_t i = 0; i < scans.size(); ++i) {
      progress.step();
      est.estimate(scans[i], h);
      const Score s = scoreAt(h.p, truths[i]);
      nll += s.nll;
      mass += s.peakMass;
      hits += s.hit;
    }
    const double n = static_cast<double>(scans.size());
    nll /= n;
    if (nll < bestNll) {
      bestNll = nll;
      bestT = t;
    }
    if (t == base.plain.temperature) shippedNll = nll;
    std::printf("%-12.3g %-9.3f %-11s %.3f (hit rate %.3f)%s\n", t, nll,
                (std::to_string(static_cast<int>(std::lround(100.0 * hits / n))) + "%").c_str(), mass / n,
                hits / n, t == base.plain.temperature ? "   <- configured" : "");
  }
  progress.finish();
  std::printf("lowest NLL at temperature %.3g (%.3f per degree; configured %.3g: %.3f)\n", bestT, bestNll,
              base.plain.temperature, shippedNll);
  if (bestT == temps.front() || bestT == temps.back())
    std::printf("note: the best temperature is at the end of the list tried: extend --temperatures\n");
  if (bestT != base.plain.temperature)
    std::printf("to use it: set default.temperature: %.3g in %s/heading.yml\n", bestT, configDir.c_str());
  return 0;
}

}  // namespace
}  // namespace natlm::heading::cli

NATLM_REGISTER_COMMAND(
    "heading temperature",
    "Fit the default method's temperature to frames with known centre-headings (lowest NLL)",
    natlm::heading::cli::temperature);
