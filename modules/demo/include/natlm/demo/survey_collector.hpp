#pragma once
// The survey's messages on both ends: a view's colour bands split into survey chunks
// (team::SurveyChunk, <= 128 bytes each), and the receiver that checks every chunk (codec, sender,
// team, consistency with the view's other chunks), counts what it rejects by reason, and hands
// out the views that arrived complete. A view with a missing chunk is not used (its bands would
// be cut at an arbitrary place), so a teammate that vanishes mid-survey leaves its complete views.
#include <array>
#include <cstdint>
#include <map>
#include <span>
#include <string>
#include <vector>

#include "natlm/team/survey_codec.hpp"
#include "natlm/landmarks/survey_map.hpp"

namespace natlm::demo {

/// Appends the chunks of one view (bands left to right, relative bearings) to `out`; at most
/// team::kSurveyMaxChunks chunks (the bands beyond are dropped). Returns the bands sent.
int chunkView(std::uint8_t team, std::uint8_t player, int view, int views, const landmarks::Pose2& pose,
              const std::vector<landmarks::ColourBand>& bands, std::vector<team::SurveyChunk>& out);

class SurveyCollector {
 public:
  /// `team`: only this team's chunks count; players 1..max_player may send.
  SurveyCollector(std::uint8_t team, int max_player);

  /// Takes one received payload (a chunk or a digest); `key_player` is the sender the transport
  /// names (DDS key). Returns nullptr when it was taken, else the reason it was rejected (also counted).
  const char* accept(std::uint8_t key_player, std::span<const std::uint8_t> bytes);
  /// Takes a chunk this robot sent (its own views go through the same quantisation).
  const char* acceptOwn(std::span<const std::uint8_t> bytes) { return accept(0, bytes); }

  /// True when every view `player` announced has all its chunks.
  [[nodiscard]] bool complete(int player) const;
  /// Players with at least one chunk taken.
  [[nodiscard]] int playersHeard() const;
  [[nodiscard]] bool playersHeardFrom(int player) const { return players_.count(player) != 0; }
  /// The complete views (bands as the landmarks module takes them: relative bearings, open sides,
  /// touching bands numbered as adjacent columns). With `agreed`, only views that every digest
  /// received so far (and this robot's own, `own`) lists as complete: teammates that exchanged
  /// digests then map from the same views even when one of them lost a chunk.
  [[nodiscard]] std::vector<landmarks::SurveyView> views(const team::SurveyDigest* own = nullptr) const;
  /// What this robot holds complete, as the digest it sends.
  [[nodiscard]] team::SurveyDigest digest(std::uint8_t player) const;
  /// Players whose digest arrived.
  [[nodiscard]] bool hasDigest(int player) const { return digests_.count(player) != 0; }
  [[nodiscard]] std::uint64_t digestsTaken() const { return digests_.size(); }
  [[nodiscard]] std::uint64_t taken() const { return taken_; }
  [[nodiscard]] std::uint64_t rejected() const { return rejected_total_; }
  [[nodiscard]] const std::map<std::string, std::uint64_t>& rejectedByReason() const { return rejected_; }

 private:
  struct ViewSlot {
    std::uint8_t chunks = 0;
    std::array<bool, team::kSurveyMaxChunks> have{};
    std::array<team::SurveyChunk, team::kSurveyMaxChunks> chunk{};
  };
  struct PlayerSlot {
    std::uint8_t views = 0;
    std::map<int, ViewSlot> view;
  };
  const char* reject(const char* reason);
  const char* acceptDigest(std::uint8_t key_player, std::span<const std::uint8_t> bytes);
  [[nodiscard]] bool viewComplete(const PlayerSlot& p, int view) const;
  std::map<int, team::SurveyDigest> digests_;
  std::uint8_t team_;
  int max_player_;
  std::map<int, PlayerSlot> players_;
  std::uint64_t taken_ = 0, rejected_total_ = 0;
  std::map<std::string, std::uint64_t> rejected_;
};

}  // namespace natlm::demo
