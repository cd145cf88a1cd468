#pragma once
// HorizonSampler: samples a camera image along the kinematic horizon line.
// A band of rows parallel to the line (not one row), bilinear interpolation, YUV output, the bearing
// of every column relative to the optical axis, and a validity mask (outside the image, ...).
#include <stdexcept>
#include <vector>

#include "natlm/horizon/occluder_mask.hpp"
#include "natlm/interfaces/camera.hpp"
#include "natlm/interfaces/horizon_scan.hpp"

namespace natlm::horizon {

struct SamplerParams {
  int band_rows = 9;            ///< rows in the band (odd: the middle one is the horizon itself)
  double row_spacing_px = 2.0;  ///< perpendicular distance between band rows, pixels
  double column_step_px = 1.0;  ///< step along the line between samples, pixels
  int max_cols = 1024;          ///< capacity reserved for columns
  OccluderParams occluders;     ///< masking of occluders standing on the field (off by default)
  /// > 0: row_spacing_px and column_step_px are pixels of a camera with this focal length (the
  /// reference camera, 300 px: a 320x240 Nao image); for a camera with focal length fx the band is
  /// sampled at fx / reference_focal_px times those steps, so it covers the same angles with the
  /// same number of samples at any resolution, and the scan's row offsets are written in reference
  /// pixels (image pixels * reference_focal_px / fx). 0: image pixels throughout.
  double reference_focal_px = 0.0;
  /// true: every band row keeps one elevation across the image (its offset from the line grows
  /// towards the image's sides as the rays get longer, by 1 / cos(bearing) for a level camera), so
  /// a row means the same height in the surroundings at the image's edge as at its centre; the
  /// row offsets are those at the foot of the perpendicular from the principal point.
  bool constant_elevation = false;
  /// Sample eight columns at a time with AVX2 where the CPU has it, else four at a time with SSE2 on
  /// any x86-64 CPU (the same values as the portable loop); false: the portable loop always (tests
  /// compare them).
  bool simd = true;
  /// With simd: false takes the SSE2 rows even where AVX2 runs (what a CPU without AVX2 gets).
  bool avx2 = true;
};

/// The frame shows no horizon: the line lies wholly outside the image (a robot looking down at the
/// ball) or the camera is rolled past 78 degrees (a fallen robot). Not an input error: the view says
/// nothing about the heading.
struct NoHorizonInView : std::invalid_argument {
  using std::invalid_argument::invalid_argument;
};

/// Bearing (degrees, CCW/left positive) relative to the optical axis of the point at signed
/// distance `s_px` along the horizon line from the foot of the perpendicular from the principal
/// point, for a pinhole camera with focal length `f_px` and principal-point-to-line distance `d_px`:
/// atan2(s, sqrt(f^2 + d^2)). For a level camera (d = 0) it is atan2(cx - u, fx).
double bearingAlongHorizon(double s_px, double d_px, double f_px);

class HorizonSampler {
 public:
  explicit HorizonSampler(const SamplerParams& params);
  /// Fills `out` (reusing its buffers). Samples outside the image, samples inside the frame's
  /// occluder boxes (CameraFrame::occluders, from the framework's detectors), and columns an occluder
  /// standing on the field hides (when params.occluders.enabled), are marked invalid. Not
  /// thread-safe: the occluder mask keeps scratch buffers (one sampler per thread).
  /// Throws std::invalid_argument for an empty image, a non-finite or degenerate horizon or a bad
  /// occluder box, and NoHorizonInView (derived from it) for a horizon line that does not cross the
  /// image at all or a nearly vertical one.
  void sample(const CameraFrame& frame, HorizonScan& out) const;
  /// The same without exceptions, for the per-frame path (a head looking down at the ball has no
  /// horizon in view every frame; throwing would allocate): nullptr when `out` holds the band, else
  /// a static string naming the problem, with *no_horizon (when given) true for the two cases
  /// sample() reports as NoHorizonInView. A bad occluder box gives kBadOccluders (sample() names the box).
  const char* trySample(const CameraFrame& frame, HorizonScan& out, bool* no_horizon = nullptr) const;
  static const char kBadOccluders[];  ///< "bad occluder box" (one address: compare the pointer)
  [[nodiscard]] const SamplerParams& params() const { return params_; }

 private:
  SamplerParams params_;
  mutable OccluderMask mask_;
  mutable int masked_ = 0, boxed_ = 0;
  // per-column scratch of sample(), sized max_cols at construction: the line point, and how much a
  // row's offset stretches there (constant elevation)
  mutable std::vector<float> lineU_, lineV_, rowStretch_;
  bool avx2_ = false;  // the AVX2 rows (params.simd, params.avx2 and the CPU has AVX2)
  bool sse2_ = false;  // else the SSE2 rows (params.simd on x86-64)

 public:
  /// Columns the occluder mask removed from the last frame.
  [[nodiscard]] int maskedColumns() const { return masked_; }
  /// Band samples the last frame's occluder boxes removed.
  [[nodiscard]] int boxedSamples() const { return boxed_; }
};

}  // namespace natlm::horizon
