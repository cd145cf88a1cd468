#include "natlm/landmarks/edit_distance.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace natlm::landmarks {
namespace {

// One cell of the appendix's matrix E: delta, the common sequence s, and alpha / beta, the runs of
// bands of A / B deleted since the last match on the path that determined s (8.2).
struct Cell {
  int delta = 0;
  std::vector<BandPair> s;
  std::vector<int> alpha, beta;
};

bool equalColour(const ColourBand& x, const ColourBand& y, double thr) {
  return static_cast<double>(colourDistance(x, y)) <= thr;
}

}  // namespace

MatchResult editDistanceReport(const std::vector<ColourBand>& a, const std::vector<ColourBand>& b,
                               double colour_threshold) {
  const int k = static_cast<int>(a.size()), l = static_cast<int>(b.size());
  const auto w = static_cast<std::size_t>(l + 1);
  std::vector<Cell> e(static_cast<std::size_t>(k + 1) * w);
  auto at = [&](int i, int j) -> Cell& { return e[static_cast<std::size_t>(i) * w + static_cast<std::size_t>(j)]; };
  // Initial conditions: delta(e[i,0]) = i with a_1..a_i deleted (the run alpha), s empty; same for B.
  for (int i = 1; i <= k; ++i) {
    at(i, 0).delta = i;
    at(i, 0).alpha = at(i - 1, 0).alpha;
    at(i, 0).alpha.push_back(i - 1);
  }
  for (int j = 1; j <= l; ++j) {
    at(0, j).delta = j;
    at(0, j).beta = at(0, j - 1).beta;
    at(0, j).beta.push_back(j - 1);
  }
  // First member of `run` (indices into `seq`) whose colour equals `x`, or -1.
  auto inRun = [&](const ColourBand& x, const std::vector<int>& run, const std::vector<ColourBand>& seq) {
    for (int idx : run)
      if (equalColour(x, seq[static_cast<std::size_t>(idx)], colour_threshold)) return idx;
    return -1;
  };
  for (int i = 1; i <= k; ++i) {
    for (int j = 1; j <= l; ++j) {
      const ColourBand& ai = a[static_cast<std::size_t>(i - 1)];
      const ColourBand& bj = b[static_cast<std::size_t>(j - 1)];
      const Cell& diag = at(i - 1, j - 1);
      const Cell& up = at(i - 1, j);    // a_i still to place
      const Cell& left = at(i, j - 1);  // b_j still to place
      const bool same = equalColour(ai, bj, colour_threshold);
      const int dist1 = same ? diag.delta : diag.delta + 2;
      const int rec_b = inRun(ai, up.beta, b);   // a_i equals a recently deleted b: take it back
      const int dist2 = rec_b >= 0 ? up.delta - 1 : up.delta + 1;
      const int rec_a = inRun(bj, left.alpha, a);
      const int dist3 = rec_a >= 0 ? left.delta - 1 : left.delta + 1;
      Cell& c = at(i, j);
      c.delta = std::min({dist1, dist2, dist3});
      if (c.delta == dist1) {
        c.s = diag.s;
        if (same) {
          c.s.push_back({i - 1, j - 1});  // with a_i and b_j
        } else {                          // without a_i and b_j: both join the deleted runs
          c.alpha = diag.alpha; c.alpha.push_back(i - 1);
          c.beta = diag.beta; c.beta.push_back(j - 1);
        }
      } else if (c.delta == dist2) {
        c.s = up.s;
        if (rec_b >= 0) {  // a_i matched with b_x; b's deleted after x stay in the run
          c.s.push_back({i - 1, rec_b});
          for (int idx : up.beta)
            if (idx > rec_b) c.beta.push_back(idx);
        } else {           // without a_i
          c.alpha = up.alpha; c.alpha.push_back(i - 1);
          c.beta = up.beta;
        }
      } else {
        c.s = left.s;
        if (rec_a >= 0) {
          c.s.push_back({rec_a, j - 1});
          for (int idx : left.alpha)
            if (idx > rec_a) c.alpha.push_back(idx);
        } else {           // without b_j
          c.beta = left.beta; c.beta.push_back(j - 1);
          c.alpha = left.alpha;
        }
      }
    }
  }
  MatchResult r;
  r.distance = at(k, l).delta;
  r.pairs = at(k, l).s;
  return r;
}

BandMatcher::BandMatcher(const MatchParams& params, int max_bands) : params_(params) {
  if (params.colour_threshold <= 0.0) throw std::invalid_argument("BandMatcher: colour_threshold must be > 0");
  const auto n = static_cast<std::size_t>(max_bands + 1) * static_cast<std::size_t>(max_bands + 1);
  d_.reserve(n);
  step_.reserve(n);
  result_.pairs.reserve(static_cast<std::size_t>(max_bands));
}

const MatchResult& BandMatcher::match(const std::vector<ColourBand>& a, const std::vector<ColourBand>& b,
                                      const PairGate& gate) {
  enum : unsigned char { kDiag = 0, kUp = 1, kLeft = 2 };
  const int k = static_cast<int>(a.size()), l = static_cast<int>(b.size());
  const auto w = static_cast<std::size_t>(l + 1);
  d_.assign(static_cast<std::size_t>(k + 1) * w, 0.0);
  step_.assign(d_.size(), kDiag);
  auto idx = [w](int i, int j) { return static_cast<std::size_t>(i) * w + static_cast<std::size_t>(j); };
  for (int i = 1; i <= k; ++i) { d_[idx(i, 0)] = i; step_[idx(i, 0)] = kUp; }
  for (int j = 1; j <= l; ++j) { d_[idx(0, j)] = j; step_[idx(0, j)] = kLeft; }
  for (int i = 1; i <= k; ++i) {
    for (int j = 1; j <= l; ++j) {
      const ColourBand& ai = a[static_cast<std::size_t>(i - 1)];
      const ColourBand& bj = b[static_cast<std::size_t>(j - 1)];
      // Match cost: 0 for equal colours rising to colour_cost at the threshold; beyond it (or when
      // the gate or the width test rejects the pair) a match is impossible: 2 deletions instead.
      double m = 2.0;
      const double dist = colourDistance(ai, bj);
      bool ok = dist <= params_.colour_threshold;
      if (ok && params_.max_width_ratio > 1.0) {
        const double wa = std::max(1e-3f, ai.widthDeg()), wb = std::max(1e-3f, bj.widthDeg());
        ok = std::max(wa, wb) / std::min(wa, wb) <= params_.max_width_ratio;
      }
      if (ok && gate) ok = gate(i - 1, j - 1);
      if (ok) m = params_.colour_cost * dist / params_.colour_threshold;
      const double dd = d_[idx(i - 1, j - 1)] + m;
      const double du = d_[idx(i - 1, j)] + 1.0;
      const double dl = d_[idx(i, j - 1)] + 1.0;
      double best = dd;
      unsigned char st = ok ? kDiag : kUp;
      if (!ok) best = du;
      if (du < best) { best = du; st = kUp; }
      if (dl < best) { best = dl; st = kLeft; }
      d_[idx(i, j)] = best;
      step_[idx(i, j)] = st;
    }
  }
  result_.distance = d_[idx(k, l)];
  result_.pairs.clear();
  int i = k, j = l;
  while (i > 0 || j > 0) {
    const unsigned char st = step_[idx(i, j)];
    if (st == kDiag) { result_.pairs.push_back({i - 1, j - 1}); --i; --j; }
    else if (st == kUp) --i;
    else --j;
  }
  std::reverse(result_.pairs.begin(), result_.pairs.end());
  return result_;
}

MatchResult matchBands(const std::vector<ColourBand>& a, const std::vector<ColourBand>& b,
                       const MatchParams& params, const PairGate& gate) {
  const int n = static_cast<int>(std::max(a.size(), b.size()));
  BandMatcher m(params, n);
  return m.match(a, b, gate);
}

}  // namespace natlm::landmarks
