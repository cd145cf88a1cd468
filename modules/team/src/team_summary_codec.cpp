// Team summary codec (team_summary_codec.hpp has the layout).
#include "natlm/team/team_summary_codec.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace natlm::team {
namespace {

constexpr std::size_t kModeOffset = 29;
constexpr std::size_t kModeBytes = 5;
constexpr std::size_t kYawOffset = 44;
constexpr std::size_t kCrcOffset = 46;

template <class I>
I quantise(double value, double scale) {
  const double lo = static_cast<double>(std::numeric_limits<I>::min());
  const double hi = static_cast<double>(std::numeric_limits<I>::max());
  const double q = std::isfinite(value) ? std::round(value * scale) : 0.0;
  return static_cast<I>(std::clamp(q, lo, hi));
}

void put16(std::uint8_t* p, std::uint16_t v) {
  p[0] = static_cast<std::uint8_t>(v & 0xFFu);
  p[1] = static_cast<std::uint8_t>(v >> 8);
}
std::uint16_t get16(const std::uint8_t* p) { return static_cast<std::uint16_t>(p[0] | (p[1] << 8)); }

// Angles wrap to [0, 36000) hundredths of a degree.
std::uint16_t quantiseAngle(double deg) {
  if (!std::isfinite(deg)) return 0;
  double w = std::fmod(deg, 360.0);
  if (w < 0.0) w += 360.0;
  const auto q = static_cast<long>(std::lround(w * 100.0)) % 36000;
  return static_cast<std::uint16_t>(q);
}

}  // namespace

std::uint16_t crc16(std::span<const std::uint8_t> bytes) {
  std::uint16_t crc = 0xFFFF;
  for (const std::uint8_t b : bytes) {
    crc = static_cast<std::uint16_t>(crc ^ (b << 8));
    for (int i = 0; i < 8; ++i)
      crc = (crc & 0x8000u) != 0 ? static_cast<std::uint16_t>((crc << 1) ^ 0x1021u) : static_cast<std::uint16_t>(crc << 1);
  }
  return crc;
}

void encodeTeamSummary(const TeamSummary& s, std::span<std::uint8_t, kTeamSummaryBytes> out) {
  std::uint8_t* p = out.data();
  std::fill(out.begin(), out.end(), std::uint8_t{0});
  p[0] = kTeamSummaryVersion;
  p[1] = s.team;
  p[2] = s.player;
  p[3] = s.flags;
  const auto stamp = static_cast<std::uint64_t>(s.stamp_us);
  for (int i = 0; i < 8; ++i) p[4 + i] = static_cast<std::uint8_t>((stamp >> (8 * i)) & 0xFFu);
  put16(p + 12, s.sequence);
  put16(p + 14, static_cast<std::uint16_t>(quantise<std::int16_t>(s.x_m, 100.0)));
  put16(p + 16, static_cast<std::uint16_t>(quantise<std::int16_t>(s.y_m, 100.0)));
  put16(p + 18, quantiseAngle(s.theta_deg));
  put16(p + 20, quantise<std::uint16_t>(s.std_x_m, 1000.0));
  put16(p + 22, quantise<std::uint16_t>(s.std_y_m, 1000.0));
  p[24] = static_cast<std::uint8_t>(quantise<std::int8_t>(s.corr_xy, 127.0));
  put16(p + 25, quantise<std::uint16_t>(s.std_theta_deg, 100.0));
  p[27] = quantise<std::uint8_t>(s.heading_confidence, 255.0);
  const int n = std::clamp(s.n_modes, 0, TeamSummary::kMaxModes);
  p[28] = static_cast<std::uint8_t>(n);
  for (int i = 0; i < n; ++i) {
    const auto& m = s.modes[static_cast<std::size_t>(i)];
    std::uint8_t* q = p + kModeOffset + kModeBytes * static_cast<std::size_t>(i);
    put16(q, quantiseAngle(m.mean_deg));
    put16(q + 2, quantise<std::uint16_t>(m.kappa, 10.0));
    // Floor, not round: the decoded weights must not sum above 1 (verify() checks that). The 1e-3
    // keeps q/255 -> float -> q exact, so decode-encode is the identity (the fuzz target checks it).
    q[4] = static_cast<std::uint8_t>(std::clamp(std::isfinite(m.weight) ? std::floor(m.weight * 255.0f + 1e-3f) : 0.0f, 0.0f, 255.0f));
  }
  put16(p + kYawOffset, static_cast<std::uint16_t>(
                            quantise<std::int16_t>(std::clamp(s.camera_yaw_deg, -180.0f, 180.0f), 100.0)));
  put16(p + kCrcOffset, crc16(std::span<const std::uint8_t>(p, kCrcOffset)));
}

TeamSummaryPayload encodeTeamSummary(const TeamSummary& s) {
  TeamSummaryPayload out{};
  encodeTeamSummary(s, std::span<std::uint8_t, kTeamSummaryBytes>(out));
  return out;
}

const char* decodeTeamSummary(std::span<const std::uint8_t> in, TeamSummary& out) {
  if (in.size() != kTeamSummaryBytes) return "payload size";
  const std::uint8_t* p = in.data();
  if (get16(p + kCrcOffset) != crc16(in.first(kCrcOffset))) return "checksum";
  if (p[0] != kTeamSummaryVersion) return "version";
  const auto yaw = static_cast<std::int16_t>(get16(p + kYawOffset));
  if (yaw < -18000 || yaw > 18000) return "camera yaw out of range";
  out.camera_yaw_deg = static_cast<float>(yaw) / 100.0f;
  out.team = p[1];
  out.player = p[2];
  out.flags = p[3];
  std::uint64_t stamp = 0;
  for (int i = 0; i < 8; ++i) stamp |= static_cast<std::uint64_t>(p[4 + i]) << (8 * i);
  out.stamp_us = static_cast<std::int64_t>(stamp);
  out.sequence = get16(p + 12);
  out.x_m = static_cast<float>(static_cast<std::int16_t>(get16(p + 14))) / 100.0f;
  out.y_m = static_cast<float>(static_cast<std::int16_t>(get16(p + 16))) / 100.0f;
  const std::uint16_t theta = get16(p + 18);
  if (theta >= 36000) return "theta out of range";
  out.theta_deg = static_cast<float>(theta) / 100.0f;
  out.std_x_m = static_cast<float>(get16(p + 20)) / 1000.0f;
  out.std_y_m = static_cast<float>(get16(p + 22)) / 1000.0f;
  if (static_cast<std::int8_t>(p[24]) == -128) return "correlation out of range";
  out.corr_xy = static_cast<float>(static_cast<std::int8_t>(p[24])) / 127.0f;
  out.std_theta_deg = static_cast<float>(get16(p + 25)) / 100.0f;
  out.heading_confidence = static_cast<float>(p[27]) / 255.0f;
  if (p[28] > TeamSummary::kMaxModes) return "mode count";
  out.n_modes = p[28];
  // Unused mode slots must be zero: one spelling per value (a receiver can compare payloads).
  for (std::size_t b = kModeOffset + kModeBytes * out.n_modes; b < kModeOffset + kModeBytes * TeamSummary::kMaxModes; ++b)
    if (p[b] != 0) return "unused mode bytes";
  out.modes = {};
  float weights = 0.0f;
  for (int i = 0; i < out.n_modes; ++i) {
    const std::uint8_t* q = p + kModeOffset + kModeBytes * static_cast<std::size_t>(i);
    auto& m = out.modes[static_cast<std::size_t>(i)];
    const std::uint16_t mean = get16(q);
    if (mean >= 36000) return "mode mean out of range";
    m.mean_deg = static_cast<float>(mean) / 100.0f;
    m.kappa = static_cast<float>(get16(q + 2)) / 10.0f;
    m.weight = static_cast<float>(q[4]) / 255.0f;
    weights += m.weight;
  }
  if (weights > 1.0f + 1e-3f) return "mode weights above 1";
  return nullptr;
}

}  // namespace natlm::team
