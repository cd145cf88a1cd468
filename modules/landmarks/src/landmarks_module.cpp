// The landmarks module (landmarks_module.hpp).
#include "natlm/landmarks/landmarks_module.hpp"

#include <cmath>
#include <cstdio>

#include "natlm/core/angles.hpp"
#include "natlm/core/config.hpp"
#include "natlm/horizon/params.hpp"
#include "natlm/interfaces/plugin.hpp"
#include "natlm/landmarks/bands_message.hpp"
#include "natlm/landmarks/landmark_map_io.hpp"

namespace natlm::landmarks {

LandmarksModule::LandmarksModule(const Config& c, const RobotIdentity& robot)
    : robot_(robot),
      params_(loadParams(c.path("landmarks_config"))),
      sampler_(horizon::loadSamplerParams(Config::load(c.path("horizon_config")))),
      extractor_(params_.bands, sampler_.params().max_cols),
      max_pose_sigma_m_(c.number("max_pose_sigma_m", 0.01, 10.0)),
      max_heading_sigma_deg_(c.number("max_heading_sigma_deg", 0.1, 180.0)),
      candidate_sigma_m_(c.number("candidate_sigma_m", 0.01, 5.0)),
      candidate_sigma_deg_(c.number("candidate_sigma_deg", 0.1, 90.0)),
      relocalise_every_us_(static_cast<std::int64_t>(c.number("relocalise_every_s", 0.1, 3600.0) * 1e6)) {
  if (!c.string("map").empty()) {
    for (const Landmark& l : loadLandmarkMap(c.path("map")))
      if (l.support >= params_.relocalisation.min_support) map_.push_back(l);
    std::fprintf(stderr, "landmarks: %zu map landmarks to relocalise against (%s)\n", map_.size(),
                 c.path("map").c_str());
  }
  scan_.reserve(sampler_.params().band_rows, sampler_.params().max_cols);
  bands_.reserve(static_cast<std::size_t>(params_.bands.max_bands));
  observations_.reserve(static_cast<std::size_t>(2 * params_.bands.max_bands));
}

void LandmarksModule::connect(Bus& bus) {
  bus.subscribe<CameraFrame>("natlm/camera", [this](const CameraFrame& f) {
    if (!validHeadYaw(f.head_yaw_deg) || sampler_.trySample(f, scan_) != nullptr)
      return;  // no horizon in view
    extractor_.extract(scan_, bands_);
    frame_us_ = f.stamp_us;
    head_yaw_deg_ = f.head_yaw_deg;
    fresh_ = true;
  });
  bus.subscribe<PoseHypotheses>("natlm/pose", [this](const PoseHypotheses& p) {
    if (p.player != robot_.player || p.n == 0) return;
    pose_ = p;
    have_pose_ = true;
  });
}

void LandmarksModule::tick(Bus& bus, std::int64_t now_us) {
  if (!fresh_) return;
  fresh_ = false;
  if (have_pose_) {
    const PoseHypothesis& b = pose_.hypotheses[0];  // the filter's best
    const bool sure = std::sqrt(std::max(b.cov[0], b.cov[3])) <= max_pose_sigma_m_ &&
                      std::sqrt(b.cov[5]) <= max_heading_sigma_deg_;
    if (sure) {
      const Pose2 seen_from{b.x_m, b.y_m, wrap360(static_cast<double>(b.theta_deg) + head_yaw_deg_)};
      bus.publish("natlm/bands", toMessage(robot_.player, robot_.team, frame_us_, seen_from, bands_));
    }
  }
  if (!map_.empty() && have_pose_ && now_us - last_reloc_us_ >= relocalise_every_us_) relocalise(bus, now_us);
}

void LandmarksModule::relocalise(Bus& bus, std::int64_t now_us) {
  last_reloc_us_ = now_us;
  ++relocalisations_;
  observationsFromBands(bands_, params_.use_edges, observations_);
  if (observations_.size() < static_cast<std::size_t>(params_.relocalisation.min_inliers)) return;
  // Heading hypotheses: the optical axis of the filter's best hypotheses and of their mirrored twins
  // (the field's symmetry is what the bands may tell apart).
  std::vector<HeadingHypothesis> headings;
  for (int i = 0; i < std::min(pose_.n, 2); ++i) {
    const double axis =
        wrap360(static_cast<double>(pose_.hypotheses[static_cast<std::size_t>(i)].theta_deg) + head_yaw_deg_);
    headings.push_back({axis, 1.0});
    headings.push_back({wrap360(axis + 180.0), 1.0});
  }
  const RelocResult r = relocaliseWithHeading(observations_, map_, headings, params_.relocalisation);
  if (!r.dominant || r.clusters.empty()) return;
  PoseHypotheses out;
  out.stamp_us = frame_us_;
  out.team = robot_.team;
  out.player = robot_.player;
  const double s2 = candidate_sigma_m_ * candidate_sigma_m_, t2 = candidate_sigma_deg_ * candidate_sigma_deg_;
  const PoseCandidate& best = r.clusters.front();
  out.n = 1;
  out.hypotheses[0] = {
      1.0f,
      static_cast<float>(best.x_m),
      static_cast<float>(best.y_m),
      static_cast<float>(wrap360(best.heading_deg - head_yaw_deg_)),  // the body's heading
      {static_cast<float>(s2), 0.0f, 0.0f, static_cast<float>(s2), 0.0f, static_cast<float>(t2)}};
  if (out.hypotheses[0].theta_deg >= 360.0f) out.hypotheses[0].theta_deg = 0.0f;
  bus.publish("natlm/pose_candidates", out);
  ++candidates_;
}

}  // namespace natlm::landmarks

NATLM_REGISTER_MODULE(natlm::landmarks::LandmarksModule, natlm::landmarks::kLandmarksModule);
