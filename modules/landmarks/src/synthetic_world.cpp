#include "natlm/landmarks/synthetic_world.hpp"

#include <cmath>
#include <limits>

#include "natlm/core/angles.hpp"

namespace natlm::landmarks {
namespace {

std::uint64_t next(std::uint64_t& s) {
  s ^= s << 13; s ^= s >> 7; s ^= s << 17;
  return s;
}
double uniform(std::uint64_t& s) { return static_cast<double>(next(s) >> 11) * (1.0 / 9007199254740992.0); }
double uniform(std::uint64_t& s, double a, double b) { return a + (b - a) * uniform(s); }
double gaussian(std::uint64_t& s) {
  const double u1 = std::max(uniform(s), 1e-12), u2 = uniform(s);
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * std::numbers::pi * u2);
}

// A random saturated-enough colour in YUV.
void randomColour(std::uint64_t& s, float& y, float& u, float& v) {
  y = static_cast<float>(uniform(s, 40.0, 220.0));
  u = static_cast<float>(uniform(s, 70.0, 186.0));
  v = static_cast<float>(uniform(s, 70.0, 186.0));
}

}  // namespace

double FlatWorld::cast(double x_m, double y_m, double bearing_deg, int* segment) const {
  const double t = bearing_deg * kRadPerDeg, dx = std::cos(t), dy = std::sin(t);
  double best = std::numeric_limits<double>::infinity();
  int best_i = -1;
  for (std::size_t i = 0; i < segments.size(); ++i) {
    const FlatSegment& s = segments[i];
    // x + r d = p0 + q (p1 - p0), r > 0, q in [0, 1].
    const double ex = s.x1_m - s.x0_m, ey = s.y1_m - s.y0_m;
    const double den = dx * ey - dy * ex;
    if (std::fabs(den) < 1e-12) continue;
    const double wx = s.x0_m - x_m, wy = s.y0_m - y_m;
    const double r = (wx * ey - wy * ex) / den;
    const double q = (wx * dy - wy * dx) / den;
    if (r > 1e-9 && q >= 0.0 && q <= 1.0 && r < best) { best = r; best_i = static_cast<int>(i); }
  }
  if (segment) *segment = best_i;
  return best;
}

FlatWorld randomFlatWorld(std::uint64_t seed, double hx, double hy, int objects) {
  std::uint64_t s = seed * 0x9E3779B97F4A7C15ULL + 12345;
  if (s == 0) s = 1;
  FlatWorld w;
  int id = 0;
  // Walls, counter-clockwise corner to corner, split into stretches.
  const double cx[5] = {hx, -hx, -hx, hx, hx}, cy[5] = {hy, hy, -hy, -hy, hy};
  for (int k = 0; k < 4; ++k) {
    const double len = std::hypot(cx[k + 1] - cx[k], cy[k + 1] - cy[k]);
    double a = 0.0;
    while (a < len - 1e-9) {
      const double b = std::min(len, a + uniform(s, 0.4, 2.0));
      FlatSegment g{};
      g.x0_m = cx[k] + (cx[k + 1] - cx[k]) * a / len; g.y0_m = cy[k] + (cy[k + 1] - cy[k]) * a / len;
      g.x1_m = cx[k] + (cx[k + 1] - cx[k]) * b / len; g.y1_m = cy[k] + (cy[k + 1] - cy[k]) * b / len;
      randomColour(s, g.y, g.u, g.v);
      g.id = id++;
      w.segments.push_back(g);
      a = b;
    }
  }
  // Free-standing boxes in the ring between the carpet (5.2 x 3.7) and the walls.
  for (int o = 0; o < objects; ++o) {
    double x = 0.0, y = 0.0;
    do {
      x = uniform(s, -hx + 0.5, hx - 0.5);
      y = uniform(s, -hy + 0.5, hy - 0.5);
    } while (std::fabs(x) < 5.5 && std::fabs(y) < 4.0);
    const double half = uniform(s, 0.15, 0.4);
    float cy0, cu0, cv0;
    randomColour(s, cy0, cu0, cv0);
    const double px[5] = {x - half, x + half, x + half, x - half, x - half};
    const double py[5] = {y - half, y - half, y + half, y + half, y - half};
    for (int k = 0; k < 4; ++k) {
      // Faces of a box differ a little in brightness, as lit faces do.
      const float shade = 1.0f - 0.06f * static_cast<float>(k);
      w.segments.push_back({px[k], py[k], px[k + 1], py[k + 1], cy0 * shade, cu0, cv0, id});
    }
    ++id;
  }
  return w;
}

void renderFlatScan(const FlatWorld& world, const FlatCamera& cam, const Pose2& pose, std::uint64_t& rng_state,
                    HorizonScan& out) {
  out.resize(cam.rows, cam.cols);
  for (int r = 0; r < cam.rows; ++r) out.row_offset_px[static_cast<std::size_t>(r)] = static_cast<float>(2 * (r - cam.rows / 2));
  for (int c = 0; c < cam.cols; ++c) {
    const double rel = std::atan2(cam.cx_px - c, cam.fx_px) * kDegPerRad;
    out.bearing_deg[static_cast<std::size_t>(c)] = static_cast<float>(rel);
    int seg = -1;
    world.cast(pose.x_m, pose.y_m, pose.heading_deg + rel, &seg);
    float y = 0.0f, u = 128.0f, v = 128.0f;
    if (seg >= 0) {
      const FlatSegment& g = world.segments[static_cast<std::size_t>(seg)];
      y = g.y; u = g.u; v = g.v;
    }
    for (int r = 0; r < cam.rows; ++r) {
      const std::size_t i = out.at(r, c);
      const double n = cam.noise_sigma;
      out.y[i] = static_cast<float>(y + n * gaussian(rng_state));
      out.u[i] = static_cast<float>(u + n * gaussian(rng_state));
      out.v[i] = static_cast<float>(v + n * gaussian(rng_state));
      out.valid[i] = 1;
    }
  }
}

}  // namespace natlm::landmarks
