#pragma once
// The representations natlm modules exchange, as C++ types, with the checks receivers run before
// use (architecture.md, "Topics"; B-Human's RobotPose::verify idea). Each type has a fixed upper
// bound on its sizes so it maps onto a bounded IDL type (interfaces/idl/) and preallocates.
// verify() returns a reason instead of throwing: a bad sample is data to drop and count.
#include <array>
#include <cmath>
#include <cstdint>
#include <string_view>

#include "natlm/interfaces/camera.hpp"
#include "natlm/interfaces/heading_likelihood.hpp"
#include "natlm/interfaces/motion_and_features.hpp"

namespace natlm {

/// One weighted Gaussian over the robot pose (field coordinates).
struct PoseHypothesis {
  float weight = 0.0f;     ///< 0..1; the weights of one message sum to 1
  float x_m = 0.0f;        ///< metres
  float y_m = 0.0f;        ///< metres
  float theta_deg = 0.0f;  ///< degrees [0, 360)
  /// Upper triangle of the 3x3 covariance: xx, xy, xt, yy, yt, tt (m^2, m*deg, deg^2).
  std::array<float, 6> cov{};
};

/// Weighted pose Gaussians: the filter's output (heaviest first, the filter's best at index 0), or
/// candidate poses from a relocalisation. Up to kMax hypotheses, `n` of them valid.
struct PoseHypotheses {
  static constexpr int kMax = 12;
  std::int64_t stamp_us = 0;  ///< microseconds (host clock): the last input folded in
  std::uint8_t team = 0;
  std::uint8_t player = 0;
  int n = 0;
  std::array<PoseHypothesis, kMax> hypotheses{};
  std::uint32_t status =
      0;  ///< the filter's status bits of the cycle (mhkf.hpp, StatusFlag); 0 for candidates
};

/// One von Mises component of a compact heading likelihood (TeamSummary).
struct VonMisesMode {
  float mean_deg = 0.0f;  ///< [0, 360)
  float kappa = 0.0f;     ///< concentration, >= 0 (0 = flat); about 1 / sigma_rad^2 when large
  float weight = 0.0f;    ///< 0..1; the weights of one summary sum to at most 1 (rest is uniform)
};

/// What a robot tells its teammates (<= 128 bytes once encoded: dds/team_summary_codec.hpp).
struct TeamSummary {
  static constexpr int kMaxModes = 3;
  enum Flag : std::uint8_t { kFallen = 1, kLost = 2, kPenalised = 4, kHeadingValid = 8, kPoseValid = 16 };

  std::int64_t stamp_us = 0;  ///< microseconds (sender's clock)
  std::uint8_t team = 0;
  std::uint8_t player = 0;
  std::uint8_t flags = 0;                ///< Flag bits
  std::uint16_t sequence = 0;            ///< per-sender message counter (wraps)
  float x_m = 0.0f, y_m = 0.0f;          ///< metres, |.| < 327 (int16 centimetres on the wire)
  float theta_deg = 0.0f;                ///< degrees [0, 360)
  float std_x_m = 0.0f, std_y_m = 0.0f;  ///< standard deviations, metres, >= 0
  float corr_xy = 0.0f;                  ///< correlation coefficient, -1..1
  float std_theta_deg = 0.0f;            ///< degrees, >= 0
  float heading_confidence = 0.0f;       ///< 0..1 (HeadingLikelihood::confidence)
  int n_modes = 0;
  std::array<VonMisesMode, kMaxModes> modes{};
  float camera_yaw_deg =
      0.0f;  ///< the camera the modes are of, against the body (HeadingLikelihood::camera_yaw_deg)
};

/// One colour band between two edges on the horizon (source report, appendix: stereo method).
struct ColourBand {
  float bearing_start_deg = 0.0f;      ///< field bearing, degrees [0, 360)
  float bearing_end_deg = 0.0f;        ///< field bearing, degrees [0, 360)
  float y = 0.0f, u = 0.0f, v = 0.0f;  ///< mean colour, 0..255
};

/// The bands a robot sees from a known pose, for the cooperative landmark method.
struct ColourBands {
  static constexpr int kMax = 32;
  std::int64_t stamp_us = 0;
  std::uint8_t team = 0;
  std::uint8_t player = 0;
  float x_m = 0.0f, y_m = 0.0f, theta_deg = 0.0f;  ///< pose the bands were seen from
  int n = 0;
  std::array<ColourBand, kMax> bands{};
};

/// What a receiver knows when it checks a sample.
struct VerifyContext {
  std::int64_t now_us = 0;                             ///< receiver's clock; 0 = do not check the stamp's age
  std::int64_t max_age_us = 2'000'000;                 ///< older than now - max_age is stale
  std::int64_t max_future_us = 200'000;                ///< newer than now + max_future is insane
  std::uint32_t known_players = 0xFEu;                 ///< bit k set: player k may send (1..7 by default)
  int heading_bins = HeadingLikelihood::kDefaultBins;  ///< required bin count
  float sum_tolerance = 1e-3f;                         ///< |sum - 1| allowed for a distribution
};

/// nullptr when the sample is usable, else a static string naming the first failed check.
using VerifyResult = const char*;

namespace detail {
inline bool finiteIn(float x, float lo, float hi) { return std::isfinite(x) && x >= lo && x <= hi; }
inline VerifyResult checkSender(std::uint8_t player, const VerifyContext& c) {
  if (player >= 32 || ((c.known_players >> player) & 1u) == 0u) return "unknown sender";
  return nullptr;
}
inline VerifyResult checkStamp(std::int64_t stamp_us, const VerifyContext& c) {
  if (stamp_us <= 0) return "stamp not positive";
  if (c.now_us != 0 && (stamp_us < c.now_us - c.max_age_us || stamp_us > c.now_us + c.max_future_us))
    return "stamp outside the accepted window";
  return nullptr;
}
}  // namespace detail

inline VerifyResult verify(const HeadingLikelihood& h, const VerifyContext& c) {
  if (auto r = detail::checkSender(h.player, c)) return r;
  if (auto r = detail::checkStamp(h.stamp_us, c)) return r;
  if (h.bins() != c.heading_bins) return "bin count";
  double sum = 0.0;
  for (float x : h.p) {
    if (!std::isfinite(x) || x < 0.0f) return "bin not finite or negative";
    sum += x;
  }
  if (std::fabs(sum - 1.0) > c.sum_tolerance) return "bins not normalised";
  if (!detail::finiteIn(h.confidence, 0.0f, 1.0f)) return "confidence outside 0..1";
  if (!validHeadYaw(h.camera_yaw_deg)) return "camera yaw outside -180..180";
  if (h.n_modes < 0 || h.n_modes > HeadingLikelihood::kMaxModes) return "mode count";
  for (int i = 0; i < h.n_modes; ++i) {
    const auto& m = h.modes[static_cast<std::size_t>(i)];
    if (!detail::finiteIn(m.centre_heading_deg, 0.0f, 360.0f) || !detail::finiteIn(m.mass, 0.0f, 1.0f) ||
        !detail::finiteIn(m.spread_deg, 0.0f, 360.0f))
      return "mode out of range";
  }
  return nullptr;
}

inline VerifyResult verify(const PoseHypotheses& h, const VerifyContext& c) {
  if (auto r = detail::checkSender(h.player, c)) return r;
  if (auto r = detail::checkStamp(h.stamp_us, c)) return r;
  if (h.n < 0 || h.n > PoseHypotheses::kMax) return "hypothesis count";
  double sum = 0.0;
  for (int i = 0; i < h.n; ++i) {
    const auto& p = h.hypotheses[static_cast<std::size_t>(i)];
    if (!detail::finiteIn(p.weight, 0.0f, 1.0f)) return "weight outside 0..1";
    if (!detail::finiteIn(p.x_m, -100.0f, 100.0f) || !detail::finiteIn(p.y_m, -100.0f, 100.0f) ||
        !detail::finiteIn(p.theta_deg, 0.0f, 360.0f))
      return "pose out of range";
    for (float v : p.cov)
      if (!std::isfinite(v)) return "covariance not finite";
    // Diagonal variances must be non-negative (a covariance matrix is positive semi-definite).
    if (p.cov[0] < 0.0f || p.cov[3] < 0.0f || p.cov[5] < 0.0f) return "negative variance";
    sum += p.weight;
  }
  if (h.n > 0 && std::fabs(sum - 1.0) > c.sum_tolerance) return "weights not normalised";
  return nullptr;
}

inline VerifyResult verify(const TeamSummary& s, const VerifyContext& c) {
  if (auto r = detail::checkSender(s.player, c)) return r;
  if (s.stamp_us <= 0) return "stamp not positive";  // the sender's clock: no age check
  if (!detail::finiteIn(s.x_m, -327.0f, 327.0f) || !detail::finiteIn(s.y_m, -327.0f, 327.0f) ||
      !detail::finiteIn(s.theta_deg, 0.0f, 360.0f))
    return "pose out of range";
  if (!detail::finiteIn(s.std_x_m, 0.0f, 655.0f) || !detail::finiteIn(s.std_y_m, 0.0f, 655.0f) ||
      !detail::finiteIn(s.corr_xy, -1.0f, 1.0f) || !detail::finiteIn(s.std_theta_deg, 0.0f, 655.0f))
    return "covariance out of range";
  if (!detail::finiteIn(s.heading_confidence, 0.0f, 1.0f)) return "confidence outside 0..1";
  if (!validHeadYaw(s.camera_yaw_deg)) return "camera yaw outside -180..180";
  if (s.n_modes < 0 || s.n_modes > TeamSummary::kMaxModes) return "mode count";
  double w = 0.0;
  for (int i = 0; i < s.n_modes; ++i) {
    const auto& m = s.modes[static_cast<std::size_t>(i)];
    if (!detail::finiteIn(m.mean_deg, 0.0f, 360.0f) || !detail::finiteIn(m.kappa, 0.0f, 1e4f) ||
        !detail::finiteIn(m.weight, 0.0f, 1.0f))
      return "mode out of range";
    w += m.weight;
  }
  if (w > 1.0 + c.sum_tolerance) return "mode weights above 1";
  return nullptr;
}

inline VerifyResult verify(const ColourBands& b, const VerifyContext& c) {
  if (auto r = detail::checkSender(b.player, c)) return r;
  if (b.stamp_us <= 0) return "stamp not positive";
  if (!detail::finiteIn(b.x_m, -100.0f, 100.0f) || !detail::finiteIn(b.y_m, -100.0f, 100.0f) ||
      !detail::finiteIn(b.theta_deg, 0.0f, 360.0f))
    return "pose out of range";
  if (b.n < 0 || b.n > ColourBands::kMax) return "band count";
  for (int i = 0; i < b.n; ++i) {
    const auto& d = b.bands[static_cast<std::size_t>(i)];
    if (!detail::finiteIn(d.bearing_start_deg, 0.0f, 360.0f) ||
        !detail::finiteIn(d.bearing_end_deg, 0.0f, 360.0f))
      return "band bearing out of range";
    if (!detail::finiteIn(d.y, 0.0f, 255.0f) || !detail::finiteIn(d.u, 0.0f, 255.0f) ||
        !detail::finiteIn(d.v, 0.0f, 255.0f))
      return "band colour out of range";
  }
  return nullptr;
}

/// What is wrong with a frame's occluder boxes (nullptr: nothing); `box` is set to the bad box's
/// index, or -1 when the count itself is out of range. verify() and the horizon sampler both use it.
inline VerifyResult occluderProblem(const CameraFrame& f, int& box) {
  box = -1;
  if (f.n_occluders < 0 || f.n_occluders > CameraFrame::kMaxOccluders) return "occluder count out of range";
  for (box = 0; box < f.n_occluders; ++box) {
    const ImageBox& b = f.occluders[static_cast<std::size_t>(box)];
    if (!std::isfinite(b.u0) || !std::isfinite(b.v0) || !std::isfinite(b.u1) || !std::isfinite(b.v1))
      return "occluder box not finite";
    if (b.u1 < b.u0 || b.v1 < b.v0) return "occluder box corners out of order";
  }
  box = -1;
  return nullptr;
}

inline VerifyResult verify(const Odometry& o, const VerifyContext& c) {
  if (auto r = detail::checkStamp(o.stamp_us, c)) return r;
  // (a step of a Nao's walk: centimetres and degrees; a metre or half a turn is not odometry)
  if (!std::isfinite(o.dx_m) || !std::isfinite(o.dy_m) || std::fabs(o.dx_m) > 1.0 || std::fabs(o.dy_m) > 1.0)
    return "odometry translation not finite or above 1 m";
  if (!std::isfinite(o.dtheta_deg) || std::fabs(o.dtheta_deg) > 180.0)
    return "odometry turn outside -180..180";
  return nullptr;
}

inline VerifyResult verify(const FieldFeatures& f, const VerifyContext& c) {
  if (auto r = detail::checkStamp(f.stamp_us, c)) return r;
  if (f.n < 0 || f.n > FieldFeatures::kMax) return "feature count";
  for (int i = 0; i < f.n; ++i) {
    const FieldFeature& x = f.features[static_cast<std::size_t>(i)];
    if (static_cast<int>(x.kind) >= kFieldFeatureKinds) return "feature kind";
    if (!std::isfinite(x.range_m) || x.range_m < 0.0 || x.range_m > 100.0) return "feature range";
    if (!std::isfinite(x.bearing_deg) || std::fabs(x.bearing_deg) > 360.0) return "feature bearing";
    if (!std::isfinite(x.range_sigma_m) || x.range_sigma_m <= 0.0 || !std::isfinite(x.bearing_sigma_deg) ||
        x.bearing_sigma_deg <= 0.0)
      return "feature sigma not positive";
  }
  return nullptr;
}

inline VerifyResult verify(const GameEvent& e, const VerifyContext& c) {
  if (auto r = detail::checkStamp(e.stamp_us, c)) return r;
  if (e.kind != GameEvent::kPickedUp) return "unknown game event";
  return nullptr;
}

/// A CameraFrame only travels in-process (the host hands it over); check what a module relies on.
inline VerifyResult verify(const CameraFrame& f, const VerifyContext& c) {
  if (auto r = detail::checkStamp(f.stamp_us, c)) return r;
  if (f.image.data == nullptr || f.image.width <= 0 || f.image.height <= 0) return "empty image";
  int box = -1;
  return occluderProblem(f, box);
}

/// The name of each representation on the bus (a topic carries exactly one of them).
template <class T>
struct RepresentationName;
#define NATLM_REPRESENTATION_NAME(T)              \
  template <>                                     \
  struct RepresentationName<T> {                  \
    static constexpr std::string_view value = #T; \
  }
NATLM_REPRESENTATION_NAME(HeadingLikelihood);
NATLM_REPRESENTATION_NAME(PoseHypotheses);
NATLM_REPRESENTATION_NAME(TeamSummary);
NATLM_REPRESENTATION_NAME(ColourBands);
NATLM_REPRESENTATION_NAME(CameraFrame);
NATLM_REPRESENTATION_NAME(Odometry);
NATLM_REPRESENTATION_NAME(FieldFeatures);
NATLM_REPRESENTATION_NAME(GameEvent);
#undef NATLM_REPRESENTATION_NAME

}  // namespace natlm
