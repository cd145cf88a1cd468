// Two robots, two processes: this test is player 1, natlm_bands_peer is player 2. Each sees the
// same room from its own known pose, publishes its bands on natlm/team/bands (loopback, reliable,
// a domain of its own) and builds the landmark map from its own and the teammate's message. The
// maps of both processes equal the map computed here in one process, the landmarks lie on the
// room's walls, and the peer's hostile samples are dropped and counted, never delivered.
#include <gtest/gtest.h>

#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <functional>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "bands_scene.hpp"
#include "natlm/dds/dds_bus.hpp"
#include "peer_process.hpp"
#include "test_domains.hpp"

namespace natlm::landmarks {
namespace {

using namespace std::chrono_literals;

/// The peer executable of this test, with its arguments.
class Peer : public natlm::testsupport::PeerProcess {
 public:
  explicit Peer(std::vector<std::string> args) : PeerProcess(NATLM_BANDS_PEER, std::move(args)) {}
};

using natlm::testsupport::domainFor;  // (test_domains.hpp)

struct Point {
  int kind;
  double x_m, y_m;
  int support;
};

std::vector<Point> readMap(const std::string& path) {
  std::vector<Point> out;
  std::ifstream f(path);
  Point p{};
  while (f >> p.kind >> p.x_m >> p.y_m >> p.support) out.push_back(p);
  return out;
}

double pointSegment(double x, double y, const FlatSegment& s) {
  const double ex = s.x1_m - s.x0_m, ey = s.y1_m - s.y0_m;
  const double q = std::clamp(((x - s.x0_m) * ex + (y - s.y0_m) * ey) / (ex * ex + ey * ey), 0.0, 1.0);
  return std::hypot(x - (s.x0_m + q * ex), y - (s.y0_m + q * ey));
}

// Truth of a landmark: an edge is a colour change of the room, i.e. a segment end; a band centre
// lies somewhere on a segment (the two views' angular centres are not one physical point).
double truthError(const Landmark& l, const FlatWorld& w) {
  double best = 1e9;
  for (const FlatSegment& s : w.segments) {
    if (l.kind == FeatureKind::kCentre) {
      best = std::min(best, pointSegment(l.x_m, l.y_m, s));
    } else {
      best = std::min(
          {best, std::hypot(l.x_m - s.x0_m, l.y_m - s.y0_m), std::hypot(l.x_m - s.x1_m, l.y_m - s.y1_m)});
    }
  }
  return best;
}

class BandsOverDds : public ::testing::TestWithParam<const char*> {};

TEST_P(BandsOverDds, TwoRobotsBuildTheSameMapAsOneProcess) {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  const int domain = domainFor(std::string(info->name()) + GetParam());
  const std::string out_file = ::testing::TempDir() + "bands_peer_map_" + std::to_string(::getpid()) + "_" +
                               std::to_string(domain) + ".txt";
  const LandmarksParams p = bands_test::params();

  dds::DdsBusOptions o;
  o.profile_files = {std::string(NATLM_SOURCE_DIR) + "/config/dds/local.xml"};
  o.participant_profile = GetParam();
  o.domain_id = domain;
  o.team = bands_test::kTeam;
  o.default_qos = {"natlm_reliable_writer", "natlm_reliable_reader"};
  o.verify.known_players = 0x06u;
  dds::DdsBus bus(o);
  std::optional<ColourBands> teammate;
  int delivered = 0;
  bus.subscribe<ColourBands>(bands_test::kTopic, [&](const ColourBands& m) {
    teammate = m;
    ++delivered;
  });
  bus.advertise(bands_test::kTopic, RepresentationName<ColourBands>::value);

  Peer peer({GetParam(), std::to_string(domain), out_file});
  ASSERT_TRUE(peer.started());
  ASSERT_TRUE(bus.waitForMatch(bands_test::kTopic, 1, 10000ms)) << "peer did not match";
  const ColourBands own = bands_test::messageOf(1, p);
  bus.publish(bands_test::kTopic, own);

  const auto end = std::chrono::steady_clock::now() + 10s;
  while ((!teammate || bus.stats(bands_test::kTopic).dropped_invalid < 2) &&
         std::chrono::steady_clock::now() < end) {
    bus.waitForData(20ms);
    bus.poll();
  }
  ASSERT_EQ(peer.wait(10000ms), 0);
  bus.poll();
  ASSERT_TRUE(teammate.has_value());
  // Hostile input: the NaN bearing (verify) and the 40-band sample (conversion) are counted, not delivered.
  EXPECT_EQ(delivered, 1);
  EXPECT_EQ(bus.stats(bands_test::kTopic).dropped_invalid, 2u);
  EXPECT_EQ(teammate->player, 2);

  // The map from the received bands, and the same map computed here from both robots' bands.
  const auto received = bands_test::mapFromMessages(own, *teammate, p);
  const auto local = bands_test::mapFromMessages(own, bands_test::messageOf(2, p), p);
  ASSERT_GE(local.size(), 5u);
  ASSERT_EQ(received.size(), local.size());
  for (std::size_t i = 0; i < local.size(); ++i) {
    EXPECT_EQ(received[i].kind, local[i].kind) << i;
    EXPECT_NEAR(received[i].x_m, local[i].x_m, 1e-4) << i;
    EXPECT_NEAR(received[i].y_m, local[i].y_m, 1e-4) << i;
    EXPECT_EQ(received[i].support, local[i].support) << i;
    EXPECT_LE(truthError(received[i], bands_test::world()), 0.3)
        << "landmark " << i << " at " << received[i].x_m << ", " << received[i].y_m;
  }

  // The teammate's map, from the same two messages the other way round.
  const auto theirs = readMap(out_file);
  std::remove(out_file.c_str());
  ASSERT_EQ(theirs.size(), local.size());
  for (std::size_t i = 0; i < local.size(); ++i) {
    EXPECT_EQ(theirs[i].kind, static_cast<int>(local[i].kind)) << i;
    EXPECT_NEAR(theirs[i].x_m, local[i].x_m, 1e-4) << i;
    EXPECT_NEAR(theirs[i].y_m, local[i].y_m, 1e-4) << i;
    EXPECT_EQ(theirs[i].support, local[i].support) << i;
  }
}

INSTANTIATE_TEST_SUITE_P(Transports, BandsOverDds, ::testing::Values("natlm_local_shm", "natlm_local_udp"),
                         [](const auto& p) { return std::string(p.param).substr(12); });

}  // namespace
}  // namespace natlm::landmarks
