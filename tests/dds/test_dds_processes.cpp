// Two processes over real transports: this test process subscribes, natlm_dds_peer publishes.
// Shared memory and UDP loopback; reliable runs must deliver every sample in order, bit for bit;
// a lossy publisher loses exactly the samples its DropBus drops; a killed publisher shows up as
// missed deadlines and a restarted one is picked up again; hostile samples are dropped and counted.
#include <gtest/gtest.h>

#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>

#include <chrono>
#include <thread>
#include <string>
#include <vector>

#include "dds_test_support.hpp"
#include "peer_process.hpp"
#include "natlm/dds/drop_bus.hpp"


using namespace natlm;
using namespace natlm::dds;
using namespace std::chrono_literals;

namespace {

/// The peer executable of this test, with its arguments.
class Peer : public natlm::testsupport::PeerProcess {
 public:
  explicit Peer(std::vector<std::string> args) : PeerProcess(NATLM_DDS_PEER, std::move(args)) {}
};

std::string testName() {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  return std::string(info->test_suite_name()) + "." + info->name();
}

template <class F>
bool pollUntil(DdsBus& bus, F done, std::chrono::milliseconds timeout) {
  const auto end = std::chrono::steady_clock::now() + timeout;
  while (!done() && std::chrono::steady_clock::now() < end) {
    bus.waitForData(20ms);
    bus.poll();
  }
  return done();
}

class TwoProcess : public ::testing::TestWithParam<const char*> {};

}  // namespace

TEST_P(TwoProcess, ReliableStreamArrivesInOrderBitForBit) {
  const int domain = test::domainFor(testName() + GetParam());
  const std::string topic = "natlm/test/stream/" + std::to_string(domain);
  constexpr int kCount = 300;
  DdsBus rx(test::localOptions(GetParam(), domain, true));
  std::vector<HeadingLikelihood> got;
  got.reserve(kCount);
  rx.subscribe<HeadingLikelihood>(topic, [&](const HeadingLikelihood& h) { got.push_back(h); });
  Peer peer({GetParam(), std::to_string(domain), topic, std::to_string(kCount), "1000", "reliable"});
  ASSERT_TRUE(peer.started());
  ASSERT_TRUE(pollUntil(rx, [&] { return got.size() >= kCount; }, 10000ms)) << "received " << got.size();
  EXPECT_EQ(peer.wait(5000ms), 0);
  ASSERT_EQ(got.size(), static_cast<std::size_t>(kCount));
  for (int k = 0; k < kCount; ++k) ASSERT_TRUE(test::bitEqual(got[static_cast<std::size_t>(k)], test::makeSample(k))) << "sample " << k;
  EXPECT_EQ(rx.stats(topic).dropped_invalid, 0u);
}

TEST_P(TwoProcess, LossyPublisherLosesExactlyTheDroppedSamples) {
  const int domain = test::domainFor(testName() + GetParam());
  const std::string topic = "natlm/test/lossy/" + std::to_string(domain);
  constexpr int kCount = 200;
  DdsBus rx(test::localOptions(GetParam(), domain, true));
  std::vector<std::int64_t> stamps;
  rx.subscribe<HeadingLikelihood>(topic, [&](const HeadingLikelihood& h) {
    EXPECT_TRUE(test::bitEqual(h, test::makeSample(static_cast<int>(h.stamp_us - 1'000'000))));
    stamps.push_back(h.stamp_us);
  });
  std::vector<std::int64_t> expected;
  std::uint64_t state = 7;  // the peer's DropBus seed
  for (int k = 0; k < kCount; ++k)
    if (!DropBus::nextDrop(state, 0.25)) expected.push_back(1'000'000 + k);
  Peer peer({GetParam(), std::to_string(domain), topic, std::to_string(kCount), "1000", "reliable", "0.25"});
  pollUntil(rx, [&] { return stamps.size() >= expected.size(); }, 10000ms);
  EXPECT_EQ(peer.wait(5000ms), 0);
  rx.poll();
  EXPECT_EQ(stamps, expected);
  EXPECT_NEAR(static_cast<double>(expected.size()), 150.0, 25.0);
}

INSTANTIATE_TEST_SUITE_P(Transports, TwoProcess, ::testing::Values("natlm_local_shm", "natlm_local_udp"),
                         [](const auto& p) { return std::string(p.param).substr(12); });

TEST(TwoProcessFaults, KilledPublisherMissesDeadlinesAndARestartRecovers) {
  const int domain = test::domainFor(testName());
  const std::string topic = "natlm/test/kill/" + std::to_string(domain);
  DdsBus rx(test::localOptions("natlm_local_udp", domain, false));  // best effort, stale after 66 ms (counted here)
  int got = 0;
  rx.subscribe<HeadingLikelihood>(topic, [&](const HeadingLikelihood&) { ++got; });
  const std::vector<std::string> args{"natlm_local_udp", std::to_string(domain), topic, "0", "100", "forever"};
  {
    Peer first(args);
    ASSERT_TRUE(pollUntil(rx, [&] { return got >= 10; }, 10000ms));
    const auto missed_before = rx.stats(topic).deadline_missed;
    first.killNow();
    const int got_at_kill = got;
    ASSERT_TRUE(pollUntil(rx, [&] { return rx.stats(topic).deadline_missed > missed_before; }, 3000ms));
    EXPECT_LE(got - got_at_kill, 2);  // what was in flight at most
  }
  const int got_before_restart = got;
  Peer second(args);
  ASSERT_TRUE(pollUntil(rx, [&] { return got >= got_before_restart + 10; }, 10000ms)) << "no recovery";
  EXPECT_EQ(rx.stats(topic).dropped_invalid, 0u);
}

TEST(TwoProcessFaults, HostilePublisherCannotReachTheCallback) {
  const int domain = test::domainFor(testName());
  const std::string topic = "natlm/test/hostile2/" + std::to_string(domain);
  DdsBus rx(test::localOptions("natlm_local_udp", domain, true));
  int good = 0;
  rx.subscribe<HeadingLikelihood>(topic, [&](const HeadingLikelihood& h) {
    EXPECT_EQ(verify(h, VerifyContext{0, 0, 0, 0x3Eu}), nullptr);
    ++good;
  });
  Peer peer({"natlm_local_udp", std::to_string(domain), topic, "0", "0", "hostile"});
  ASSERT_TRUE(pollUntil(rx, [&] { return good == 5 && rx.stats(topic).dropped_invalid == 8; }, 10000ms))
      << "good " << good << " dropped " << rx.stats(topic).dropped_invalid;
  EXPECT_EQ(peer.wait(5000ms), 0);
}
