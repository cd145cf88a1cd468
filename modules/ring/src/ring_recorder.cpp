// Calibrating a ring on the robot: see ring_recorder.hpp.
#include "natlm/ring/ring_recorder.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "natlm/core/angles.hpp"
#include "natlm/core/config.hpp"
#include "natlm/ring/floor_params.hpp"

namespace natlm::ring {
namespace {

// Why `scan` cannot be a calibration frame ("" when it can).
std::string scanProblem(const HorizonScan& s, double min_valid_share) {
  if (s.rows <= 0 || s.cols < 2) return "the band is empty (no horizon in the image?)";
  const auto n = static_cast<std::size_t>(s.rows) * static_cast<std::size_t>(s.cols);
  if (s.y.size() != n || s.u.size() != n || s.v.size() != n || s.valid.size() != n ||
      s.bearing_deg.size() != static_cast<std::size_t>(s.cols) ||
      s.row_offset_px.size() != static_cast<std::size_t>(s.rows))
    return "the scan's arrays do not match its rows and columns";
  for (float b : s.bearing_deg)
    if (!std::isfinite(b) || std::fabs(b) >= 180.0f)
      return "a column bearing is not finite or not in (-180, 180)";
  std::size_t usable = 0;
  for (std::size_t i = 0; i < n; ++i) {
    if (!s.valid[i]) continue;
    if (!std::isfinite(s.y[i]) || !std::isfinite(s.u[i]) || !std::isfinite(s.v[i]))
      return "a usable sample is not finite";
    ++usable;
  }
  if (static_cast<double>(usable) < min_valid_share * static_cast<double>(n))
    return "only " + std::to_string(100 * usable / n) +
           "% of the band is usable (inside the image and outside the detector's boxes)";
  return {};
}

}  // namespace

RecorderParams loadRecorderParams(const Config& c) {
  RecorderParams p;
  p.resolution_deg = c.number("resolution_deg", 0.01, 10.0);
  p.align = loadAlignParams(c);
  if (c.has("floor")) (void)loadFloorParams(c);  // (ring distances' section: checked with the file)
  c.rejectUnknownKeys();
  return p;
}

RingRecorder::RingRecorder(RecorderParams params) : p_(std::move(params)) {
  const double bins = 360.0 / p_.resolution_deg;
  if (!(p_.resolution_deg >= 0.01 && p_.resolution_deg <= 10.0) || std::fabs(bins - std::round(bins)) > 1e-6)
    throw std::invalid_argument("ring recorder: resolution_deg must be in [0.01, 10] and divide 360");
  if (p_.max_frames < 1) throw std::invalid_argument("ring recorder: max_frames must be at least 1");
  if (!(p_.min_valid_share >= 0.0 && p_.min_valid_share <= 1.0))
    throw std::invalid_argument("ring recorder: min_valid_share must be in [0, 1]");
  scans_.reserve(static_cast<std::size_t>(p_.max_frames));
  headings_.reserve(static_cast<std::size_t>(p_.max_frames));
}

std::string RingRecorder::add(const HorizonScan& scan, double heading_deg) {
  if (!std::isfinite(heading_deg)) return "the heading is not finite";
  if (frames() >= p_.max_frames)
    return "the recorder is full (" + std::to_string(p_.max_frames) + " frames); build the ring or clear it";
  if (std::string why = scanProblem(scan, p_.min_valid_share); !why.empty()) return why;
  if (!scans_.empty()) {
    const HorizonScan& first = scans_.front();
    if (scan.rows != first.rows || scan.row_offset_px != first.row_offset_px)
      return "the band (" + std::to_string(scan.rows) + " rows) differs from the first frame's (" +
             std::to_string(first.rows) + " rows): sample every calibration frame with the same sampler";
  }
  scans_.push_back(scan);
  headings_.push_back(heading_deg);  // (as given: the stitching wraps it)
  return {};
}

std::vector<CalibrationView> RingRecorder::views() const {
  std::vector<CalibrationView> v;
  v.reserve(scans_.size());
  for (std::size_t i = 0; i < scans_.size(); ++i) v.push_back({&scans_[i], headings_[i]});
  return v;
}

Coverage RingRecorder::coverage() const {
  Coverage c;
  c.frames = frames();
  c.next_heading_deg = std::numeric_limits<double>::quiet_NaN();
  if (scans_.empty()) {
    c.missing.push_back({0.0, 360.0});
    return c;
  }
  const Ring ring = buildRing(views(), p_.resolution_deg);  // (its gaps are exactly the bins to fill)
  const int bins = ring.bins;
  int seen = 0, start = -1;
  for (int k = 0; k < bins; ++k)
    if (ring.valid(k)) {
      ++seen;
      if (start < 0) start = k;
    }
  c.covered_deg = seen * p_.resolution_deg;
  // Runs of unseen bins, walking the circle once from a seen bin (so no run is cut at 0 degrees).
  int run = 0;
  for (int step = 1; step <= bins; ++step) {
    const int k = wrapIndex(start + step, bins);
    if (!ring.valid(k)) {
      ++run;
      continue;
    }
    if (run > 0) c.missing.push_back({wrap360((k - run) * p_.resolution_deg), run * p_.resolution_deg});
    run = 0;
  }
  std::stable_sort(c.missing.begin(), c.missing.end(),
                   [](const MissingArc& a, const MissingArc& b) { return a.width_deg > b.width_deg; });
  if (!c.missing.empty())
    c.next_heading_deg = wrap360(c.missing.front().from_deg + 0.5 * c.missing.front().width_deg);
  return c;
}

Ring RingRecorder::build(RingBuildReport* report, AlignReport* alignment) const {
  if (scans_.empty()) throw std::logic_error("ring recorder: no calibration frame kept");
  std::vector<CalibrationView> v = views();
  if (alignment != nullptr) *alignment = AlignReport{};  // (stays empty when nothing is registered)
  if (p_.align.enabled && v.size() > 1) {
    AlignReport ar = alignViews(v, p_.align);
    applyAlignment(ar, v);
    if (alignment != nullptr) *alignment = std::move(ar);
  }
  return buildRing(v, p_.resolution_deg, report);
}

void RingRecorder::clear() {
  scans_.clear();
  headings_.clear();
}

}  // namespace natlm::ring
