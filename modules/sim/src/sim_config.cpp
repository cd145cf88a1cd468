#include "natlm/sim/sim_config.hpp"

#include <filesystem>

#include "natlm/core/config.hpp"

namespace natlm::sim {

SimParams loadSimParams(const std::string& path) {
  const Config cfg = Config::load(path);
  SimParams p;
  const Config c = cfg.section("camera");
  p.camera = CameraModel::fromFov(c.integer("width", 32, 4096), c.integer("height", 24, 4096),
                                  c.number("hfov_deg", 10.0, 150.0), c.number("height_m", 0.1, 3.0));
  const Config po = cfg.section("pose");
  p.pose.pitch_min_deg = po.number("pitch_min_deg", -45.0, 45.0);
  p.pose.pitch_max_deg = po.number("pitch_max_deg", p.pose.pitch_min_deg, 45.0);
  p.pose.roll_sigma_deg = po.number("roll_sigma_deg", 0.0, 20.0);
  p.pose.roll_max_deg = po.number("roll_max_deg", 0.0, 30.0);
  p.pose.height_sigma_m = po.number("height_sigma_m", 0.0, 0.2);
  p.pose.field_margin_m = po.number("field_margin_m", -2.0, 2.0);
  const Config h = cfg.section("horizon_error");
  p.horizon.pitch_sigma_deg = h.number("pitch_sigma_deg", 0.0, 10.0);
  p.horizon.roll_sigma_deg = h.number("roll_sigma_deg", 0.0, 10.0);
  // (optional: files without them have no fixed error)
  p.horizon.pitch_offset_deg = h.numberOr("pitch_offset_deg", 0.0, -10.0, 10.0);
  p.horizon.roll_offset_deg = h.numberOr("roll_offset_deg", 0.0, -10.0, 10.0);
  p.horizon.offset_random_sign = h.has("offset_random_sign") && h.boolean("offset_random_sign");
  p.horizon.on_ring_frames = h.has("on_ring_frames") && h.boolean("on_ring_frames");
  const Config e = cfg.section("effects");
  EffectsParams& ef = p.effects;
  ef.gain_min = e.number("gain_min", 0.1, 3.0);
  ef.gain_max = e.number("gain_max", ef.gain_min, 3.0);
  ef.white_balance_sigma = e.number("white_balance_sigma", 0.0, 0.5);
  ef.vignetting_min = e.number("vignetting_min", 0.0, 0.99);
  ef.vignetting_max = e.number("vignetting_max", ef.vignetting_min, 0.99);
  ef.noise_sigma_min = e.number("noise_sigma_min", 0.0, 64.0);
  ef.noise_sigma_max = e.number("noise_sigma_max", ef.noise_sigma_min, 64.0);
  ef.blur_probability = e.number("blur_probability", 0.0, 1.0);
  ef.blur_max_px = e.integer("blur_max_px", 0, 200);
  ef.chroma_422 = e.boolean("chroma_422");
  ef.ring_blur = e.boolean("ring_blur");
  ef.ring_occluders = e.boolean("ring_occluders");
  // (optional: files written before them keep a pinhole camera, no bob and no drift)
  ef.distortion_k1 = e.numberOr("distortion_k1", 0.0, -0.5, 0.5);
  ef.lens_blur_sigma_px = e.numberOr("lens_blur_sigma_px", 0.0, 0.0, 10.0);
  ef.blur_vertical_probability = e.numberOr("blur_vertical_probability", 0.0, 0.0, 1.0);
  ef.blur_vertical_max_px = static_cast<int>(e.numberOr("blur_vertical_max_px", 0.0, 0.0, 50.0));
  ef.drift_gain = e.numberOr("drift_gain", 1.0, 0.2, 3.0);
  ef.drift_white_balance = e.numberOr("drift_white_balance", 0.0, -0.5, 0.5);
  const Config m = cfg.section("match");
  MatchParams& mp = p.match;
  mp.rate_hz = m.number("rate_hz", 1.0, 120.0);
  mp.walk_speed_max_mps = m.number("walk_speed_max_mps", 0.01, 2.0);
  mp.turn_rate_max_dps = m.number("turn_rate_max_dps", 1.0, 360.0);
  mp.kidnap_rate_per_min = m.number("kidnap_rate_per_min", 0.0, 60.0);
  mp.odom_scale_sigma = m.number("odom_scale_sigma", 0.0, 0.5);
  mp.odom_drift_deg_per_m = m.number("odom_drift_deg_per_m", 0.0, 90.0);
  mp.odom_trans_noise = m.number("odom_trans_noise", 0.0, 1.0);
  mp.odom_rot_noise = m.number("odom_rot_noise", 0.0, 1.0);
  mp.odom_rot_per_m_deg = m.number("odom_rot_per_m_deg", 0.0, 90.0);
  mp.slip_rate_per_min = m.number("slip_rate_per_min", 0.0, 60.0);
  mp.slip_size_m = m.number("slip_size_m", 0.0, 2.0);
  mp.slip_turn_deg = m.number("slip_turn_deg", 0.0, 180.0);
  mp.detect_probability = m.number("detect_probability", 0.0, 1.0);
  mp.false_positive_rate = m.number("false_positive_rate", 0.0, 10.0);
  mp.feature_range_max_m = m.number("feature_range_max_m", 0.5, 20.0);
  mp.post_range_max_m = m.number("post_range_max_m", 0.5, 20.0);
  mp.range_sigma_frac = m.number("range_sigma_frac", 0.0, 1.0);
  mp.range_sigma_min_m = m.number("range_sigma_min_m", 0.0, 2.0);
  mp.bearing_sigma_deg = m.number("bearing_sigma_deg", 0.0, 30.0);
  mp.sway_pitch_deg = m.number("sway_pitch_deg", 0.0, 20.0);
  mp.sway_roll_deg = m.number("sway_roll_deg", 0.0, 20.0);
  mp.head_pitch_deg = m.number("head_pitch_deg", -30.0, 45.0);
  // (optional: sim.yml files written before them keep a straight head)
  mp.head_scan_deg = m.numberOr("head_scan_deg", 0.0, 0.0, 119.5);
  mp.head_scan_period_s = m.numberOr("head_scan_period_s", 4.0, 0.5, 60.0);
  p.ring_step_deg = cfg.section("ring").number("step_deg", 1.0, 180.0);
  if (cfg.has("detector")) {  // (optional: sim.yml files written before it keep working)
    const Config d = cfg.section("detector");
    p.detector.enabled = d.boolean("enabled");
    p.detector.probability = d.number("probability", 0.0, 1.0);
    p.detector.box_sigma_px = d.number("box_sigma_px", 0.0, 100.0);
    p.detector.range_max_m = d.number("range_max_m", 0.0, 100.0);
    p.detector.false_rate = d.numberOr("false_rate", 0.0, 0.0, 10.0);
  }
  cfg.rejectUnknownKeys();
  return p;
}

std::string defaultSimParamsPath(const std::string& config_dir) {
  return (std::filesystem::path(config_dir) / "sim" / "sim.yml").string();
}

Effects drawEffects(const EffectsParams& p, Rng& rng, bool ring) {
  Effects e;
  e.gain = rng.uniform(p.gain_min, p.gain_max);
  e.wb_b = 1.0 + rng.truncatedNormal(p.white_balance_sigma, 3 * p.white_balance_sigma);
  e.wb_g = 1.0 + rng.truncatedNormal(p.white_balance_sigma / 2, 1.5 * p.white_balance_sigma);
  e.wb_r = 1.0 + rng.truncatedNormal(p.white_balance_sigma, 3 * p.white_balance_sigma);
  e.vignetting = rng.uniform(p.vignetting_min, p.vignetting_max);
  e.noise_sigma = rng.uniform(p.noise_sigma_min, p.noise_sigma_max);
  const bool blur = rng.chance(p.blur_probability) && (!ring || p.ring_blur);
  e.blur_px = blur && p.blur_max_px >= 2 ? rng.integer(2, p.blur_max_px) : 0;
  e.chroma_422 = p.chroma_422;
  e.lens_blur_sigma_px = p.lens_blur_sigma_px;
  // (drawn only when asked for: files without them give the same frames as before)
  if (p.blur_vertical_probability > 0.0 && p.blur_vertical_max_px >= 2 && (!ring || p.ring_blur) &&
      rng.chance(p.blur_vertical_probability))
    e.blur_v_px = rng.integer(2, p.blur_vertical_max_px);
  if (!ring) {
    e.gain *= p.drift_gain;
    e.wb_r *= 1.0 + p.drift_white_balance;
    e.wb_b *= 1.0 - p.drift_white_balance;
  }
  return e;
}

RobotPose drawPose(const SimParams& p, const FieldSpec& field, Rng& rng) {
  RobotPose pose;
  const double hx = field.length_m / 2 + p.pose.field_margin_m,
               hy = field.width_m / 2 + p.pose.field_margin_m;
  pose.x_m = rng.uniform(-hx, hx);
  pose.y_m = rng.uniform(-hy, hy);
  pose.heading_deg = rng.uniform(0.0, 360.0);
  pose.pitch_deg = rng.uniform(p.pose.pitch_min_deg, p.pose.pitch_max_deg);
  pose.roll_deg = rng.truncatedNormal(p.pose.roll_sigma_deg, p.pose.roll_max_deg);
  pose.height_m =
      p.camera.intr.height_m + rng.truncatedNormal(p.pose.height_sigma_m, 3 * p.pose.height_sigma_m);
  return pose;
}

}  // namespace natlm::sim
