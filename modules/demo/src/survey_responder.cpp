// The survey served during the match, for a teammate that rejoins (survey.hpp, SurveyResponder).
#include <utility>

#include "natlm/demo/survey.hpp"
#include "natlm/demo/survey_collector.hpp"

namespace natlm::demo {

SurveyResponder::SurveyResponder(std::unique_ptr<dds::TeamPayloadLink> link, const SurveyContext& ctx,
                                 const SurveyOutcome& done)
    : link_(std::move(link)),
      team_(ctx.team),
      player_(static_cast<std::uint8_t>(ctx.robot)),
      robot_(ctx.robot),
      budget_(done.sent < static_cast<std::uint64_t>(ctx.params.max_messages)
                  ? static_cast<std::uint64_t>(ctx.params.max_messages) - done.sent
                  : 0),
      own_views_(done.own_views),
      holding_(done.holding),
      collector_(std::make_unique<SurveyCollector>(ctx.team, ctx.robots,
                                                   SurveyCollector::Digests::kReplaceOnUnsettled)) {
  // (the link's own samples are skipped by the link)
  team::SurveyPayload payload{};
  for (const auto& view : own_views_)
    for (const team::SurveyChunk& c : view)
      if (const std::size_t n = team::encodeSurveyChunk(c, payload); n > 0)
        collector_->acceptOwn(std::span<const std::uint8_t>(payload.data(), n));
  holding_.settled = true;
}

SurveyResponder::~SurveyResponder() = default;

int SurveyResponder::serve() {
  std::vector<int> asking;
  link_->poll([&](std::uint8_t key, std::span<const std::uint8_t> bytes) {
    if (!team::isSurveyDigest(bytes)) return;
    if (collector_->accept(key, bytes) == nullptr && !collector_->settled(key)) {
      ++digests_heard_;
      asking.push_back(key);
    }
  });
  if (asking.empty()) return 0;
  std::uint64_t need = 0;
  for (const int from : asking) need |= collector_->missingAt(from, robot_);
  team::SurveyPayload payload{};
  int n_sent = 0;
  auto send = [&](std::span<const std::uint8_t> bytes) {
    if (sent_ >= budget_ || !link_->send(team_, player_, bytes)) return false;
    ++sent_;
    ++n_sent;
    return true;
  };
  int views = 0;
  for (std::size_t v = 0; v < own_views_.size() && v < 64 && views < 6; ++v) {
    if (((need >> v) & 1u) == 0 || sent_ + own_views_[v].size() + 1 > budget_) continue;
    for (team::SurveyChunk c : own_views_[v]) {
      c.sequence = sequence_++;
      if (const std::size_t n = team::encodeSurveyChunk(c, payload); n > 0) send({payload.data(), n});
    }
    ++views;
  }
  if (const std::size_t n = team::encodeSurveyDigest(holding_, payload); n > 0) send({payload.data(), n});
  return n_sent;
}

}  // namespace natlm::demo
