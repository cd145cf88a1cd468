// The mhkf module (mhkf_module.hpp).
#include "natlm/mhkf/mhkf_module.hpp"

#include <array>
#include <cmath>
#include <cstdio>

#include "natlm/core/angles.hpp"
#include "natlm/core/config.hpp"
#include "natlm/interfaces/plugin.hpp"
#include "natlm/mhkf/pose_output.hpp"
#include "natlm/ring/ring.hpp"

namespace natlm::mhkf {
namespace {

MhkfParams paramsFrom(const Config& c) {
  MhkfParams p = loadParams(Config::load(c.path("filter_config")));
  p.use_heading = c.boolean("use_heading");
  if (!c.string("ring").empty()) {  // a ring that knows distances drives the centre-heading model
    const ring::Ring r = ring::loadRing(c.path("ring"));
    std::fprintf(stderr, "mhkf: %s\n", applyRingDistances(p, r.distance_m).c_str());
  }
  return p;
}

}  // namespace

MhkfModule::MhkfModule(const Config& c, const RobotIdentity& robot)
    : filter_(paramsFrom(c)), robot_(robot), pickup_signal_(c.boolean("pickup_signal")) {
  heading_.p.reserve(3600);  // (HeadingLikelihood's largest bin count: copies never allocate)
  out_.team = robot.team;
  out_.player = robot.player;
}

void MhkfModule::connect(Bus& bus) {
  bus.subscribe<HeadingLikelihood>("natlm/heading", [this](const HeadingLikelihood& h) {
    // On a shared domain other robots' likelihoods arrive too: the filter takes only its own.
    if (h.player != robot_.player || h.p.size() > heading_.p.capacity()) {
      ++foreign_headings_;
      return;
    }
    heading_ = h;  // every field, the camera's yaw too
    have_heading_ = true;
  });
  bus.subscribe<Odometry>("natlm/odometry", [this](const Odometry& o) {
    if (have_odom_) {  // two samples in one tick: compose them (the second in the first's end frame)
      const double t = odom_.dtheta_deg * kRadPerDeg;
      odom_.dx_m += std::cos(t) * o.dx_m - std::sin(t) * o.dy_m;
      odom_.dy_m += std::sin(t) * o.dx_m + std::cos(t) * o.dy_m;
      odom_.dtheta_deg += o.dtheta_deg;
      odom_.stamp_us = o.stamp_us;
    } else {
      odom_ = o;
    }
    have_odom_ = true;
  });
  bus.subscribe<FieldFeatures>("natlm/features", [this](const FieldFeatures& f) {
    features_ = f;
    have_features_ = true;
  });
  bus.subscribe<GameEvent>("natlm/game_event", [this](const GameEvent& e) {
    if (e.kind == GameEvent::kPickedUp) picked_up_ = true;
  });
  bus.subscribe<PoseHypotheses>("natlm/pose_candidates", [this](const PoseHypotheses& p) {
    candidates_ = p;
    have_candidates_ = true;
  });
}

void MhkfModule::tick(Bus& bus, std::int64_t now_us) {
  if (picked_up_ && pickup_signal_) {
    filter_.kidnapped();
    status_ |= kReseeded;
  }
  picked_up_ = false;
  if (have_odom_)
    status_ |= filter_.predict(odom_, odom_.stamp_us > 0 ? odom_.stamp_us : now_us).flags;
  else
    status_ |= filter_.predictNoOdometry(now_us).flags;
  have_odom_ = false;
  if (have_heading_) status_ |= filter_.updateHeading(heading_).flags;
  have_heading_ = false;
  if (have_features_ && features_.n > 0)
    status_ |=
        filter_.updateFeatures({features_.features.data(), static_cast<std::size_t>(features_.n)}).flags;
  have_features_ = false;
  if (have_candidates_) {
    std::array<PoseCandidate, PoseHypotheses::kMax> c{};
    const int n = toPoseCandidates(candidates_, c);
    status_ |= filter_.updatePoseCandidates({c.data(), static_cast<std::size_t>(n)}).flags;
  }
  have_candidates_ = false;
  toPoseHypotheses(filter_, out_);
  out_.status = status_;
  status_ = 0;
  if (out_.n > 0) bus.publish("natlm/pose", out_);
}

}  // namespace natlm::mhkf

NATLM_REGISTER_MODULE(natlm::mhkf::MhkfModule, natlm::mhkf::kMhkfModule);
