// C++ representation <-> generated IDL type (convert.hpp).
#include "natlm/dds/convert.hpp"

#include <algorithm>
#include <cstring>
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

namespace {
int bytesPerPixel(PixelFormat f) { return f == PixelFormat::kYuyv ? 2 : 3; }
}  // namespace

bool toIdl(const CameraFrame& in, std::uint8_t team, idl::CameraFrame& out) {
  const ImageView& im = in.image;
  if (im.data == nullptr || im.width <= 0 || im.height <= 0 || im.width > kIdlFrameMaxWidth ||
      im.height > kIdlFrameMaxHeight || (im.format == PixelFormat::kYuyv && im.width % 2 != 0))
    return false;
  const std::size_t row =
      static_cast<std::size_t>(im.width) * static_cast<std::size_t>(bytesPerPixel(im.format));
  const std::size_t bytes = row * static_cast<std::size_t>(im.height);
  if (bytes > kIdlFrameMaxPixelBytes || im.stride < row) return false;
  const CameraIntrinsics& k = in.intrinsics;
  if (k.width < 0 || k.width > 65535 || k.height < 0 || k.height > 65535) return false;
  if (in.n_occluders < 0 || in.n_occluders > CameraFrame::kMaxOccluders) return false;
  out.team(team);
  out.player(in.player);
  out.stamp_us(in.stamp_us);
  out.format(im.format == PixelFormat::kYuyv ? 1 : 0);
  out.width(static_cast<std::uint16_t>(im.width));
  out.height(static_cast<std::uint16_t>(im.height));
  auto& ko = out.intrinsics();
  ko.width(static_cast<std::uint16_t>(k.width));
  ko.height(static_cast<std::uint16_t>(k.height));
  ko.fx(k.fx);
  ko.fy(k.fy);
  ko.cx(k.cx);
  ko.cy(k.cy);
  ko.height_m(k.height_m);
  out.horizon().u0(in.horizon.u0);
  out.horizon().v0(in.horizon.v0);
  out.horizon().u1(in.horizon.u1);
  out.horizon().v1(in.horizon.v1);
  out.head_yaw_deg(in.head_yaw_deg);
  out.n_occluders(static_cast<std::uint8_t>(in.n_occluders));
  for (std::size_t i = 0; i < out.occluders().size(); ++i) {
    const ImageBox& b = in.occluders[i];
    auto& o = out.occluders()[i];
    o.u0(b.u0);
    o.v0(b.v0);
    o.u1(b.u1);
    o.v1(b.v1);
  }
  auto& px = out.pixels();
  px.resize(bytes);  // (no allocation once the first frame of this size was sent)
  for (int v = 0; v < im.height; ++v)
    std::memcpy(px.data() + static_cast<std::size_t>(v) * row,
                im.data + static_cast<std::size_t>(v) * im.stride, row);
  return true;
}

const char* fromIdl(const idl::CameraFrame& in, CameraFrame& out) {
  if (in.format() > 1) return "unknown pixel format";
  const PixelFormat format = in.format() == 1 ? PixelFormat::kYuyv : PixelFormat::kBgr8;
  if (in.width() == 0 || in.height() == 0 || in.width() > kIdlFrameMaxWidth ||
      in.height() > kIdlFrameMaxHeight)
    return "image size out of range";
  if (format == PixelFormat::kYuyv && in.width() % 2 != 0) return "YUYV image of odd width";
  const std::size_t row =
      static_cast<std::size_t>(in.width()) * static_cast<std::size_t>(bytesPerPixel(format));
  if (in.pixels().size() != row * in.height()) return "pixel bytes do not match the image size";
  if (in.n_occluders() > CameraFrame::kMaxOccluders) return "occluder count out of range";
  out.stamp_us = in.stamp_us();
  out.player = in.player();
  out.image = ImageView{in.pixels().data(), in.width(), in.height(), row, format};
  const auto& k = in.intrinsics();
  out.intrinsics = CameraIntrinsics{k.width(), k.height(), k.fx(), k.fy(), k.cx(), k.cy(), k.height_m()};
  out.horizon = HorizonLine{in.horizon().u0(), in.horizon().v0(), in.horizon().u1(), in.horizon().v1()};
  out.head_yaw_deg = in.head_yaw_deg();
  out.n_occluders = in.n_occluders();
  for (std::size_t i = 0; i < out.occluders.size(); ++i) {
    const auto& b = in.occluders()[i];
    out.occluders[i] = ImageBox{b.u0(), b.v0(), b.u1(), b.v1()};
  }
  return nullptr;
}

bool toIdl(const Odometry& in, std::uint8_t team, idl::Odometry& out) {
  out.team(team);
  out.player(in.player);
  out.stamp_us(in.stamp_us);
  out.dx_m(in.dx_m);
  out.dy_m(in.dy_m);
  out.dtheta_deg(in.dtheta_deg);
  return true;
}

const char* fromIdl(const idl::Odometry& in, Odometry& out) {
  out = Odometry{in.dx_m(), in.dy_m(), in.dtheta_deg(), in.stamp_us(), in.player()};
  return nullptr;
}

bool toIdl(const FieldFeatures& in, std::uint8_t team, idl::FieldFeatures& out) {
  if (in.n < 0 || in.n > FieldFeatures::kMax) return false;
  out.team(team);
  out.player(in.player);
  out.stamp_us(in.stamp_us);
  out.n_features(static_cast<std::uint8_t>(in.n));
  for (std::size_t i = 0; i < out.features().size(); ++i) {
    const FieldFeature& f = in.features[i];
    auto& o = out.features()[i];
    o.kind(static_cast<std::uint8_t>(f.kind));
    o.range_m(f.range_m);
    o.bearing_deg(f.bearing_deg);
    o.range_sigma_m(f.range_sigma_m);
    o.bearing_sigma_deg(f.bearing_sigma_deg);
  }
  return true;
}

const char* fromIdl(const idl::FieldFeatures& in, FieldFeatures& out) {
  if (in.n_features() > FieldFeatures::kMax) return "feature count";
  out.stamp_us = in.stamp_us();
  out.player = in.player();
  out.n = in.n_features();
  for (std::size_t i = 0; i < out.features.size(); ++i) {
    const auto& f = in.features()[i];
    if (i < static_cast<std::size_t>(out.n) && f.kind() >= kFieldFeatureKinds) return "feature kind";
    out.features[i] =
        FieldFeature{static_cast<FieldFeatureKind>(f.kind() < kFieldFeatureKinds ? f.kind() : 0), f.range_m(),
                     f.bearing_deg(), f.range_sigma_m(), f.bearing_sigma_deg()};
  }
  return nullptr;
}

bool toIdl(const GameEvent& in, std::uint8_t team, idl::GameEvent& out) {
  out.team(team);
  out.player(in.player);
  out.stamp_us(in.stamp_us);
  out.kind(static_cast<std::uint8_t>(in.kind));
  return true;
}

const char* fromIdl(const idl::GameEvent& in, GameEvent& out) {
  if (in.kind() != GameEvent::kPickedUp) return "unknown game event";
  out.stamp_us = in.stamp_us();
  out.player = in.player();
  out.kind = GameEvent::kPickedUp;
  return nullptr;
}

}  // namespace natlm::dds
