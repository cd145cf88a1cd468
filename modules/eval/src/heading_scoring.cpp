// Heading scoring (dataset-format.md "Scoring"; the source report's section 4.3 table).
#include "natlm/eval/heading_scoring.hpp"

#include <algorithm>
#include <cmath>
#include <unordered_map>

#include "natlm/core/angles.hpp"
#include "stats.hpp"

namespace natlm::eval {
namespace {
// Angles are compared with a hair of slack so that a maximum exactly 5 deg away (bin centres are
// k*360/N, computed in floating point) counts as "within 5 deg".
constexpr double kAngleSlackDeg = 1e-9;
}  // namespace

std::size_t argmaxBin(const std::vector<double>& p) {
  return static_cast<std::size_t>(std::max_element(p.begin(), p.end()) - p.begin());
}

std::vector<double> localMaximaDeg(const std::vector<double>& p) {
  std::vector<double> out;
  const std::size_t n = p.size();
  if (n < 3) return out;
  // Start at the first bin that begins a run (differs from its left neighbour); none: flat.
  std::size_t start = n;
  for (std::size_t k = 0; k < n; ++k)
    if (p[k] != p[(k + n - 1) % n]) {
      start = k;
      break;
    }
  if (start == n) return out;
  const double binDeg = 360.0 / static_cast<double>(n);
  std::size_t a = start, covered = 0;
  while (covered < n) {
    std::size_t len = 1;
    while (len < n && p[(a + len) % n] == p[a]) ++len;
    const double left = p[(a + n - 1) % n], right = p[(a + len) % n];
    if (p[a] > left && p[a] > right) {
      // The run's centre: a + (len-1)/2 bins, possibly half-way between two bin centres.
      out.push_back(wrap360((static_cast<double>(a) + 0.5 * static_cast<double>(len - 1)) * binDeg));
    }
    covered += len;
    a = (a + len) % n;
  }
  return out;
}

double massWithinDeg(const std::vector<double>& p, double centre_deg, double radius_deg) {
  double m = 0.0;
  for (std::size_t k = 0; k < p.size(); ++k)
    if (angularDistance(binCentreDeg(k, p.size()), centre_deg) <= radius_deg + kAngleSlackDeg) m += p[k];
  return m;
}

double massOnHalf(const std::vector<double>& p, double truth_deg) {
  double m = 0.0;
  for (std::size_t k = 0; k < p.size(); ++k) {
    const double d = angularDistance(binCentreDeg(k, p.size()), truth_deg);
    if (d < kHalfDeg - kAngleSlackDeg)
      m += p[k];
    else if (d <= kHalfDeg + kAngleSlackDeg)
      m += 0.5 * p[k];
  }
  return m;
}

double negLogDensityPerDeg(const std::vector<double>& p, double truth_deg) {
  const auto n = static_cast<long>(p.size());
  const double binDeg = 360.0 / static_cast<double>(n);
  // Bin k covers [k - 1/2, k + 1/2) bin widths around its centre k*360/N.
  const long k = static_cast<long>(std::floor(wrap360(truth_deg) / binDeg + 0.5)) % n;
  const double prob = std::max(p[static_cast<std::size_t>(k)], kProbabilityFloor);
  return -std::log(prob / binDeg);
}

FrameScore describeFrame(const std::vector<double>& p, std::optional<double> confidence) {
  FrameScore f;
  f.truth_deg = f.error_deg = f.signed_error_deg = f.mass_near_truth = f.nll = detail::kNaN;
  const std::size_t k = argmaxBin(p);
  f.argmax_deg = binCentreDeg(k, p.size());
  f.mass_near_peak = massWithinDeg(p, f.argmax_deg, kHitToleranceDeg);
  f.peak_bin = p[k];
  f.confidence = confidence ? *confidence : p[k];
  return f;
}

FrameScore scoreFrame(const std::vector<double>& p, double truth_deg, std::optional<double> confidence) {
  FrameScore f = describeFrame(p, confidence);
  f.truth_deg = wrap360(truth_deg);
  f.error_deg = angularDistance(f.argmax_deg, f.truth_deg);
  f.signed_error_deg = wrap180(f.argmax_deg - f.truth_deg);
  f.global_hit = f.error_deg <= kHitToleranceDeg + kAngleSlackDeg;
  // The global maximum is also a local one (report 4.3: local % >= global %), even on a plateau.
  f.local_hit = f.global_hit;
  for (double m : localMaximaDeg(p))
    if (angularDistance(m, f.truth_deg) <= kHitToleranceDeg + kAngleSlackDeg) f.local_hit = true;
  f.mass_near_truth = massWithinDeg(p, f.truth_deg, kHitToleranceDeg);
  f.correct_half = f.error_deg < kHalfDeg - kAngleSlackDeg;
  f.mass_correct_half = massOnHalf(p, f.truth_deg);
  f.nll = negLogDensityPerDeg(p, f.truth_deg);
  return f;
}

UnscoredFigures summariseUnscored(const std::vector<FrameScore>& frames, std::size_t bins) {
  using namespace detail;
  UnscoredFigures u;
  u.frames = frames.size();
  std::vector<double> conf, mass, elapsed;
  std::size_t clear = 0, flat = 0;
  for (const auto& f : frames) {
    conf.push_back(f.confidence);
    mass.push_back(f.mass_near_peak);
    elapsed.push_back(f.elapsed_us);
    clear += f.mass_near_peak >= 0.5;
    flat += f.peak_bin < 1.5 / static_cast<double>(std::max<std::size_t>(bins, 1));
  }
  u.median_confidence = median(conf);
  u.median_mass_near_peak = median(mass);
  u.clear_peak_pct = pct(clear, frames.size());
  u.flat_pct = pct(flat, frames.size());
  u.mean_elapsed_us = mean(elapsed);
  u.p95_elapsed_us = percentile(elapsed, 0.95);
  return u;
}

HeadingFigures summariseFrames(const std::vector<FrameScore>& frames) {
  using namespace detail;
  HeadingFigures g;
  g.frames = frames.size();
  std::size_t local = 0, global = 0, within = 0, half = 0;
  std::vector<double> err, mass, nll, elapsed, near, halfMass;
  for (const auto& f : frames) {
    local += f.local_hit;
    half += f.correct_half;
    halfMass.push_back(f.mass_correct_half);
    global += f.global_hit;
    if (f.error_deg <= kWithinDeg + kAngleSlackDeg) {
      ++within;
      near.push_back(f.signed_error_deg);
    }
    err.push_back(f.error_deg);
    mass.push_back(f.mass_near_truth);
    nll.push_back(f.nll);
    elapsed.push_back(f.elapsed_us);
  }
  g.local_pct = pct(local, frames.size());
  g.global_pct = pct(global, frames.size());
  g.ratio_pct = local ? 100.0 * static_cast<double>(global) / static_cast<double>(local) : kNaN;
  g.median_error_deg = median(err);
  g.within10_pct = pct(within, frames.size());
  g.bias_deg = near.empty() ? kNaN : median(near);
  g.bias_frames = near.size();
  g.mean_mass_near_truth = mean(mass);
  g.mean_nll = mean(nll);
  g.correct_half_pct = pct(half, frames.size());
  g.mean_mass_correct_half = mean(halfMass);
  g.mean_elapsed_us = mean(elapsed);
  g.p95_elapsed_us = percentile(elapsed, 0.95);
  g.sd_elapsed_us = kNaN;
  if (elapsed.size() > 1) {
    double ss = 0.0;
    for (double e : elapsed) ss += (e - g.mean_elapsed_us) * (e - g.mean_elapsed_us);
    g.sd_elapsed_us = std::sqrt(ss / static_cast<double>(elapsed.size() - 1));
  }
  // Most confident half: ceil(n/2) frames by confidence, ties in frames.csv order.
  std::vector<std::size_t> order(frames.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return frames[a].confidence > frames[b].confidence; });
  const std::size_t top = (frames.size() + 1) / 2;
  std::size_t hits = 0;
  for (std::size_t i = 0; i < top; ++i) {
    hits += frames[order[i]].global_hit;
    g.confident_wrong_half += !frames[order[i]].correct_half;
  }
  g.confident_frames = top;
  g.confident_half_pct = pct(hits, top);
  return g;
}

std::vector<std::string> methodsIn(const ResultsFile& results) {
  std::vector<std::string> m;
  for (const auto& r : results.records)
    if (std::find(m.begin(), m.end(), r.method) == m.end()) m.push_back(r.method);
  return m;
}

HeadingScores scoreHeading(const dataset::Dataset& ds, const ResultsFile& results,
                           const std::string& method) {
  HeadingScores s;
  s.method = method;
  std::unordered_map<std::string, std::size_t> byImage;  // image -> record index
  for (std::size_t i = 0; i < results.records.size(); ++i) {
    const auto& r = results.records[i];
    if (r.method != method) continue;
    byImage.emplace(r.image, i);
    s.bins = r.likelihood.size();
  }
  std::unordered_map<std::string, bool> inFrames;  // image -> has truth
  for (const auto& fr : ds.frames) {
    if (inFrames.count(fr.image)) continue;  // a repeated image row is scored once
    inFrames.emplace(fr.image, fr.centre_heading_deg.has_value());
    if (!fr.centre_heading_deg) {
      if (const auto it = byImage.find(fr.image); it != byImage.end()) {
        const ResultRecord& r = results.records[it->second];
        FrameScore f = describeFrame(r.likelihood, r.confidence);
        f.image = fr.image;
        f.line = fr.line;
        f.record = it->second;
        f.elapsed_us = r.elapsed_us;
        s.unscored.push_back(std::move(f));
      }
      continue;
    }
    ++s.frames_with_truth;
    const auto it = byImage.find(fr.image);
    if (it == byImage.end()) {
      ++s.frames_missing;
      continue;
    }
    const ResultRecord& r = results.records[it->second];
    FrameScore f = scoreFrame(r.likelihood, *fr.centre_heading_deg, r.confidence);
    f.image = fr.image;
    f.line = fr.line;
    f.record = it->second;
    f.elapsed_us = r.elapsed_us;
    if (fr.truth) f.radius_m = std::hypot(fr.truth->x_m, fr.truth->y_m);
    s.frames.push_back(std::move(f));
  }
  for (const auto& [image, idx] : byImage) {
    const auto it = inFrames.find(image);
    if (it == inFrames.end())
      ++s.results_unmatched;
    else if (!it->second)
      ++s.results_no_truth;
  }
  s.frames_scored = s.frames.size();
  s.all = summariseFrames(s.frames);
  s.without_truth = summariseUnscored(s.unscored, s.bins);
  std::vector<FrameScore> nearF, farF;
  for (const auto& f : s.frames) {
    if (!f.radius_m) continue;
    (*f.radius_m > kNearFarRadiusM ? farF : nearF).push_back(f);
  }
  s.near = summariseFrames(nearF);
  s.far = summariseFrames(farF);
  // Reliability: bins of the predicted mass near the peak vs the observed global-max hit rate.
  s.calibration.resize(kCalibrationBins);
  for (int b = 0; b < kCalibrationBins; ++b) {
    s.calibration[static_cast<std::size_t>(b)].lo = static_cast<double>(b) / kCalibrationBins;
    s.calibration[static_cast<std::size_t>(b)].hi = static_cast<double>(b + 1) / kCalibrationBins;
  }
  for (const auto& f : s.frames) {
    const int b = std::clamp(static_cast<int>(f.mass_near_peak * kCalibrationBins), 0, kCalibrationBins - 1);
    auto& c = s.calibration[static_cast<std::size_t>(b)];
    ++c.frames;
    c.mean_predicted += f.mass_near_peak;
    c.hit_rate += f.global_hit ? 1.0 : 0.0;
  }
  s.calibration_error = 0.0;
  for (auto& c : s.calibration) {
    if (!c.frames) continue;
    c.mean_predicted /= static_cast<double>(c.frames);
    c.hit_rate /= static_cast<double>(c.frames);
    s.calibration_error += static_cast<double>(c.frames) / static_cast<double>(s.frames.size()) *
                           std::fabs(c.mean_predicted - c.hit_rate);
  }
  if (s.frames.empty()) s.calibration_error = detail::kNaN;
  return s;
}

}  // namespace natlm::eval
