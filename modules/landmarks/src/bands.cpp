#include "natlm/landmarks/bands.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace natlm::landmarks {

float colourDistance(const ColourBand& a, const ColourBand& b) {
  return std::fabs(a.y - b.y) + std::fabs(a.u - b.u) + std::fabs(a.v - b.v);
}

BandExtractor::BandExtractor(const BandParams& params, int max_cols) : params_(params) {
  if (max_cols < 2) throw std::invalid_argument("BandExtractor: max_cols must be >= 2");
  const auto n = static_cast<std::size_t>(max_cols);
  py_.reserve(n); pu_.reserve(n); pv_.reserve(n); pvalid_.reserve(n); grad_.reserve(n); scratch_.reserve(n);
  edges_.reserve(n / 2 + 1);
}

// Colour profile along the horizon: the centre row, or the mean over the valid rows of the band
// (averaging over rows suppresses pixel noise before the gradient test, report 8.1.3: noisy pixels
// produced spurious edges).
void BandExtractor::profile(const HorizonScan& scan) {
  const auto cols = static_cast<std::size_t>(scan.cols);
  py_.assign(cols, 0.0f); pu_.assign(cols, 0.0f); pv_.assign(cols, 0.0f); pvalid_.assign(cols, 0);
  const int r0 = params_.centre_row_only ? scan.rows / 2 : 0;
  const int r1 = params_.centre_row_only ? scan.rows / 2 + 1 : scan.rows;
  for (int c = 0; c < scan.cols; ++c) {
    float sy = 0.0f, su = 0.0f, sv = 0.0f;
    int n = 0;
    for (int r = r0; r < r1; ++r) {
      const std::size_t i = scan.at(r, c);
      if (!scan.valid[i]) continue;
      sy += scan.y[i]; su += scan.u[i]; sv += scan.v[i];
      ++n;
    }
    if (n == 0) continue;
    const auto k = static_cast<std::size_t>(c);
    const float inv = 1.0f / static_cast<float>(n);
    py_[k] = sy * inv; pu_[k] = su * inv; pv_[k] = sv * inv; pvalid_[k] = 1;
  }
  if (!params_.normalise_gain) return;
  // An exposure or lighting change multiplies R, G, B and so Y, U - 128 and V - 128 alike: divide
  // it out with the scan's median brightness (lighting is an error source of the report, section 5).
  scratch_.clear();
  for (std::size_t k = 0; k < cols; ++k)
    if (pvalid_[k]) scratch_.push_back(py_[k]);
  if (scratch_.empty()) return;
  const auto mid = scratch_.begin() + static_cast<std::ptrdiff_t>(scratch_.size() / 2);
  std::nth_element(scratch_.begin(), mid, scratch_.end());
  if (*mid < 1.0f) return;
  const float g = 128.0f / *mid;
  for (std::size_t k = 0; k < cols; ++k) {
    py_[k] *= g;
    pu_[k] = 128.0f + (pu_[k] - 128.0f) * g;
    pv_[k] = 128.0f + (pv_[k] - 128.0f) * g;
  }
}

// Step 3 of 8.1.1: |dY|+|dU|+|dV| >= threshold between neighbours. Step 4 (thick edges): a run of
// consecutive edge positions is one blurred transition; keep only its strongest point.
void BandExtractor::findEdges(const HorizonScan& scan) {
  const int cols = scan.cols;
  grad_.assign(static_cast<std::size_t>(cols), -1.0f);
  for (int c = 0; c + 1 < cols; ++c) {
    const auto a = static_cast<std::size_t>(c), b = a + 1;
    if (!pvalid_[a] || !pvalid_[b]) continue;
    grad_[a] = std::fabs(py_[a] - py_[b]) + std::fabs(pu_[a] - pu_[b]) + std::fabs(pv_[a] - pv_[b]);
  }
  edges_.clear();
  const auto thr = static_cast<float>(params_.edge_threshold);
  int c = 0;
  while (c + 1 < cols) {
    if (grad_[static_cast<std::size_t>(c)] < thr) { ++c; continue; }
    int best = c;
    while (c + 1 < cols && grad_[static_cast<std::size_t>(c)] >= thr) {
      if (grad_[static_cast<std::size_t>(c)] > grad_[static_cast<std::size_t>(best)]) best = c;
      ++c;
    }
    const auto b = static_cast<std::size_t>(best);
    edges_.push_back({best, grad_[b], 0.5f * (scan.bearing_deg[b] + scan.bearing_deg[b + 1])});
  }
}

int BandExtractor::extract(const HorizonScan& scan, std::vector<ColourBand>& bands) {
  bands.clear();
  if (scan.cols <= 0 || scan.rows <= 0) return 0;
  profile(scan);
  findEdges(scan);
  // Step 5: bands are the stretches of valid samples between edges. A band bounded by the image
  // border or invalid samples is "open" on that side: its true extent is unknown there.
  const int cols = scan.cols;
  std::size_t next_edge = 0;
  int c = 0;
  while (c < cols) {
    if (!pvalid_[static_cast<std::size_t>(c)]) { ++c; continue; }
    const int first = c;
    const bool open_left = first == 0 || !pvalid_[static_cast<std::size_t>(first - 1)] ||
                           next_edge == 0 || edges_[next_edge - 1].col != first - 1;
    while (next_edge < edges_.size() && edges_[next_edge].col < first) ++next_edge;
    int last = first;
    bool open_right = true;
    while (true) {
      if (next_edge < edges_.size() && edges_[next_edge].col == last) { open_right = false; break; }
      if (last + 1 >= cols || !pvalid_[static_cast<std::size_t>(last + 1)]) break;
      ++last;
    }
    if (!open_right) ++next_edge;
    c = last + 1;
    if (last - first + 1 < params_.min_band_px) continue;  // step 4: noise between close edges
    if (static_cast<int>(bands.size()) >= params_.max_bands) break;
    ColourBand b;
    b.first_col = first;
    b.last_col = last;
    b.open_left = open_left;
    b.open_right = open_right;
    const auto f = static_cast<std::size_t>(first), l = static_cast<std::size_t>(last);
    b.bearing_left_deg = open_left ? scan.bearing_deg[f] : 0.5f * (scan.bearing_deg[f - 1] + scan.bearing_deg[f]);
    b.bearing_right_deg = open_right ? scan.bearing_deg[l] : 0.5f * (scan.bearing_deg[l] + scan.bearing_deg[l + 1]);
    // Mean colour without the samples next to an edge, which mix both sides of a blurred transition.
    std::size_t m0 = f, m1 = l;
    if (!open_left && m1 - m0 >= 2) ++m0;
    if (!open_right && m1 - m0 >= 2) --m1;
    float sy = 0.0f, su = 0.0f, sv = 0.0f;
    for (std::size_t k = m0; k <= m1; ++k) { sy += py_[k]; su += pu_[k]; sv += pv_[k]; }
    const float inv = 1.0f / static_cast<float>(m1 - m0 + 1);
    b.y = sy * inv; b.u = su * inv; b.v = sv * inv;
    bands.push_back(b);
  }
  return static_cast<int>(bands.size());
}

}  // namespace natlm::landmarks
