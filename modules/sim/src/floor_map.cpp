// The floor of the renderer: the SPL carpet with its white lines as a colour map of 2 cm cells,
// each cell's line coverage from 3x3 sub-samples (so thin far lines fade instead of flickering).
#include <algorithm>
#include <cmath>

#include "natlm/sim/renderer.hpp"

namespace natlm::sim {
namespace {

struct Seg {
  double x0, y0, x1, y1;
};

double segDistance(const Seg& s, double x, double y) {
  const double ex = s.x1 - s.x0, ey = s.y1 - s.y0;
  const double l2 = ex * ex + ey * ey;
  double t = l2 > 0 ? ((x - s.x0) * ex + (y - s.y0) * ey) / l2 : 0.0;
  t = std::clamp(t, 0.0, 1.0);
  return std::hypot(x - (s.x0 + t * ex), y - (s.y0 + t * ey));
}

/// Line centres of the SPL field (rule book: boundary, halfway line, penalty and goal areas,
/// penalty marks and the centre mark as 10 cm crosses).
std::vector<Seg> fieldLines(const FieldSpec& f) {
  const double hx = f.length_m / 2, hy = f.width_m / 2;
  std::vector<Seg> l = {{-hx, -hy, hx, -hy}, {-hx, hy, hx, hy}, {-hx, -hy, -hx, hy}, {hx, -hy, hx, hy},
                        {0, -hy, 0, hy}};
  for (const double sg : {-1.0, 1.0}) {
    for (const auto& [len, wid] : {std::pair{f.penalty_area_length_m, f.penalty_area_width_m},
                                   std::pair{f.goal_area_length_m, f.goal_area_width_m}}) {
      const double xi = sg * (hx - len);
      l.push_back({xi, -wid / 2, xi, wid / 2});
      l.push_back({xi, -wid / 2, sg * hx, -wid / 2});
      l.push_back({xi, wid / 2, sg * hx, wid / 2});
    }
    const double px = sg * (hx - f.penalty_mark_distance_m), m = f.penalty_mark_size_m / 2;
    l.push_back({px - m, 0, px + m, 0});
    l.push_back({px, -m, px, m});
  }
  l.push_back({-f.penalty_mark_size_m / 2, 0, f.penalty_mark_size_m / 2, 0});
  return l;
}

}  // namespace

void Renderer::buildFloorMap() {
  const FieldSpec& f = world_.field;
  const double hx = f.length_m / 2 + f.border_m, hy = f.width_m / 2 + f.border_m;
  floor_x0_ = -hx, floor_y0_ = -hy;
  floor_w_ = static_cast<int>(std::ceil(2 * hx / floor_cell_m_));
  floor_h_ = static_cast<int>(std::ceil(2 * hy / floor_cell_m_));
  floor_.assign(static_cast<std::size_t>(floor_w_) * static_cast<std::size_t>(floor_h_), f.carpet);
  const std::vector<Seg> lines = fieldLines(f);
  const double half_w = f.line_width_m / 2, radius = f.centre_circle_diameter_m / 2;
  for (int j = 0; j < floor_h_; ++j) {
    const double yc = floor_y0_ + (j + 0.5) * floor_cell_m_;
    for (int i = 0; i < floor_w_; ++i) {
      const double xc = floor_x0_ + (i + 0.5) * floor_cell_m_;
      // Cheap reject: far from every line (cell diagonal + half width).
      bool near = std::fabs(std::hypot(xc, yc) - radius) < 0.06;
      for (std::size_t k = 0; k < lines.size() && !near; ++k) near = segDistance(lines[k], xc, yc) < 0.06;
      if (!near) continue;
      int covered = 0;
      for (int sj = -1; sj <= 1; ++sj)
        for (int si = -1; si <= 1; ++si) {
          const double x = xc + si * floor_cell_m_ / 3, y = yc + sj * floor_cell_m_ / 3;
          bool on = std::fabs(std::hypot(x, y) - radius) <= half_w;
          for (std::size_t k = 0; k < lines.size() && !on; ++k) on = segDistance(lines[k], x, y) <= half_w;
          covered += on ? 1 : 0;
        }
      const float a = static_cast<float>(covered) / 9.0F;
      Colour& c = floor_[static_cast<std::size_t>(j * floor_w_ + i)];
      c = {f.carpet.b + a * (f.line.b - f.carpet.b), f.carpet.g + a * (f.line.g - f.carpet.g),
           f.carpet.r + a * (f.line.r - f.carpet.r)};
    }
  }
}

Colour Renderer::floorColour(double x_m, double y_m) const {
  const int i = static_cast<int>(std::floor((x_m - floor_x0_) / floor_cell_m_));
  const int j = static_cast<int>(std::floor((y_m - floor_y0_) / floor_cell_m_));
  if (i < 0 || j < 0 || i >= floor_w_ || j >= floor_h_) return world_.room.floor;
  return floor_[static_cast<std::size_t>(j * floor_w_ + i)];
}

}  // namespace natlm::sim
