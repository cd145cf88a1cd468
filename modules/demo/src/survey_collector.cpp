// Survey chunks out and in (survey_collector.hpp).
#include "natlm/demo/survey_collector.hpp"

#include <algorithm>
#include <cmath>

#include "natlm/core/angles.hpp"

namespace natlm::demo {
namespace {

std::uint8_t colourByte(float c) {
  return static_cast<std::uint8_t>(std::clamp(std::isfinite(c) ? std::round(c) : 0.0f, 0.0f, 255.0f));
}

bool samePose(const team::SurveyChunk& a, const team::SurveyChunk& b) {
  return a.x_m == b.x_m && a.y_m == b.y_m && a.heading_deg == b.heading_deg && a.views == b.views &&
         a.chunks == b.chunks;
}

}  // namespace

int chunkView(std::uint8_t team, std::uint8_t player, int view, int views, const landmarks::Pose2& pose,
              const std::vector<landmarks::ColourBand>& bands, std::vector<team::SurveyChunk>& out) {
  const int per = team::kSurveyBandsPerChunk;
  const int n = std::min(static_cast<int>(bands.size()), per * team::kSurveyMaxChunks);
  const int chunks = std::max(1, (n + per - 1) / per);
  for (int c = 0; c < chunks; ++c) {
    team::SurveyChunk& k = out.emplace_back();
    k.team = team;
    k.player = player;
    k.view = static_cast<std::uint8_t>(view);
    k.views = static_cast<std::uint8_t>(views);
    k.chunk = static_cast<std::uint8_t>(c);
    k.chunks = static_cast<std::uint8_t>(chunks);
    k.x_m = static_cast<float>(pose.x_m);
    k.y_m = static_cast<float>(pose.y_m);
    k.heading_deg = static_cast<float>(wrap360(pose.heading_deg));
    k.n = std::min(per, n - c * per);
    for (int i = 0; i < k.n; ++i) {
      const landmarks::ColourBand& b = bands[static_cast<std::size_t>(c * per + i)];
      team::SurveyBand& s = k.bands[static_cast<std::size_t>(i)];
      s.left_deg = b.bearing_left_deg;
      s.right_deg = b.bearing_right_deg;
      s.y = colourByte(b.y);
      s.u = colourByte(b.u);
      s.v = colourByte(b.v);
      s.open_left = b.open_left;
      s.open_right = b.open_right;
    }
  }
  return n;
}

SurveyCollector::SurveyCollector(std::uint8_t team, int max_player, Digests digests)
    : team_(team), max_player_(max_player), digest_mode_(digests) {}

const char* SurveyCollector::reject(const char* reason) {
  ++rejected_total_;
  ++rejected_[reason];
  return reason;
}

const char* SurveyCollector::acceptDigest(std::uint8_t key_player, std::span<const std::uint8_t> bytes) {
  team::SurveyDigest d;
  if (const char* why = team::decodeSurveyDigest(bytes, d)) return reject(why);
  if (d.team != team_) return reject("other team");
  if (d.player < 1 || d.player > max_player_) return reject("unknown sender");
  if (key_player != 0 && key_player != d.player) return reject("sender differs from key");
  // Merged, what a robot holds only grows: a later digest (or one overtaken on the way) adds to the
  // earlier.
  if (digest_mode_ == Digests::kReplaceOnUnsettled && !d.settled) digests_.erase(d.player);
  HeldBy& h = digests_[d.player];
  for (int i = 0; i < d.n; ++i)
    h.views[d.players[static_cast<std::size_t>(i)]] |= d.views[static_cast<std::size_t>(i)];
  h.settled = h.settled || d.settled;
  ++digest_messages_;
  return nullptr;
}

bool SurveyCollector::viewComplete(const PlayerSlot& p, int view) const {
  const auto it = p.view.find(view);
  if (it == p.view.end()) return false;
  for (int c = 0; c < it->second.chunks; ++c)
    if (!it->second.have[static_cast<std::size_t>(c)]) return false;
  return true;
}

std::uint64_t SurveyCollector::completeViews(int player) const {
  const auto it = players_.find(player);
  if (it == players_.end()) return 0;
  std::uint64_t mask = 0;
  for (const auto& [n, v] : it->second.view)
    if (viewComplete(it->second, n)) mask |= std::uint64_t{1} << n;
  return mask;
}

team::SurveyDigest SurveyCollector::digest(std::uint8_t player) const {
  team::SurveyDigest d;
  d.team = team_;
  d.player = player;
  // Every player heard from (a chunk or a digest taken), in increasing order; a teammate heard
  // only by its digests is named with no views.
  for (int pl = 1; pl <= max_player_ && d.n < team::kSurveyMaxPlayers; ++pl) {
    const std::uint64_t mask = completeViews(pl);
    if (mask == 0 && !heardFrom(pl)) continue;
    d.players[static_cast<std::size_t>(d.n)] = static_cast<std::uint8_t>(pl);
    d.views[static_cast<std::size_t>(d.n)] = mask;
    ++d.n;
  }
  return d;
}

bool SurveyCollector::heardFrom(int player) const {
  return digests_.count(player) != 0 || players_.count(player) != 0;
}

bool SurveyCollector::names(int from, int player) const {
  const auto it = digests_.find(from);
  return it != digests_.end() && it->second.views.count(player) != 0;
}

const char* SurveyCollector::accept(std::uint8_t key_player, std::span<const std::uint8_t> bytes) {
  if (team::isSurveyDigest(bytes)) return acceptDigest(key_player, bytes);
  team::SurveyChunk c;
  if (const char* why = team::decodeSurveyChunk(bytes, c)) return reject(why);
  if (c.team != team_) return reject("other team");
  if (c.player < 1 || c.player > max_player_) return reject("unknown sender");
  if (key_player != 0 && key_player != c.player) return reject("sender differs from key");
  PlayerSlot& p = players_[c.player];
  if (p.views == 0) p.views = c.views;
  if (p.views != c.views) return reject("view count changed");
  ViewSlot& v = p.view[c.view];
  if (v.chunks == 0) v.chunks = c.chunks;
  const auto first = std::find(v.have.begin(), v.have.end(), true);
  if (v.chunks != c.chunks ||
      (first != v.have.end() && !samePose(v.chunk[static_cast<std::size_t>(first - v.have.begin())], c)))
    return reject("chunk disagrees with its view");
  if (v.have[c.chunk]) {  // a resend that crossed a digest: expected, not hostile
    ++duplicates_;
    return "duplicate chunk";
  }
  v.have[c.chunk] = true;
  v.chunk[c.chunk] = c;
  ++taken_;
  return nullptr;
}

bool SurveyCollector::complete(int player) const {
  const auto it = players_.find(player);
  if (it == players_.end() || static_cast<int>(it->second.view.size()) != it->second.views) return false;
  for (const auto& [n, v] : it->second.view)
    for (int c = 0; c < v.chunks; ++c)
      if (!v.have[static_cast<std::size_t>(c)]) return false;
  return true;
}

int SurveyCollector::playersHeard() const { return static_cast<int>(players_.size()); }

std::uint64_t SurveyCollector::announced(int player) const {
  const auto it = players_.find(player);
  if (it == players_.end() || it->second.views == 0) return 0;
  return it->second.views >= 64 ? ~std::uint64_t{0} : (std::uint64_t{1} << it->second.views) - 1;
}

std::uint64_t SurveyCollector::missingAt(int from, int player) const {
  const auto it = digests_.find(from);
  if (it == digests_.end()) return announced(player);
  const auto v = it->second.views.find(player);
  return announced(player) & ~(v == it->second.views.end() ? 0 : v->second);
}

bool SurveyCollector::holdsEverything(int robots) const {
  for (int r = 1; r <= robots; ++r)
    if (!complete(r)) return false;
  return true;
}

bool SurveyCollector::digestListsEverything(int from, int robots) const {
  if (digests_.count(from) == 0) return false;
  for (int r = 1; r <= robots; ++r)
    if (announced(r) == 0 || missingAt(from, r) != 0) return false;
  return true;
}

bool SurveyCollector::settled(int from) const {
  const auto it = digests_.find(from);
  return it != digests_.end() && it->second.settled;
}

std::vector<landmarks::SurveyView> SurveyCollector::views(const team::SurveyDigest* own) const {
  // A view every digest lists (the own one included): the same set on every robot that has the
  // same digests.
  auto listed = [](const team::SurveyDigest& d, int player, int view) {
    for (int i = 0; i < d.n; ++i)
      if (d.players[static_cast<std::size_t>(i)] == player)
        return ((d.views[static_cast<std::size_t>(i)] >> view) & 1u) != 0;
    return false;
  };
  auto held = [](const HeldBy& h, int player, int view) {
    const auto it = h.views.find(player);
    return it != h.views.end() && ((it->second >> view) & 1u) != 0;
  };
  std::vector<landmarks::SurveyView> out;
  for (const auto& [player, p] : players_) {
    for (const auto& [n, v] : p.view) {
      if (!viewComplete(p, n)) continue;
      bool agreed = own == nullptr || listed(*own, player, n);
      if (own != nullptr)
        for (const auto& [from, h] : digests_) agreed = agreed && held(h, player, n);
      if (!agreed) continue;
      landmarks::SurveyView& sv = out.emplace_back();
      sv.player = player;
      sv.view = n;
      sv.pose = {v.chunk[0].x_m, v.chunk[0].y_m, v.chunk[0].heading_deg};
      int col = 0;
      for (int c = 0; c < v.chunks; ++c) {
        const team::SurveyChunk& k = v.chunk[static_cast<std::size_t>(c)];
        for (int i = 0; i < k.n; ++i) {
          const team::SurveyBand& s = k.bands[static_cast<std::size_t>(i)];
          landmarks::ColourBand b;
          b.bearing_left_deg = s.left_deg;
          b.bearing_right_deg = s.right_deg;
          b.y = s.y;
          b.u = s.u;
          b.v = s.v;
          b.open_left = s.open_left;
          b.open_right = s.open_right;
          // Two bands share an edge when the bearings on the wire are equal (both are the same
          // quantised edge); a gap (a band dropped as too narrow) leaves a column between them.
          const bool touches = !sv.bands.empty() && sv.bands.back().bearing_right_deg == b.bearing_left_deg;
          b.first_col = touches ? col : col + 1;
          b.last_col = b.first_col;
          col = b.last_col + 1;
          sv.bands.push_back(b);
        }
      }
    }
  }
  return out;
}

}  // namespace natlm::demo
