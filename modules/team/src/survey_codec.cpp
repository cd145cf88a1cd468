// Survey chunk codec (survey_codec.hpp has the layout).
#include "natlm/team/survey_codec.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "natlm/team/team_summary_codec.hpp"

namespace natlm::team {
namespace {

constexpr std::int32_t kMaxRelCentiDeg = 18000;  // relative bearings within +-180 deg

void put16(std::uint8_t* p, std::uint16_t v) {
  p[0] = static_cast<std::uint8_t>(v & 0xFFu);
  p[1] = static_cast<std::uint8_t>(v >> 8);
}
std::uint16_t get16(const std::uint8_t* p) { return static_cast<std::uint16_t>(p[0] | (p[1] << 8)); }

std::int16_t centimetres(float m) {
  const double q = std::isfinite(m) ? std::round(static_cast<double>(m) * 100.0) : 0.0;
  return static_cast<std::int16_t>(std::clamp(q, -32768.0, 32767.0));
}

std::uint16_t headingCentiDeg(float deg) {
  if (!std::isfinite(deg)) return 0;
  double w = std::fmod(static_cast<double>(deg), 360.0);
  if (w < 0.0) w += 360.0;
  return static_cast<std::uint16_t>(std::lround(w * 100.0) % 36000);
}

std::int16_t relativeCentiDeg(float deg) {
  const double q = std::isfinite(deg) ? std::round(static_cast<double>(deg) * 100.0) : 0.0;
  return static_cast<std::int16_t>(
      std::clamp(q, -static_cast<double>(kMaxRelCentiDeg), static_cast<double>(kMaxRelCentiDeg)));
}

}  // namespace

std::size_t encodeSurveyChunk(const SurveyChunk& c, std::span<std::uint8_t, kSurveyMaxBytes> out) {
  if (c.n < 0 || c.n > kSurveyBandsPerChunk || c.views < 1 || c.views > kSurveyMaxViews ||
      c.view >= c.views || c.chunks < 1 || c.chunks > kSurveyMaxChunks || c.chunk >= c.chunks)
    return 0;
  std::fill(out.begin(), out.end(), std::uint8_t{0});
  std::uint8_t* p = out.data();
  p[0] = kSurveyVersion;
  p[1] = c.team;
  p[2] = c.player;
  p[3] = static_cast<std::uint8_t>(c.n);
  p[4] = c.view;
  p[5] = c.views;
  p[6] = c.chunk;
  p[7] = c.chunks;
  put16(p + 8, c.sequence);
  put16(p + 10, static_cast<std::uint16_t>(centimetres(c.x_m)));
  put16(p + 12, static_cast<std::uint16_t>(centimetres(c.y_m)));
  put16(p + 14, headingCentiDeg(c.heading_deg));
  // Order is kept by quantising monotonically; a band's left is clamped to at least its right,
  // and a band's left to at most its predecessor's right, so the decoder's checks always pass.
  std::int16_t prev_right = static_cast<std::int16_t>(kMaxRelCentiDeg);
  for (int i = 0; i < c.n; ++i) {
    const SurveyBand& b = c.bands[static_cast<std::size_t>(i)];
    std::uint8_t* q = p + kSurveyHeaderBytes + kSurveyBandBytes * static_cast<std::size_t>(i);
    const std::int16_t left = std::min(relativeCentiDeg(b.left_deg), prev_right);
    const std::int16_t right = std::min(relativeCentiDeg(b.right_deg), left);
    put16(q, static_cast<std::uint16_t>(left));
    put16(q + 2, static_cast<std::uint16_t>(right));
    q[4] = b.y;
    q[5] = b.u;
    q[6] = b.v;
    q[7] = static_cast<std::uint8_t>((b.open_left ? 1u : 0u) | (b.open_right ? 2u : 0u));
    prev_right = right;
  }
  const std::size_t body = kSurveyHeaderBytes + kSurveyBandBytes * static_cast<std::size_t>(c.n);
  put16(p + body, crc16(std::span<const std::uint8_t>(p, body)));
  return body + 2;
}

const char* decodeSurveyChunk(std::span<const std::uint8_t> in, SurveyChunk& out) {
  if (in.size() < surveyChunkBytes(0) || in.size() > kSurveyMaxBytes) return "payload size";
  const std::uint8_t* p = in.data();
  const int n = p[3];
  if (n > kSurveyBandsPerChunk) return "band count";
  if (in.size() != surveyChunkBytes(n)) return "payload size";
  const std::size_t body = in.size() - 2;
  if (get16(p + body) != crc16(in.first(body))) return "checksum";
  if (p[0] != kSurveyVersion) return "version";
  if (p[5] < 1 || p[5] > kSurveyMaxViews || p[4] >= p[5]) return "view number";
  if (p[7] < 1 || p[7] > kSurveyMaxChunks || p[6] >= p[7]) return "chunk number";
  const std::uint16_t heading = get16(p + 14);
  if (heading >= 36000) return "heading out of range";
  out.team = p[1];
  out.player = p[2];
  out.n = n;
  out.view = p[4];
  out.views = p[5];
  out.chunk = p[6];
  out.chunks = p[7];
  out.sequence = get16(p + 8);
  out.x_m = static_cast<float>(static_cast<std::int16_t>(get16(p + 10))) / 100.0f;
  out.y_m = static_cast<float>(static_cast<std::int16_t>(get16(p + 12))) / 100.0f;
  out.heading_deg = static_cast<float>(heading) / 100.0f;
  std::int32_t prev_right = kMaxRelCentiDeg;
  for (int i = 0; i < n; ++i) {
    const std::uint8_t* q = p + kSurveyHeaderBytes + kSurveyBandBytes * static_cast<std::size_t>(i);
    const std::int32_t left = static_cast<std::int16_t>(get16(q));
    const std::int32_t right = static_cast<std::int16_t>(get16(q + 2));
    if (left > kMaxRelCentiDeg || right < -kMaxRelCentiDeg) return "band bearing out of range";
    if (right > left || left > prev_right) return "bands out of order";
    if ((q[7] & ~3u) != 0) return "reserved flag bits";
    SurveyBand& b = out.bands[static_cast<std::size_t>(i)];
    b.left_deg = static_cast<float>(left) / 100.0f;
    b.right_deg = static_cast<float>(right) / 100.0f;
    b.y = q[4];
    b.u = q[5];
    b.v = q[6];
    b.open_left = (q[7] & 1u) != 0;
    b.open_right = (q[7] & 2u) != 0;
    prev_right = right;
  }
  return nullptr;
}

std::size_t encodeSurveyDigest(const SurveyDigest& d, std::span<std::uint8_t, kSurveyMaxBytes> out) {
  if (d.n < 0 || d.n > kSurveyMaxPlayers) return 0;
  for (int i = 0; i < d.n; ++i) {
    const int pl = d.players[static_cast<std::size_t>(i)];
    if (pl < 1 || pl > kSurveyMaxPlayers || (i > 0 && pl <= d.players[static_cast<std::size_t>(i - 1)]))
      return 0;
  }
  std::fill(out.begin(), out.end(), std::uint8_t{0});
  std::uint8_t* p = out.data();
  p[0] = kSurveyDigestKind;
  p[1] = d.team;
  p[2] = d.player;
  p[3] = static_cast<std::uint8_t>(d.n | (d.settled ? 0x80 : 0));
  for (int i = 0; i < d.n; ++i) {
    std::uint8_t* q = p + 4 + 9 * static_cast<std::size_t>(i);
    q[0] = d.players[static_cast<std::size_t>(i)];
    for (int b = 0; b < 8; ++b)
      q[1 + b] = static_cast<std::uint8_t>((d.views[static_cast<std::size_t>(i)] >> (8 * b)) & 0xFFu);
  }
  const std::size_t body = 4 + 9 * static_cast<std::size_t>(d.n);
  put16(p + body, crc16(std::span<const std::uint8_t>(p, body)));
  return body + 2;
}

const char* decodeSurveyDigest(std::span<const std::uint8_t> in, SurveyDigest& out) {
  if (in.size() < 6 || in.size() > kSurveyMaxBytes) return "payload size";
  const std::uint8_t* p = in.data();
  const int n = p[3] & 0x7F;
  if (n > kSurveyMaxPlayers) return "digest entries";
  if (in.size() != 6 + 9 * static_cast<std::size_t>(n)) return "payload size";
  const std::size_t body = in.size() - 2;
  if (get16(p + body) != crc16(in.first(body))) return "checksum";
  if (p[0] != kSurveyDigestKind) return "version";
  out.team = p[1];
  out.player = p[2];
  out.settled = (p[3] & 0x80) != 0;
  out.n = n;
  int prev = 0;
  for (int i = 0; i < n; ++i) {
    const std::uint8_t* q = p + 4 + 9 * static_cast<std::size_t>(i);
    if (q[0] < 1 || q[0] > kSurveyMaxPlayers || q[0] <= prev) return "digest players";
    prev = q[0];
    out.players[static_cast<std::size_t>(i)] = q[0];
    std::uint64_t v = 0;
    for (int b = 0; b < 8; ++b) v |= static_cast<std::uint64_t>(q[1 + b]) << (8 * b);
    out.views[static_cast<std::size_t>(i)] = v;
  }
  return nullptr;
}

}  // namespace natlm::team
