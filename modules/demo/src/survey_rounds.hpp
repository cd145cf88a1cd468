#pragma once
// The survey's rounds (survey.cpp, survey_hearing.cpp; docs/demo.md, "The survey"): waiting for
// the coming round while taking what arrives, and the wait before a robot's first chunk until every
// teammate hears it. Private to modules/demo.
#include <atomic>
#include <chrono>
#include <functional>

#include "natlm/dds/team_payload_link.hpp"
#include "natlm/demo/survey.hpp"
#include "natlm/demo/survey_collector.hpp"

namespace natlm::demo {

/// Until `next_round`: waits for data on `link` and takes it (`take`), false. Then true, with
/// `next_round` moved `interval` on.
template <class Take>
bool roundDue(dds::TeamPayloadLink& link, std::chrono::steady_clock::time_point& next_round,
              std::chrono::steady_clock::duration interval, Take& take) {
  const auto now = std::chrono::steady_clock::now();
  if (now < next_round) {
    link.waitForData(std::chrono::duration_cast<std::chrono::milliseconds>(next_round - now) +
                     std::chrono::milliseconds(1));
    link.poll(take);
    return false;
  }
  next_round = now + interval;
  return true;
}

/// Sends the own digest (unsettled); false when the budget is spent.
using DigestFn = std::function<bool()>;

/// Before its first chunk a robot waits until every teammate hears it (docs/demo.md, "Repair and
/// one map for the team"): a teammate's digest names it, or a teammate's chunk arrived (a teammate
/// sends its chunks once every teammate's digest named it, so it took one of this robot's).
/// Meanwhile it sends its digest, which names every teammate it hears: when it hears a teammate for
/// the first time, in reply to a teammate's digest that does not name it (kReplyGapRounds after its
/// last), and after 2, 4, 8, 16, ... rounds without one, the gap doubling (for a digest lost or sent
/// before the teammate's reader matched its writer; a teammate late to discover sends its hello
/// once it has, and this robot answers that); at most kMaxWaitDigests in all, the hello before
/// rendering included. Returns the rounds waited; at `until` it gives up (a teammate still deaf to
/// it gets the views anyway).
int awaitHearing(const SurveyContext& ctx, dds::TeamPayloadLink& link, SurveyCollector& collector,
                 const DigestFn& send_digest, std::chrono::steady_clock::time_point until,
                 const std::atomic<bool>& stop);

}  // namespace natlm::demo
