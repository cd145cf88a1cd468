// C++ representation <-> generated IDL type (convert.hpp).
#include "natlm/dds/convert.hpp"

#include <algorithm>
#include <memory>
#include <mutex>
#include <span>

#include "natlm/team/team_summary_codec.hpp"

namespace natlm::dds {

bool toIdl(const HeadingLikelihood& in, std::uint8_t team, idl::HeadingLikelihood& out) {
  if (in.bins() != kIdlHeadingBins || in.n_modes < 0 || in.n_modes > HeadingLikelihood::kMaxModes)
    return false;
  out.team(team);
  out.player(in.player);
  out.stamp_us(in.stamp_us);
  out.camera_yaw_deg(in.camera_yaw_deg);
  out.confidence(in.confidence);
  out.n_modes(static_cast<std::uint8_t>(in.n_modes));
  for (std::size_t i = 0; i < out.modes().size(); ++i) {
    auto& m = out.modes()[i];
    m.centre_heading_deg(in.modes[i].centre_heading_deg);
    m.mass(in.modes[i].mass);
    m.spread_deg(in.modes[i].spread_deg);
  }
  std::copy(in.p.begin(), in.p.end(), out.p().begin());
  out.horizon_offset_deg(in.horizon_offset_deg);
  return true;
}

const char* fromIdl(const idl::HeadingLikelihood& in, HeadingLikelihood& out) {
  if (in.n_modes() > HeadingLikelihood::kMaxModes) return "mode count";
  out.player = in.player();
  out.stamp_us = in.stamp_us();
  out.camera_yaw_deg = in.camera_yaw_deg();
  out.confidence = in.confidence();
  out.n_modes = in.n_modes();
  for (std::size_t i = 0; i < out.modes.size(); ++i) {
    const auto& m = in.modes()[i];
    out.modes[i] = HeadingMode{m.centre_heading_deg(), m.mass(), m.spread_deg()};
  }
  out.p.resize(kIdlHeadingBins);  // no-op after the first sample
  std::copy(in.p().begin(), in.p().end(), out.p.begin());
  out.horizon_offset_deg = in.horizon_offset_deg();
  return nullptr;
}

bool toIdl(const PoseHypotheses& in, idl::PoseHypotheses& out) {
  if (in.n < 0 || in.n > PoseHypotheses::kMax) return false;
  out.team(in.team);
  out.player(in.player);
  out.stamp_us(in.stamp_us);
  out.n_hypotheses(static_cast<std::uint8_t>(in.n));
  out.status(in.status);
  for (std::size_t i = 0; i < out.hypotheses().size(); ++i) {
    const auto& h = in.hypotheses[i];
    auto& o = out.hypotheses()[i];
    o.weight(h.weight);
    o.x_m(h.x_m);
    o.y_m(h.y_m);
    o.theta_deg(h.theta_deg);
    std::copy(h.cov.begin(), h.cov.end(), o.cov().begin());
  }
  return true;
}

const char* fromIdl(const idl::PoseHypotheses& in, PoseHypotheses& out) {
  if (in.n_hypotheses() > PoseHypotheses::kMax) return "hypothesis count";
  out.team = in.team();
  out.player = in.player();
  out.stamp_us = in.stamp_us();
  out.n = in.n_hypotheses();
  out.status = in.status();
  for (std::size_t i = 0; i < out.hypotheses.size(); ++i) {
    const auto& h = in.hypotheses()[i];
    auto& o = out.hypotheses[i];
    o.weight = h.weight();
    o.x_m = h.x_m();
    o.y_m = h.y_m();
    o.theta_deg = h.theta_deg();
    std::copy(h.cov().begin(), h.cov().end(), o.cov.begin());
  }
  return nullptr;
}

namespace {

struct SummaryAuth {
  std::mutex mutex;
  std::shared_ptr<team::TeamAuthenticator> auth;
};

SummaryAuth& summaryAuth() {
  static SummaryAuth s;
  return s;
}

std::shared_ptr<team::TeamAuthenticator> currentSummaryAuth() {
  SummaryAuth& s = summaryAuth();
  std::lock_guard<std::mutex> lock(s.mutex);
  if (!s.auth) s.auth = std::make_shared<team::TeamAuthenticator>(team::demoTeamKey(), std::uint8_t{0});
  return s.auth;
}

}  // namespace

void configureTeamSummaryAuth(const team::TeamKey& key, std::uint8_t team_no) {
  auto next = std::make_shared<team::TeamAuthenticator>(key, team_no);
  SummaryAuth& s = summaryAuth();
  std::lock_guard<std::mutex> lock(s.mutex);
  s.auth = std::move(next);
}

team::TeamAuthStats teamSummaryAuthStats() { return currentSummaryAuth()->stats(); }

bool toIdl(const TeamSummary& in, idl::TeamSummary& out) {
  static_assert(std::tuple_size_v<std::remove_reference_t<decltype(out.payload())>> ==
                    team::kTeamSummaryBytes + team::kTeamAuthBytes,
                "TeamSummary.idl payload size must equal team::kTeamSummaryBytes + team::kTeamAuthBytes");
  out.team(in.team);
  out.player(in.player);
  auto& p = out.payload();
  team::encodeTeamSummary(
      in, std::span<std::uint8_t, team::kTeamSummaryBytes>(p.data(), team::kTeamSummaryBytes));
  return currentSummaryAuth()->seal(team::TeamMessageKind::kSummary, std::span<std::uint8_t>(p),
                                    team::kTeamSummaryBytes) == p.size();
}

const char* fromIdl(const idl::TeamSummary& in, TeamSummary& out) {
  std::size_t len = 0;
  if (const char* why = currentSummaryAuth()->open(team::TeamMessageKind::kSummary,
                                                   std::span<const std::uint8_t>(in.payload()), len))
    return why;
  if (const char* why = team::decodeTeamSummary(std::span<const std::uint8_t>(in.payload().data(), len), out))
    return why;
  if (out.team != in.team() || out.player != in.player()) return "key does not match payload";
  return nullptr;
}

bool toIdl(const ColourBands& in, idl::ColourBands& out) {
  if (in.n < 0 || in.n > ColourBands::kMax) return false;
  out.team(in.team);
  out.player(in.player);
  out.stamp_us(in.stamp_us);
  out.x_m(in.x_m);
  out.y_m(in.y_m);
  out.theta_deg(in.theta_deg);
  out.n_bands(static_cast<std::uint8_t>(in.n));
  for (std::size_t i = 0; i < out.bands().size(); ++i) {
    const auto& b = in.bands[i];
    auto& o = out.bands()[i];
    o.bearing_start_deg(b.bearing_start_deg);
    o.bearing_end_deg(b.bearing_end_deg);
    o.y(b.y);
    o.u(b.u);
    o.v(b.v);
  }
  return true;
}

const char* fromIdl(const idl::ColourBands& in, ColourBands& out) {
  if (in.n_bands() > ColourBands::kMax) return "band count";
  out.team = in.team();
  out.player = in.player();
  out.stamp_us = in.stamp_us();
  out.x_m = in.x_m();
  out.y_m = in.y_m();
  out.theta_deg = in.theta_deg();
  out.n = in.n_bands();
  for (std::size_t i = 0; i < out.bands.size(); ++i) {
    const auto& b = in.bands()[i];
    out.bands[i] = ColourBand{b.bearing_start_deg(), b.bearing_end_deg(), b.y(), b.u(), b.v()};
  }
  return nullptr;
}

}  // namespace natlm::dds
