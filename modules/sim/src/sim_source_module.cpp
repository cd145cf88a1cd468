// The sim_source module (sim_source_module.hpp).
#include "natlm/sim/sim_source_module.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "natlm/core/config.hpp"
#include "natlm/dataset/occluder_boxes.hpp"
#include "natlm/horizon/frame_from_mat.hpp"
#include "natlm/horizon/params.hpp"
#include "natlm/interfaces/plugin.hpp"
#include "natlm/sim/camera_model.hpp"
#include "natlm/sim/dataset_writer.hpp"
#include "natlm/sim/detector.hpp"

namespace natlm::sim {
namespace {

double bandHalfPx(const Config& c) {
  const horizon::SamplerParams s = horizon::loadSamplerParams(Config::load(c.path("horizon_config")));
  return 0.5 * (s.band_rows - 1) * s.row_spacing_px + c.number("band_margin_px", 0.0, 100.0);
}

}  // namespace

SimSourceModule::SimSourceModule(const Config& c, const RobotIdentity& robot)
    : params_(loadSimParams(c.path("sim_config"))),
      world_(loadWorld(c.path("world"))),
      player_(robot.player),
      band_half_px_(bandHalfPx(c)),
      camera_every_n_(c.integer("camera_every_n", 1, 30)),
      occluders_on_(c.boolean("occluders")),
      pickup_signal_(c.boolean("pickup_signal")),
      renderer_(world_, params_.camera, 8),
      truth_(world_),
      rng_(0),
      detector_rng_(0) {
  const int robots = c.integer("robots", 1, 7);
  if (robot.player > robots)
    throw ConfigError(c.origin() + ": player " + std::to_string(robot.player) +
                      " is not one of the match's " + std::to_string(robots) + " robots");
  const auto seed = static_cast<std::uint64_t>(c.integer("seed", 0, 2147483647));
  // The camera's noise: per robot, as the demo's robots always drew it.
  rng_ = Rng(seed * 1000003ULL + robot.player);
  detector_rng_ = Rng(subSeed(seed * 1000003ULL + robot.player, 7));
  const MatchResult m = simulateMatch(world_, params_, robots, c.number("seconds", 1.0, 3600.0), seed);
  const std::size_t steps = m.rows.size() / static_cast<std::size_t>(robots);
  std::vector<const FeatureObservation*> mine;
  for (const auto& o : m.observations)
    if (o.robot == robot.player) mine.push_back(&o);
  std::stable_sort(mine.begin(), mine.end(), [](auto* a, auto* b) { return a->t_s < b->t_s; });
  const auto jersey = Colour::rgb(40, 80, 200), shell = Colour::rgb(215, 215, 215);
  std::size_t next_obs = 0;
  for (std::size_t k = 0; k < steps; ++k) {
    const SequenceRecord& r = m.rows[k * static_cast<std::size_t>(robots) + robot.player - 1u];
    if (r.robot != robot.player) throw std::logic_error("sim_source: match rows are not in robot order");
    rows_.push_back(r);
    FieldFeatures& f = features_.emplace_back();
    f.player = robot.player;
    while (next_obs < mine.size() && mine[next_obs]->t_s <= r.t_s + 1e-6) {
      const FeatureObservation& o = *mine[next_obs++];
      if (const auto kind = parseFieldFeatureKind(o.kind); kind && f.n < FieldFeatures::kMax)
        f.features[static_cast<std::size_t>(f.n++)] = {*kind, o.range_m, o.bearing_deg, o.range_sigma_m,
                                                       o.bearing_sigma_deg};
    }
    auto& others = teammates_.emplace_back();
    if (occluders_on_)
      for (int j = 1; j <= robots; ++j)
        if (j != robot.player) {
          const auto& q = m.rows[k * static_cast<std::size_t>(robots) + static_cast<std::size_t>(j - 1)];
          others.push_back({Occluder::Kind::kRobot, q.x_m, q.y_m, shell, jersey});
        }
  }
  // A robot that rejoins mid-match starts at the match's time, not at kick-off.
  const double start_s = c.numberOr("start_s", 0.0, 0.0, 3600.0);
  while (next_ < rows_.size() && rows_[next_].t_s < start_s - 1e-6) ++next_;
}

void SimSourceModule::tick(Bus& bus, std::int64_t now_us) {
  if (next_ >= rows_.size()) return;  // the match is over
  const std::size_t k = next_++;
  const SequenceRecord& r = rows_[k];
  if (r.kidnapped && pickup_signal_)
    bus.publish("natlm/game_event", GameEvent{now_us, player_, GameEvent::kPickedUp});
  bus.publish("natlm/odometry", Odometry{r.odom_dx_m, r.odom_dy_m, r.odom_dtheta_deg, now_us, player_});
  FieldFeatures& f = features_[k];
  f.stamp_us = now_us;
  bus.publish("natlm/features", f);
  if (k % static_cast<std::size_t>(camera_every_n_) == 0) publishFrame(bus, now_us, k);
}

void SimSourceModule::publishFrame(Bus& bus, std::int64_t now_us, std::size_t row) {
  const SequenceRecord& r = rows_[row];
  const RobotPose pose = withHeight(r.camera, params_.camera);
  const std::vector<Occluder>& others = teammates_[row];
  renderer_.setOccluders(others);
  const HorizonLine line = kinematicHorizon(params_.camera, pose, params_.horizon.pitch_sigma_deg,
                                            params_.horizon.roll_sigma_deg, rng_);
  // The sampler reads band_half_px either side of the kinematic line, perpendicular to it: the rows
  // between the line's ends widened by that much (plus one for bilinear interpolation) suffice.
  const double lo = std::min(line.v0, line.v1) - band_half_px_ - 1.0;
  const double hi = std::max(line.v0, line.v1) + band_half_px_ + 1.0;
  const int height = params_.camera.intr.height;
  const int v_min = std::clamp(static_cast<int>(std::floor(lo)), 0, height - 1);
  const int v_max = std::clamp(static_cast<int>(std::ceil(hi)), 0, height - 1);
  const Effects fx = drawEffects(params_.effects, rng_);
  const cv::Mat& img = renderer_.renderRows(pose, v_min, v_max, fx, rng_);
  CameraFrame frame = horizon::frameFromMat(img, line, params_.camera.intr, now_us);
  frame.head_yaw_deg = static_cast<float>(r.head_yaw_deg);  // (kinematics: the head's joint angle)
  frame.player = player_;
  if (params_.detector.enabled)
    dataset::setOccluders(
        detectOccluders(params_.camera, pose, others, truth_, params_.detector, detector_rng_), frame);
  bus.publish("natlm/camera", frame);
}

}  // namespace natlm::sim

NATLM_REGISTER_MODULE(natlm::sim::SimSourceModule, natlm::sim::kSimSourceModule);
