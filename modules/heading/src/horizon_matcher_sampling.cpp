// The default estimator's sampling of the band: the running sums along the band's rows, each
// hypothesis's geometry (which columns and rows every line sample covers), the column boxes of each
// geometry and the line samples themselves.
// See horizon_matcher.hpp and docs/heading.md.
#include <algorithm>
#include <cmath>
#include <cstdint>
#if defined(__SSE2__)
#include <emmintrin.h>
#endif

#include "natlm/core/angles.hpp"
#include "natlm/heading/band_row_sums.hpp"
#include "natlm/heading/horizon_matcher.hpp"

namespace natlm::heading {
namespace {
inline std::size_t sz(int i) { return static_cast<std::size_t>(i); }
constexpr int kY = 0, kG = 3;

// cur[4 j + q] = prev[4 j + q] + row[4 (k1_j + 1) + q] - row[4 k0_j + q] for j < len: one band row
// added to the column boxes of one geometry.
void addBoxRow(const std::int32_t* row, const int* k0, const int* k1, int len, const std::int32_t* prev,
               std::int32_t* cur) {
  for (int j = 0; j < len; ++j) {
    const std::int32_t* right = row + 4 * (k1[j] + 1);
    const std::int32_t* left = row + 4 * k0[j];
#if defined(__SSE2__)
    const __m128i p = _mm_loadu_si128(reinterpret_cast<const __m128i*>(prev + 4 * j));
    const __m128i a = _mm_loadu_si128(reinterpret_cast<const __m128i*>(right));
    const __m128i b = _mm_loadu_si128(reinterpret_cast<const __m128i*>(left));
    _mm_storeu_si128(reinterpret_cast<__m128i*>(cur + 4 * j), _mm_add_epi32(p, _mm_sub_epi32(a, b)));
#else
    for (int q = 0; q < 4; ++q) cur[4 * j + q] = prev[4 * j + q] + right[q] - left[q];
#endif
  }
}
}  // namespace

void HorizonMatcher::sumRow(const HorizonScan& scan, int r, std::int32_t* row) {
  // The running sums of (Y, U, V, invalid) along row r of the band, interleaved: row[4 c + q] sums
  // columns [0, c). In fixed point (Y, U, V times kIntegralOne, centred on 128): integer sums are
  // exact, so every box sum built from them is the same whatever the order of the additions and on
  // every instruction set (band_row_sums.hpp). A box of a 64 x 1024 band stays below 2^30.
  const std::size_t base = scan.at(r, 0);
  bandRowSums(sumsIsa_, scan.y.data() + base, scan.u.data() + base, scan.v.data() + base,
              scan.valid.data() + base, scan.cols, kIntegralOne, colSum_.data(), row);
}

void HorizonMatcher::integrate(const HorizonScan& scan) {
  // Every row's running sums (sumRow), kept for the matchers that read this band (useBandOf).
  const auto w = sz(scan.cols + 1);
  integral_.resize(4 * w * sz(scan.rows));
  colSum_.resize(4 * sz(scan.cols + 4));
  for (int r = 0; r < scan.rows; ++r) sumRow(scan, r, integral_.data() + 4 * sz(r) * w);
  stride_ = w;
}

void HorizonMatcher::buildColumnBoxes(const HorizonScan& scan) {
  // For every geometry (scale, skew, oblique; the offsets share one) and line sample j of it (its
  // columns [k0_j, k1_j]), the sums over those columns of band rows [0, r), r = 0..rows:
  // boxes_[group][(r * maxLen_ + j) * 4 + q]. A sample's box on rows [r0, r1] is then the
  // difference of two entries, and the samples of one row lie side by side: sampling a line reads
  // two short runs of memory instead of four scattered corners of a whole-band integral image.
  // Row by row: each row's running sums are made (or read from the band's owner) once, while they
  // are in the cache, for all geometries.
  // (A geometry's table rows are as long as its line: 4 (jmax - jmin + 1) entries, packed, so that
  // the tables of all geometries take as little of the cache as they can.)
  // Only the rows a group reads are summed into its table (a small magnification reads the middle
  // of the band only): its entries then count from its first row, which no box's difference sees.
  const std::size_t groups = boxes_.size(), offsets = p_.offsets_px.size();
  auto lineOf = [](const Geometry& g) { return 4 * sz(g.jmax - g.jmin + 1); };
  int first = scan.rows, last = -1;
  for (std::size_t gi = 0; gi < groups; ++gi) {
    if (!groupOn_[gi]) {  // (not evaluated this frame: coarse to fine)
      boxRows_[gi] = {0, -1};
      continue;
    }
    Geometry& g = geom_[gi * offsets];
    if (!geometryCurrent(scan, g)) buildGeometry(scan, hyps_[gi * offsets], g);
    const std::size_t line = lineOf(g);
    boxes_[gi].resize(line * sz(scan.rows + 1));  // grows only for a band taller than any before
    boxRows_[gi] = rowsRead(g);
    const auto [top, bottom] = boxRows_[gi];
    if (bottom < top) continue;
    first = std::min(first, top);
    last = std::max(last, bottom);
    const auto row0 = boxes_[gi].begin() + static_cast<std::ptrdiff_t>(sz(top) * line);
    std::fill(row0, row0 + static_cast<std::ptrdiff_t>(line), 0);
  }
  // (the band's owner: another matcher, or this one when its coarse pass read the band too)
  const HorizonMatcher* owner = shared_ != nullptr ? shared_ : coarse_ != nullptr ? this : nullptr;
  if (owner == nullptr) {
    rowSums_.resize(4 * sz(scan.cols + 1));
    colSum_.resize(4 * sz(scan.cols + 4));
  }
  for (int r = first; r <= last; ++r) {
    const std::int32_t* pr;
    if (owner != nullptr) {
      pr = owner->integral_.data() + 4 * sz(r) * owner->stride_;
    } else {
      sumRow(scan, r, rowSums_.data());
      pr = rowSums_.data();
    }
    for (std::size_t gi = 0; gi < groups; ++gi) {
      if (r < boxRows_[gi].first || r > boxRows_[gi].second) continue;
      const Geometry& g = geom_[gi * offsets];
      const std::size_t line = lineOf(g);
      addBoxRow(pr, g.k0.data(), g.k1.data(), g.jmax - g.jmin + 1, boxes_[gi].data() + sz(r) * line,
                boxes_[gi].data() + sz(r + 1) * line);
    }
  }
}

std::pair<int, int> HorizonMatcher::rowsRead(const Geometry& g) const {
  // A sample's window (rowWindow) spans offset +- half around vs * template row + horizon offset,
  // half = max(vs * band_half, 1): its low end is concave in vs, its high end convex, both monotone
  // in the template row and the offset, so the extremes lie at the corners of those ranges. One row
  // of slack each way covers rowWindow's rounding and its nearest-row case.
  const int len = g.jmax - g.jmin + 1;
  if (len <= 0 || g.rows <= 0) return {0, -1};
  const auto [vmin, vmax] = std::minmax_element(g.vs.begin(), g.vs.begin() + len);
  const auto [kmin, kmax] = std::minmax_element(p_.ring_rows_px.begin(), p_.ring_rows_px.end());
  const auto [omin, omax] = std::minmax_element(p_.offsets_px.begin(), p_.offsets_px.end());
  const double sp = g.rows > 1 ? (static_cast<double>(g.row1) - g.row0) / (g.rows - 1) : 1.0;
  double lo = 1e300, hi = -1e300;
  for (const double vs : {static_cast<double>(*vmin), static_cast<double>(*vmax)})
    for (const double k : {*kmin, *kmax}) {
      const double half = std::max(vs * p_.band_half_px, 1.0);
      for (const double edge : {vs * k + *omin - half, vs * k + *omax + half}) {
        const double row = (edge - g.row0) / sp;
        lo = std::min(lo, row);
        hi = std::max(hi, row);
      }
    }
  const int top = std::clamp(static_cast<int>(std::floor(lo)) - 1, 0, g.rows - 1);
  const int bottom = std::clamp(static_cast<int>(std::ceil(hi)) + 1, 0, g.rows - 1);
  return {top, bottom};
}

bool HorizonMatcher::geometryCurrent(const HorizonScan& scan, const Geometry& g) {
  // A small change of pitch or roll moves every column's bearing a little (the outermost by about 0.03
  // degrees per degree of pitch): up to kGeometryToleranceDeg the samples stay where they were (half
  // a pixel at the image's edge, a twentieth of a work bin), so the geometry is kept.
  constexpr float kGeometryToleranceDeg = 0.1f;
  const std::vector<float>& bearing = scan.bearing_deg;
  return g.cols == static_cast<int>(bearing.size()) &&
         std::fabs(g.front - bearing.front()) <= kGeometryToleranceDeg &&
         std::fabs(g.back - bearing.back()) <= kGeometryToleranceDeg && g.rows == scan.rows &&
         g.row0 == scan.row_offset_px.front() && g.row1 == scan.row_offset_px.back();
}

namespace {
// The scan rows within half_px of offset_px (at least the nearest row); rows are evenly spaced.
// A window wholly outside the band gives r0 = r1 = -1: the sample is not seen.
void rowWindow(float row0, float row1, int rows, double offset_px, double half_px, int& r0, int& r1) {
  const double sp = rows > 1 ? (static_cast<double>(row1) - row0) / (rows - 1) : 1.0;
  const double lo = (offset_px - half_px - row0) / sp, hi = (offset_px + half_px - row0) / sp;
  if (lo > rows - 0.5 || hi < -0.5) {
    r0 = r1 = -1;
    return;
  }
  r0 = std::max(0, static_cast<int>(std::ceil(lo - 1e-9)));
  r1 = std::min(rows - 1, static_cast<int>(std::floor(hi + 1e-9)));
  if (r1 < r0) r0 = r1 = std::clamp(static_cast<int>(std::lround((offset_px - row0) / sp)), 0, rows - 1);
}
}  // namespace

void HorizonMatcher::buildGeometry(const HorizonScan& scan, const Hypothesis& h, Geometry& g) const {
  // Line sample j is ring offset d = j * step_ from the centre-heading, seen at view bearing beta(d),
  // its template rows magnified vertically by vscale(d).
  // Scale warp: beta(d) = scale * d * (1 + skew * scale * d / 30 deg), vscale = scale: magnification
  // for parallax, and a skew for oblique views (one side compressed, the other stretched).
  // Circle warp: the surroundings lie on a circle of radius 1 about the centre; the robot stands at
  // P = A - L v, L = 1 / scale, where A is the point at the centre-heading and v the optical axis,
  // oblique_deg off the radial direction at A. Then beta(d) is the bearing of the circle point at d
  // seen from P, and vscale(d) = 1 / |Q(d) - P| (nearer things look taller). Both are exact for a
  // round world and capture the two effects a scale alone cannot: an oblique view compresses the
  // view horizontally (cos of the obliquity) but not vertically, and the magnification changes
  // across the view.
  // Each sample covers the columns whose bearing falls in its footprint [beta(d - step/2),
  // beta(d + step/2)] (anti-aliasing).
  // (beta at the samples' edges, their weights and vscale are tabulated per geometry: prepareWarps)
  const std::vector<float>& bearing = scan.bearing_deg;
  const int cols = static_cast<int>(bearing.size());
  const WarpTable& wt = warps_[h.index / p_.offsets_px.size()];
  const int reach = geoReach_;
  auto edge = [&](int m) { return wt.edge[sz(m + reach)]; };  // beta((m - 0.5) step)
  g.front = bearing.front();
  g.back = bearing.back();
  g.cols = cols;
  g.rows = scan.rows;
  g.row0 = scan.row_offset_px.front();
  g.row1 = scan.row_offset_px.back();
  const double left = std::min(p_.view_half_deg, static_cast<double>(g.front));
  const double right = std::max(-p_.view_half_deg, static_cast<double>(g.back));
  // Circle warp: beyond +-90 deg of the centre-heading the mapping is no longer needed (or monotonic
  // for a robot near the circle); the view never spans that much of the ring (geoReach_).
  g.jmax = 0;
  while (g.jmax < reach && edge(g.jmax + 2) <= left) ++g.jmax;
  g.jmin = 0;
  while (g.jmin > -reach && edge(g.jmin - 1) >= right) --g.jmin;
  int col = cols - 1;  // bearings decrease with the column index: walk from the right
  for (int j = g.jmin; j <= g.jmax; ++j) {
    const auto sj = sz(j - g.jmin);
    const double lo = edge(j), hi = edge(j + 1);
    while (col > 0 && bearing[sz(col)] < lo) --col;
    int k0 = col;
    while (k0 > 0 && bearing[sz(k0 - 1)] <= hi) --k0;
    g.k0[sj] = k0;
    g.k1[sj] = std::max(k0, col);
    g.w[sj] = wt.w[sz(j + reach)];
    g.vs[sj] = wt.vs[sz(j + reach)];
  }
  g.wfull = 0.0;
  for (int j = 0; j <= g.jmax - g.jmin; ++j) g.wfull += g.w[sz(j)];
  buildRows(h, g);
}

void HorizonMatcher::buildGeometryLike(const Geometry& like, const Hypothesis& h, Geometry& g) const {
  g.cols = like.cols;
  g.rows = like.rows;
  g.jmin = like.jmin;
  g.jmax = like.jmax;
  g.front = like.front;
  g.back = like.back;
  g.row0 = like.row0;
  g.row1 = like.row1;
  const auto len = sz(like.jmax - like.jmin + 1);
  std::copy_n(like.k0.begin(), len, g.k0.begin());
  std::copy_n(like.k1.begin(), len, g.k1.begin());
  std::copy_n(like.w.begin(), len, g.w.begin());
  std::copy_n(like.vs.begin(), len, g.vs.begin());
  g.wfull = like.wfull;
  buildRows(h, g);
}

void HorizonMatcher::buildRows(const Hypothesis& h, Geometry& g) const {
  const int len = g.jmax - g.jmin + 1;
  const int line = 4 * len;  // (the column-box table's rows: buildColumnBoxes)
  // The scale warp magnifies every sample alike, so each template row's window is the same for all
  // samples: found once per row, and the per-sample loops below then have no branch.
  bool uniform = true;
  for (int j = 1; j < len && uniform; ++j) uniform = g.vs[sz(j)] == g.vs[0];
  for (std::size_t k = 0; k < p_.ring_rows_px.size(); ++k) {
    int* r0 = g.r0.data() + k * maxLen_;
    int* r1 = g.r1.data() + k * maxLen_;
    for (int j = 0; j < len; ++j) {
      const double vs = g.vs[sz(j)];
      if (j == 0 || !uniform)
        rowWindow(g.row0, g.row1, g.rows, vs * p_.ring_rows_px[k] + h.offset_px,
                  std::max(vs * p_.band_half_px, 1.0), r0[j], r1[j]);
      else {
        r0[j] = r0[0];
        r1[j] = r1[0];
      }
    }
    // The box's two entries in the column-box table (see buildColumnBoxes), its pixel count and
    // the factor that turns its fixed-point sum into a mean: 1 / (count * kIntegralOne), both
    // factors exact in float, so the quotient is the correctly rounded one.
    Geometry::Box* box = g.box.data() + k * maxLen_;
    float* cnt = g.cnt.data() + k * maxLen_;
    float* inv = g.inv.data() + k * maxLen_;
    for (int j = 0; j < len; ++j) {
      const int top = std::max(0, r0[j]), bottom = r1[j] + 1;
      box[j] = {std::max(0, bottom) * line + 4 * j, top * line + 4 * j};
      cnt[j] = static_cast<float>((g.k1[sz(j)] + 1 - g.k0[sz(j)]) * (bottom - top));
      inv[j] = 1.0f / (cnt[j] * static_cast<float>(kIntegralOne));
    }
  }
}

bool HorizonMatcher::sampleLine(const HorizonScan& scan, const Hypothesis& h, std::size_t row) {
  Geometry& g = geom_[h.index];
  // buildColumnBoxes has made the geometry of the first hypothesis of h's group (same warp, other
  // offsets) current for this frame, and built the group's column-box table from it. Another
  // hypothesis of the group takes the lead's horizontal part whenever the lead was rebuilt since
  // (an outer offset skips frames: its own geometry may be from bearings the lead no longer has)
  // and builds only its rows, so that its samples are the table's.
  const Geometry& lead = geom_[h.index - h.index % p_.offsets_px.size()];
  if (&lead == &g) {
    if (!geometryCurrent(scan, g)) buildGeometry(scan, h, g);  // (only if buildColumnBoxes did not run)
  } else if (g.cols != lead.cols || g.front != lead.front || g.back != lead.back || g.rows != lead.rows ||
             g.row0 != lead.row0 || g.row1 != lead.row1) {
    buildGeometryLike(lead, h, g);
  }
  jmin_ = g.jmin;
  jmax_ = g.jmax;
  const int len = jmax_ - jmin_ + 1;
  if (len < 5) return false;
  for (auto& l : line_) l.resize(sz(len));
  lineW_.resize(sz(len));
  const int* r0 = g.r0.data() + row * maxLen_;
  const Geometry::Box* box = g.box.data() + row * maxLen_;
  const float* cnt = g.cnt.data() + row * maxLen_;
  const float* inv = g.inv.data() + row * maxLen_;
  const std::int32_t* band = boxes_[h.index / p_.offsets_px.size()].data();  // built for this frame
  float* ly = line_[0].data();
  float* lu = line_[1].data();
  float* lv = line_[2].data();
  // The colours' weighted moments on the way (correlateColours reads them): sum a, sum a (x - 128),
  // sum a (x - 128)^2 per channel, over the samples in order. A sample of weight 0 adds exactly 0,
  // so they are the sums over the visible span [a0_, a1_] found below.
  float sw = 0.0f;
#if defined(__SSE2__)
  __m128 m1 = _mm_setzero_ps(), m2 = _mm_setzero_ps();  // lanes Y, U, V (and the invalid count)
#else
  float m1[3] = {0.0f, 0.0f, 0.0f}, m2[3] = {0.0f, 0.0f, 0.0f};
#endif
  for (int j = 0; j < len; ++j) {
    const auto sj = sz(j);
    if (r0[sj] < 0) {  // this template row falls outside the band at this sample's magnification
      ly[sj] = lu[sj] = lv[sj] = 128.0f;
      lineW_[sj] = 0.0f;
      continue;
    }
    const std::int32_t* bottom = band + box[sj].bottom;
    const std::int32_t* top = band + box[sj].top;
#if defined(__SSE2__)
    // The four sums (Y, U, V, invalid) in one register: the same integer differences and float
    // products as the scalar lines below, so the same values.
    const __m128i d = _mm_sub_epi32(_mm_loadu_si128(reinterpret_cast<const __m128i*>(bottom)),
                                    _mm_loadu_si128(reinterpret_cast<const __m128i*>(top)));
    const __m128 f = _mm_cvtepi32_ps(d);
    alignas(16) float mean[4];
    const __m128 mv = _mm_add_ps(_mm_set1_ps(128.0f), _mm_mul_ps(f, _mm_set1_ps(inv[sj])));
    _mm_store_ps(mean, mv);
    ly[sj] = mean[0];
    lu[sj] = mean[1];
    lv[sj] = mean[2];
    const float invalid = _mm_cvtss_f32(_mm_shuffle_ps(f, f, _MM_SHUFFLE(3, 3, 3, 3)));
    const float a = 2.0f * invalid <= cnt[sj] + 0.5f ? g.w[sj] : 0.0f;
    lineW_[sj] = a;
    sw += a;
    const __m128 x = _mm_sub_ps(mv, _mm_set1_ps(128.0f)), ax = _mm_mul_ps(_mm_set1_ps(a), x);
    m1 = _mm_add_ps(m1, ax);
    m2 = _mm_add_ps(m2, _mm_mul_ps(ax, x));
#else
    std::int32_t sum[4];
    for (int q = 0; q < 4; ++q) sum[q] = bottom[q] - top[q];
    ly[sj] = 128.0f + static_cast<float>(sum[0]) * inv[sj];
    lu[sj] = 128.0f + static_cast<float>(sum[1]) * inv[sj];
    lv[sj] = 128.0f + static_cast<float>(sum[2]) * inv[sj];
    const float invalid = static_cast<float>(sum[3]);
    const float a = 2.0f * invalid <= cnt[sj] + 0.5f ? g.w[sj] : 0.0f;
    lineW_[sj] = a;
    sw += a;
    const float x[3] = {ly[sj] - 128.0f, lu[sj] - 128.0f, lv[sj] - 128.0f};
    for (int c = 0; c < 3; ++c) {
      m1[c] += a * x[c];
      m2[c] += a * x[c] * x[c];
    }
#endif
  }
  lineSw_ = sw;
#if defined(__SSE2__)
  alignas(16) float s1[4], s2[4];
  _mm_store_ps(s1, m1);
  _mm_store_ps(s2, m2);
#else
  const float* s1 = m1;
  const float* s2 = m2;
#endif
  for (int c = 0; c < 3; ++c) {
    lineM1_[sz(c)] = s1[c];
    lineM2_[sz(c)] = s2[c];
  }
  if (p_.channel_weight[kG] > 0.0) {  // the gradient channel, only when it is used
    for (int j = 0; j < len; ++j) {
      const int jl = std::max(0, j - 1), jr = std::min(len - 1, j + 1);
      line_[kG][sz(j)] = (lineW_[sz(jl)] > 0 && lineW_[sz(jr)] > 0 && jr > jl)
                             ? (line_[kY][sz(jr)] - line_[kY][sz(jl)]) / static_cast<float>(jr - jl)
                             : 0.0f;
    }
  }
  a0_ = 0;
  a1_ = len - 1;
  while (a0_ <= a1_ && lineW_[sz(a0_)] <= 0.0f) ++a0_;
  while (a1_ >= a0_ && lineW_[sz(a1_)] <= 0.0f) --a1_;
  // Four partial sums in registers (an indexed array of them went through memory: a chain of
  // stores and loads): one chain of dependent additions per line would cost more than the sampling.
  double p0 = 0.0, p1 = 0.0, p2 = 0.0, p3 = 0.0;
  const float* w = lineW_.data();
  int j = a0_;
  for (; j + 3 <= a1_; j += 4) {
    p0 += w[j];
    p1 += w[j + 1];
    p2 += w[j + 2];
    p3 += w[j + 3];
  }
  if (j <= a1_) p0 += w[j];
  if (j + 1 <= a1_) p1 += w[j + 1];
  if (j + 2 <= a1_) p2 += w[j + 2];
  wsum_ = (p0 + p1) + (p2 + p3);
  return a1_ - a0_ >= 4 && wsum_ >= 3.0;
}

}  // namespace natlm::heading
