// The wait before a robot's first survey chunk (survey_rounds.hpp).
#include <span>

#include "natlm/team/survey_codec.hpp"
#include "survey_rounds.hpp"

namespace natlm::demo {

using Clock = std::chrono::steady_clock;

int awaitHearing(const SurveyContext& ctx, dds::TeamPayloadLink& link, SurveyCollector& collector,
                 const DigestFn& send_digest, Clock::time_point until, const std::atomic<bool>& stop) {
  constexpr int kReplyGapRounds = 2, kMaxWaitDigests = 10;
  const auto interval = std::chrono::microseconds(static_cast<long>(ctx.params.resend_interval_s * 1e6));
  bool unnamed = false;  // a teammate's digest that does not name this robot arrived
  auto take = [&](std::uint8_t key, std::span<const std::uint8_t> bytes) {
    if (collector.accept(key, bytes) == nullptr && team::isSurveyDigest(bytes) &&
        !collector.names(key, ctx.robot))
      unnamed = true;
  };
  auto teammates = [&](const auto& pred) {
    int n = 0;
    for (int r = 1; r <= ctx.robots; ++r) n += r != ctx.robot && pred(r) ? 1 : 0;
    return n;
  };
  auto hearsMe = [&](int r) { return collector.names(r, ctx.robot) || collector.playersHeardFrom(r); };
  auto heard = [&](int r) { return collector.heardFrom(r); };
  int round = 0, last_digest = 0, gap = 2, digests = 1, heard_before = 0;
  auto next_round = Clock::now();
  while (teammates(hearsMe) < ctx.robots - 1 && Clock::now() < until && !stop.load()) {
    if (!roundDue(link, next_round, interval, take)) continue;
    ++round;
    link.poll(take);
    const int heard_now = teammates(heard);
    const bool news = heard_now > heard_before, backoff = round - last_digest >= gap;
    const bool reply = unnamed && round - last_digest >= kReplyGapRounds;
    heard_before = heard_now;
    if (!(news || reply || backoff) || digests >= kMaxWaitDigests || !send_digest()) continue;
    if (backoff && !news && !reply) gap *= 2;
    unnamed = false;
    last_digest = round;
    ++digests;
  }
  return round;
}

}  // namespace natlm::demo
