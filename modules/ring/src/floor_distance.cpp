// Ground-contact distances of the surroundings from the calibration frames (floor_distance.hpp).
#include "natlm/ring/floor_distance.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <opencv2/core/matx.hpp>

#include "natlm/core/angles.hpp"
#include "natlm/core/median.hpp"

namespace natlm::ring {
namespace {

struct Yuv {
  double y, u, v;
};

Yuv pixel(const ImageView& im, int r, int c) {
  const std::uint8_t* p =
      im.data + static_cast<std::size_t>(r) * im.stride + 3u * static_cast<std::size_t>(c);
  const double b = p[0], g = p[1], rr = p[2];
  const double y = 0.299 * rr + 0.587 * g + 0.114 * b;
  return {y, 128.0 + 0.564 * (b - y), 128.0 + 0.713 * (rr - y)};
}

double median(std::vector<double>& v) { return upperMedianInPlace(v, std::nan("")); }

bool near(const Yuv& q, const Yuv& ref, double chroma, double luma) {
  return std::fabs(q.u - ref.u) <= chroma && std::fabs(q.v - ref.v) <= chroma &&
         std::fabs(q.y - ref.y) <= luma;
}

/// The geometry of one view: the ground plane's normal ("up") in camera coordinates from the
/// horizon line (the vanishing line of the ground, l = p0 x p1, n ~ K^T l).
struct ViewGeometry {
  cv::Matx33d k_inv;
  cv::Vec3d up, forward, left;
  double v0, v1, u0, u1;
  [[nodiscard]] double horizonRow(double u) const { return v0 + (v1 - v0) * (u - u0) / (u1 - u0); }
};

ViewGeometry geometry(const FloorView& view, const CameraIntrinsics& cam) {
  const HorizonLine& h = view.horizon;
  if (!(std::fabs(h.u1 - h.u0) > 1.0))
    throw std::invalid_argument("floorDistances: the horizon line must span the image horizontally");
  const cv::Matx33d k(cam.fx, 0, cam.cx, 0, cam.fy, cam.cy, 0, 0, 1);
  ViewGeometry g;
  g.k_inv = cv::Matx33d(1.0 / cam.fx, 0, -cam.cx / cam.fx, 0, 1.0 / cam.fy, -cam.cy / cam.fy, 0, 0, 1);
  g.u0 = h.u0;
  g.v0 = h.v0;
  g.u1 = h.u1;
  g.v1 = h.v1;
  const cv::Vec3d l = cv::Vec3d(h.u0, h.v0, 1.0).cross(cv::Vec3d(h.u1, h.v1, 1.0));
  cv::Vec3d n = k.t() * l;
  n /= cv::norm(n);
  // "Up" is the side of the horizon the image's top is on: a pixel below the line looks down.
  const cv::Vec3d below = g.k_inv * cv::Vec3d(cam.cx, g.horizonRow(cam.cx) + 50.0, 1.0);
  if (n.dot(below) > 0.0) n = -n;
  g.up = n;
  g.forward = cv::Vec3d(0, 0, 1) - n[2] * n;
  g.forward /= cv::norm(g.forward);
  g.left = n.cross(g.forward);
  return g;
}

/// Top of the run of `is_floor` pixels reaching up from `start` (row), stepping over gaps of up
/// to `gap` rows; stops above the horizon. Returns the topmost floor row, or -1.
template <class IsFloor>
int floorTop(const ImageView& im, int col, int start, double horizon_row, int gap, IsFloor is_floor) {
  int top = -1, last = start + 1;
  for (int r = start; r > horizon_row; --r) {
    if (is_floor(pixel(im, r, col))) {
      top = r;
      last = r;
    } else if (last - r > gap) {
      break;
    }
  }
  return top;
}

}  // namespace

std::vector<float> floorDistances(const std::vector<FloorView>& views, const CameraIntrinsics& cam,
                                  double resolution_deg, const FloorParams& p, FloorReport* report) {
  if (!(resolution_deg > 0.0 && resolution_deg <= 90.0))
    throw std::invalid_argument("floorDistances: resolution_deg must be in (0, 90]");
  if (!(cam.fx > 0.0 && cam.fy > 0.0 && cam.height_m > 0.0))
    throw std::invalid_argument("floorDistances: the camera needs fx, fy and height_m > 0");
  const int bins = static_cast<int>(std::lround(360.0 / resolution_deg));
  for (const FloorView& v : views)
    if (v.image.format != PixelFormat::kBgr8 || !v.image.data || v.image.width < 2 ||
        v.image.height <= p.bottom_rows || v.image.stride < 3u * static_cast<std::size_t>(v.image.width))
      throw std::invalid_argument(
          "floorDistances: calibration images must be BGR8 and larger than bottom_rows");

  // Pass 1: per view the carpet colour (median of its bottom rows); over all views the colour of
  // the floor just above the carpet's edge (median of the probes).
  std::vector<Yuv> carpet(views.size());
  std::vector<std::vector<int>> carpet_top(views.size());  // per view and column, -1: no carpet
  std::vector<double> fy, fu, fv;
  std::vector<ViewGeometry> geo;
  geo.reserve(views.size());
  for (std::size_t i = 0; i < views.size(); ++i) {
    const ImageView& im = views[i].image;
    geo.push_back(geometry(views[i], cam));
    std::vector<double> cy, cu, cv;
    for (int r = im.height - p.bottom_rows; r < im.height; ++r)
      for (int c = 0; c < im.width; c += 2) {
        const Yuv q = pixel(im, r, c);
        cy.push_back(q.y);
        cu.push_back(q.u);
        cv.push_back(q.v);
      }
    carpet[i] = {median(cy), median(cu), median(cv)};
    carpet_top[i].resize(static_cast<std::size_t>(im.width));
    for (int c = 0; c < im.width; ++c) {
      const double hr = geo[i].horizonRow(c);
      const int top = floorTop(im, c, im.height - 1, hr, p.carpet_gap_px, [&](const Yuv& q) {
        return near(q, carpet[i], p.carpet_chroma_tol, p.carpet_luma_tol);
      });
      carpet_top[i][static_cast<std::size_t>(c)] = top;
      const int probe = top - p.floor_probe_px;
      if (top < 0 || probe <= hr) continue;
      const Yuv q = pixel(im, probe, c);
      fy.push_back(q.y);
      fu.push_back(q.u);
      fv.push_back(q.v);
    }
  }
  const Yuv floor{median(fy), median(fu), median(fv)};

  // Pass 2: the contact per column, its ray onto the ground, the distance from the centre per bin.
  std::vector<std::vector<double>> per_bin(static_cast<std::size_t>(bins));
  int columns = 0, inside = 0;
  for (std::size_t i = 0; i < views.size(); ++i) {
    const ImageView& im = views[i].image;
    const ViewGeometry& g = geo[i];
    for (int c = 0; c < im.width; ++c) {
      const double hr = g.horizonRow(c);
      int top = carpet_top[i][static_cast<std::size_t>(c)];
      if (top < 0) continue;
      if (std::isfinite(floor.y)) {
        const int beyond = floorTop(im, c, top - 1, hr, p.floor_gap_px, [&](const Yuv& q) {
          return near(q, floor, p.floor_chroma_tol, p.floor_luma_tol) ||
                 near(q, carpet[i], p.carpet_chroma_tol, p.carpet_luma_tol);
        });
        // A floor reaching (nearly) up to the horizon is no floor: the colour probed above the
        // carpet was a wall standing on it; the carpet's edge is then the contact.
        const double min_depth_px = cam.fy * cam.height_m / p.max_distance_m + 1.0;
        if (beyond >= 0 && beyond > hr + min_depth_px) top = beyond;
      }
      // The contact is the top edge of the topmost floor pixel.
      const cv::Vec3d ray = g.k_inv * cv::Vec3d(c, top - 0.5, 1.0);
      const double down = -g.up.dot(ray);
      if (!(down > 1e-9)) continue;
      const cv::Vec3d hit = ray * (cam.height_m / down);
      const cv::Vec3d flat = hit + cam.height_m * g.up;  // the horizontal part of the ray to the base
      const double d = cv::norm(flat);
      if (!(d > 0.0) || d > p.max_distance_m) continue;
      const double bearing =
          views[i].heading_deg + std::atan2(flat.dot(g.left), flat.dot(g.forward)) * kDegPerRad;
      const double x = views[i].x_m + d * std::cos(bearing * kRadPerDeg);
      const double y = views[i].y_m + d * std::sin(bearing * kRadPerDeg);
      if (std::fabs(x) < p.field_half_length_m && std::fabs(y) < p.field_half_width_m) {
        ++inside;
        continue;
      }
      const double from_centre = wrap360(std::atan2(y, x) * kDegPerRad);
      per_bin[static_cast<std::size_t>(
                  wrapIndex(static_cast<int>(std::lround(from_centre / resolution_deg)), bins))]
          .push_back(std::hypot(x, y));
      ++columns;
    }
  }
  std::vector<float> out(static_cast<std::size_t>(bins), 0.0f);
  int known = 0;
  for (std::size_t k = 0; k < out.size(); ++k) {
    if (per_bin[k].empty()) continue;
    out[k] = static_cast<float>(median(per_bin[k]));
    ++known;
  }
  if (report) {
    report->columns = columns;
    report->inside_field = inside;
    report->known_bins = known;
    report->floor_y = floor.y;
    report->floor_u = floor.u;
    report->floor_v = floor.v;
  }
  return out;
}

}  // namespace natlm::ring
