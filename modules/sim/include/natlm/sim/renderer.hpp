#pragma once
// Camera renderer: per-pixel ray casting into the 2.5D world (floor with field lines, prisms,
// ceiling), then the photometric effects the report names as error sources (source report,
// section 5: lighting, blur while walking) plus sensor noise, vignetting and YUV422 chroma sharing.
//
// Fast because walls and objects are vertical: for a pose, horizontal rays are cast once per
// bearing bin (about two per pixel column) and sorted by distance; each pixel then only walks the
// few hits of its bin, checking the height of its own 3D ray there. All buffers are allocated at
// construction; render() and renderRows() allocate nothing.
#include <vector>

#include <opencv2/core/mat.hpp>

#include "natlm/sim/camera_model.hpp"
#include "natlm/sim/rng.hpp"
#include "natlm/sim/scene.hpp"
#include "natlm/sim/world.hpp"

namespace natlm::sim {

/// Photometric effects of one frame (drawn per frame by drawEffects in sim_config.hpp).
struct Effects {
  double gain = 1.0;                          ///< overall exposure multiplier (lighting change)
  double wb_b = 1.0, wb_g = 1.0, wb_r = 1.0;  ///< white-balance channel multipliers
  double vignetting = 0.0;                    ///< relative darkening at the image corners, [0, 1)
  double noise_sigma = 0.0;                   ///< Gaussian sensor noise per channel, grey levels
  int blur_px = 0;                            ///< horizontal motion-blur box length, pixels (<= 1: none)
  int blur_v_px = 0;                          ///< vertical motion-blur box length (a walk's bob), pixels
  double lens_blur_sigma_px = 0.0;            ///< the lens's softness: Gaussian blur sd, pixels (0: sharp)
  bool chroma_422 = false;                    ///< pixel pairs share chroma, as the Nao's YUV422 does
};

class Renderer {
 public:
  /// Builds the static primitives and the floor map of `world` (once), sizes every buffer for `cam`.
  Renderer(const World& world, const CameraModel& cam, int max_occluders = 32);

  /// Replaces the dynamic occluders (reuses capacity; at most max_occluders are used).
  void setOccluders(const std::vector<Occluder>& occluders);
  /// The whole frame, BGR8. The returned Mat is the renderer's buffer: valid until the next call.
  const cv::Mat& render(const RobotPose& pose, const Effects& effects, Rng& rng);
  /// Only rows [v_min, v_max] (clamped to the image), the rest black: a horizon band for the live
  /// demo at a fraction of the cost. Effects apply to the band only.
  const cv::Mat& renderRows(const RobotPose& pose, int v_min, int v_max, const Effects& effects, Rng& rng);

  [[nodiscard]] const CameraModel& camera() const { return cam_; }
  /// Radial lens distortion: a ray at undistorted normalised radius r lands at r (1 + k1 r^2)
  /// (k1 < 0: barrel, as wide lenses are). 0: a pinhole. Applies to every later render.
  void setDistortion(double k1) { k1_ = k1; }
  [[nodiscard]] const std::vector<Prim>& staticPrims() const { return prims_static_; }

 private:
  static constexpr int kMaxHits = 24;  ///< hits kept per bearing bin (nearest first)
  void castBins(const RobotPose& pose, int v_min, int v_max);
  void shadeRows(const RobotPose& pose, int v_min, int v_max);
  void applyEffects(int v_min, int v_max, const Effects& fx, Rng& rng);
  [[nodiscard]] Colour floorColour(double x_m, double y_m) const;
  void buildFloorMap();

  World world_;
  CameraModel cam_;
  std::vector<Prim> prims_static_, prims_;  ///< prims_ = static + current occluders
  std::size_t max_prims_ = 0;
  // Floor map over the carpet (colour per cell), room floor elsewhere.
  std::vector<Colour> floor_;
  int floor_w_ = 0, floor_h_ = 0;
  double floor_x0_ = 0, floor_y0_ = 0, floor_cell_m_ = 0.02;
  // Bearing bins of the current pose.
  std::vector<Hit> hits_;
  std::vector<int> hit_count_;
  int bins_ = 0, max_bins_ = 0;
  double rel_min_rad_ = 0, bin_rad_ = 0;
  // Images.
  cv::Mat fimg_;  ///< CV_32FC3 linear render
  cv::Mat out_;   ///< CV_8UC3 result
  std::vector<float> vignette_, row_tmp_;
  double k1_ = 0.0;            ///< setDistortion
  std::vector<float> colTmp_;  ///< one column while the vertical blur runs (sized at the first)
  /// The undistorted normalised image coordinates of pixel (u, v) (the ray it sees).
  void rayOf(double u, double v, double& a, double& b) const;
};

/// One-shot render (builds a Renderer; for tests and tools, not for loops).
cv::Mat render(const World& world, const CameraModel& cam, const RobotPose& pose, const Effects& effects,
               Rng& rng, const std::vector<Occluder>& occluders = {});

}  // namespace natlm::sim
