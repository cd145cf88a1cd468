#include "natlm/demo/filter_module.hpp"

#include <algorithm>

namespace natlm::demo {

const ModuleInfo& FilterModule::info() const {
  static constexpr ModuleInfo kInfo{"filter", "0.1.0", "", "", {}, {}, {}};
  return kInfo;
}

void toBusPose(const mhkf::PoseHypotheses& in, PoseHypotheses& out) {
  out.stamp_us = in.stamp_us;
  out.player = in.player;
  out.n = std::min<int>(in.count, PoseHypotheses::kMax);
  for (int i = 0; i < out.n; ++i) {
    const auto& s = in.h[static_cast<std::size_t>(i)];
    auto& d = out.hypotheses[static_cast<std::size_t>(i)];
    d.weight = s.weight;
    d.x_m = s.x_m;
    d.y_m = s.y_m;
    d.theta_deg = s.theta_deg;
    d.cov = s.cov;  // same layout and units (m^2, m*deg, deg^2)
  }
}

FilterModule::FilterModule(const mhkf::MhkfParams& params, std::uint8_t player, int heading_bins, bool pickup_signal)
    : module_(params, player), player_(player), pickup_signal_(pickup_signal) {
  heading_.p.assign(static_cast<std::size_t>(heading_bins), 1.0f / static_cast<float>(heading_bins));
  out_.player = player;
}

void FilterModule::connect(Bus& bus) {
  bus.subscribe<HeadingLikelihood>("natlm/heading", [this](const HeadingLikelihood& h) {
    // On a shared domain other robots' likelihoods would arrive too: a filter takes only its own.
    if (h.player != player_ || h.p.size() != heading_.p.size()) {
      ++foreign_headings_;
      return;
    }
    // Every field (the camera's yaw too); the same size: the bins' storage is reused, no allocation.
    heading_ = h;
    heading_fresh_ = true;
  });
}

void FilterModule::setInputs(const mhkf::Odometry& odom, std::span<const mhkf::FieldFeature> features, bool picked_up) {
  odom_ = odom;
  features_ = features;
  picked_up_ = picked_up;
}

void FilterModule::tick(Bus& bus, std::int64_t now_us) {
  if (picked_up_ && pickup_signal_) module_.onPickedUp();
  module_.onOdometry(odom_, now_us);
  if (heading_fresh_) {
    module_.onHeading(heading_);
    heading_fresh_ = false;
    ++heading_updates_;
  }
  if (!features_.empty()) module_.onFeatures(features_);
  features_ = {};
  picked_up_ = false;
  toBusPose(module_.tick(), out_);
  if (out_.n > 0) bus.publish("natlm/pose", out_);
}

}  // namespace natlm::demo
