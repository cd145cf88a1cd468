#pragma once
// Parameters of the simulator (config/sim/sim.yml): camera, pose jitter, kinematic horizon error,
// photometric effects, and the match simulation. Every key is required; loadSimParams names the
// missing or out-of-range one.
#include <string>

#include "natlm/sim/camera_model.hpp"
#include "natlm/sim/detector.hpp"
#include "natlm/sim/renderer.hpp"
#include "natlm/sim/rng.hpp"

namespace natlm::sim {

struct PoseParams {
  double pitch_min_deg = -3.0, pitch_max_deg = 18.0;  ///< uniform (head tilt + walking sway)
  double roll_sigma_deg = 2.0, roll_max_deg = 5.0;    ///< normal, redrawn beyond the limit
  double height_sigma_m = 0.01;                       ///< camera height jitter (normal)
  double field_margin_m = 0.0;                        ///< poses within the field lines + margin
};

struct HorizonErrorParams {
  double pitch_sigma_deg = 0.7, roll_sigma_deg = 0.7;  ///< joint-angle error behind the kinematic horizon
  /// A fixed error on top (a head calibration that is off): each frame's kinematic pitch (roll) is
  /// off by this many degrees (`natlm sim frames`). 0: none.
  double pitch_offset_deg = 0.0, roll_offset_deg = 0.0;
  /// true: each frame's offsets take a random sign (drawn on a stream of their own, so the images and
  /// every other column stay the same): an error of that size either way, not one calibration's.
  bool offset_random_sign = false;
  /// true: the calibration frames' horizon lines carry the same error (sigmas and offsets; a robot
  /// turned on the centre spot has the same head), each on a stream of its own; false: exact.
  bool on_ring_frames = false;
};

/// Ranges the per-frame effects are drawn from.
struct EffectsParams {
  double gain_min = 0.75, gain_max = 1.25;
  double white_balance_sigma = 0.06;  ///< relative, per channel
  double vignetting_min = 0.1, vignetting_max = 0.35;
  double noise_sigma_min = 2.0, noise_sigma_max = 6.0;  ///< grey levels
  double blur_probability = 0.6;                        ///< share of frames with motion blur
  int blur_max_px = 12;                                 ///< box length drawn uniformly in [2, max]
  bool chroma_422 = true;
  bool ring_blur = false;           ///< the calibration frames are taken standing still: no blur by default
  bool ring_occluders = false;      ///< the calibration field is clear of robots and people
  double distortion_k1 = 0.0;       ///< radial lens distortion (Renderer::setDistortion), every frame
  double lens_blur_sigma_px = 0.0;  ///< the lens's softness, every frame (Effects::lens_blur_sigma_px)
  double blur_vertical_probability = 0.0;  ///< share of frames with vertical motion blur (a walk's bob)
  int blur_vertical_max_px = 0;            ///< its box length, uniform in [2, max]
  /// The lighting since the calibration: every frame (not the ring frames) at this exposure gain, and
  /// warmer by this share (red times 1 + d, blue times 1 - d) on top of its own draws.
  double drift_gain = 1.0, drift_white_balance = 0.0;
};

struct MatchParams {
  double rate_hz = 30.0;  ///< camera frame (sequence row) rate
  double walk_speed_max_mps = 0.3;
  double turn_rate_max_dps = 60.0;
  double kidnap_rate_per_min = 1.0;   ///< referee pick-ups per robot
  double odom_scale_sigma = 0.05;     ///< per-robot systematic scale error of translation
  double odom_drift_deg_per_m = 3.0;  ///< per-robot systematic heading drift per metre walked (sigma)
  double odom_trans_noise = 0.05;     ///< random error per step, fraction of the step
  double odom_rot_noise = 0.05;       ///< random rotation error per step, fraction of the turn
  double odom_rot_per_m_deg = 2.0;    ///< random-walk heading error, sigma deg per sqrt(m) walked
  double slip_rate_per_min = 1.0;     ///< foot slips: a sudden unodometered displacement
  double slip_size_m = 0.1, slip_turn_deg = 10.0;
  double detect_probability = 0.6;    ///< per feature in view, per frame
  double false_positive_rate = 0.02;  ///< spurious detections per frame
  double feature_range_max_m = 5.0, post_range_max_m = 6.0;
  double range_sigma_frac = 0.08;  ///< range noise sigma as a fraction of range
  double range_sigma_min_m = 0.05;
  double bearing_sigma_deg = 2.0;
  double sway_pitch_deg = 1.5, sway_roll_deg = 1.5;  ///< walking sway amplitude
  double head_pitch_deg = 8.0;                       ///< mean camera pitch while playing
  double head_scan_deg = 0.0;       ///< amplitude of the head's side-to-side scan (yaw), degrees; 0: straight
  double head_scan_period_s = 4.0;  ///< one full scan, left and back, seconds
};

struct SimParams {
  CameraModel camera;
  PoseParams pose;
  HorizonErrorParams horizon;
  EffectsParams effects;
  MatchParams match;
  DetectorParams detector;      ///< the framework's robot and person detector (detector.hpp)
  double ring_step_deg = 40.0;  ///< calibration frames' left borders at 0, step, 2 step, ...
};

/// Reads `path` (config/sim/sim.yml). Throws ConfigError naming the key.
SimParams loadSimParams(const std::string& path);
/// `<config_dir>/sim/sim.yml`
std::string defaultSimParamsPath(const std::string& config_dir);

/// Draws one frame's effects; `ring` selects the calibration rules (ring_blur).
Effects drawEffects(const EffectsParams& p, Rng& rng, bool ring = false);
/// Draws a random pose on the field (heading uniform over 360 degrees).
RobotPose drawPose(const SimParams& p, const FieldSpec& field, Rng& rng);

}  // namespace natlm::sim
