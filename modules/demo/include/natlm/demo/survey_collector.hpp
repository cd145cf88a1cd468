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

#include "natlm/landmarks/survey_map.hpp"
#include "natlm/team/survey_codec.hpp"

namespace natlm::demo {

/// Appends the chunks of one view (bands left to right, relative bearings) to `out`; at most
/// team::kSurveyMaxChunks chunks (the bands beyond are dropped). Returns the bands sent.
int chunkView(std::uint8_t team, std::uint8_t player, int view, int views, const landmarks::Pose2& pose,
              const std::vector<landmarks::ColourBand>& bands, std::vector<team::SurveyChunk>& out);

class SurveyCollector {
 public:
  /// How a teammate's digests add up: merged (during the survey: what it holds only grows), or
  /// the last unsettled one replacing the earlier (after the own survey, in the responder: an
  /// unsettled digest then comes from a process that restarted, which holds nothing of its earlier
  /// survey, or from one still surveying, whose every digest lists all it holds).
  enum class Digests { kMerge, kReplaceOnUnsettled };
  /// `team`: only this team's chunks count; players 1..max_player may send.
  SurveyCollector(std::uint8_t team, int max_player, Digests digests = Digests::kMerge);

  /// Takes one received payload (a chunk or a digest); `key_player` is the sender the transport
  /// names (DDS key). Returns nullptr when it was taken, else the reason it was rejected (also counted;
  /// a duplicate chunk, "duplicate chunk", is counted in duplicates() instead). A teammate's digests
  /// add up as the constructor's `digests` says.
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
  /// What this robot holds complete, as the digest it sends: an entry for every player heard from
  /// (no views when none of its views is complete yet), so a digest naming a player says its
  /// sender hears that player.
  [[nodiscard]] team::SurveyDigest digest(std::uint8_t player) const;
  /// True when a chunk or a digest of `player` was taken (the own chunks included).
  [[nodiscard]] bool heardFrom(int player) const;
  /// True when a digest of `from` named `player` (`from` hears `player`).
  [[nodiscard]] bool names(int from, int player) const;
  /// Players whose digest arrived.
  [[nodiscard]] bool hasDigest(int player) const { return digests_.count(player) != 0; }
  /// Teammates with a digest taken / digest messages taken (a robot sends one per round of repair).
  [[nodiscard]] std::uint64_t digestsTaken() const { return digests_.size(); }
  [[nodiscard]] std::uint64_t digestMessages() const { return digest_messages_; }
  /// Bit v: `player` announced view v (its chunks say how many views it surveys); 0: none heard.
  [[nodiscard]] std::uint64_t announced(int player) const;
  /// The views of `player` announced here that the digests of `from` do not list (all announced
  /// ones when no digest of `from` arrived): what `player` resends for `from`.
  [[nodiscard]] std::uint64_t missingAt(int from, int player) const;
  /// True when every view of every player 1..robots is complete here.
  [[nodiscard]] bool holdsEverything(int robots) const;
  /// True when the digests of `from` list every view of every player 1..robots announced here.
  [[nodiscard]] bool digestListsEverything(int from, int robots) const;
  /// True when a digest of `from` said it is settled (holds everything, knows everyone does).
  [[nodiscard]] bool settled(int from) const;
  [[nodiscard]] std::uint64_t taken() const { return taken_; }
  /// Chunks that arrived again (resends), neither taken nor rejected.
  [[nodiscard]] std::uint64_t duplicates() const { return duplicates_; }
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
  [[nodiscard]] std::uint64_t completeViews(int player) const;
  struct HeldBy {                        // what one teammate's digests list, merged
    std::map<int, std::uint64_t> views;  // player -> view mask
    bool settled = false;
  };
  std::map<int, HeldBy> digests_;
  std::uint64_t digest_messages_ = 0, duplicates_ = 0;
  std::uint8_t team_;
  int max_player_;
  Digests digest_mode_;
  std::map<int, PlayerSlot> players_;
  std::uint64_t taken_ = 0, rejected_total_ = 0;
  std::map<std::string, std::uint64_t> rejected_;
};

}  // namespace natlm::demo
