// The survey's pieces without processes: the chunk codec (round trip, limits, hostile bytes and
// mutations), the collector (rejections by reason, completeness, a teammate that vanishes) and the
// map two robots build from their band messages in a hand-made flat world (landmarks at known
// points within a stated error).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "natlm/demo/survey_collector.hpp"
#include "natlm/landmarks/bands.hpp"
#include "natlm/landmarks/survey_map.hpp"
#include "natlm/landmarks/synthetic_world.hpp"
#include "natlm/team/survey_codec.hpp"
#include "natlm/team/team_summary_codec.hpp"

using namespace natlm;
using namespace natlm::demo;

namespace {

team::SurveyChunk sampleChunk(int n) {
  team::SurveyChunk c;
  c.team = 3;
  c.player = 2;
  c.sequence = 513;
  c.view = 4;
  c.views = 12;
  c.chunk = 1;
  c.chunks = 2;
  c.x_m = -2.345f;
  c.y_m = 1.5f;
  c.heading_deg = 359.996f;  // rounds to 360.00: wraps to 0
  c.n = n;
  float left = 30.0f;
  for (int i = 0; i < n; ++i) {
    auto& b = c.bands[static_cast<std::size_t>(i)];
    b.left_deg = left;
    b.right_deg = left - 3.123f;
    left = i % 3 == 2 ? b.right_deg - 0.5f : b.right_deg;  // some touch, some leave a gap
    b.y = static_cast<std::uint8_t>(10 * i);
    b.u = 128;
    b.v = static_cast<std::uint8_t>(255 - i);
    b.open_left = i == 0;
    b.open_right = i + 1 == n;
  }
  return c;
}

std::vector<std::uint8_t> encoded(const team::SurveyChunk& c) {
  team::SurveyPayload p{};
  const std::size_t n = team::encodeSurveyChunk(c, p);
  return {p.begin(), p.begin() + static_cast<std::ptrdiff_t>(n)};
}

// Rewrites the checksum so a test reaches the field checks behind it.
void fixCrc(std::vector<std::uint8_t>& b) {
  if (b.size() < 2) return;
  const std::uint16_t c = team::crc16(std::span<const std::uint8_t>(b.data(), b.size() - 2));
  b[b.size() - 2] = static_cast<std::uint8_t>(c & 0xFFu);
  b[b.size() - 1] = static_cast<std::uint8_t>(c >> 8);
}

std::string decodeReason(const std::vector<std::uint8_t>& b) {
  team::SurveyChunk c;
  const char* r = team::decodeSurveyChunk(b, c);
  return r == nullptr ? "" : r;
}

}  // namespace

TEST(SurveyCodec, RoundTripKeepsTheQuantisedValues) {
  const team::SurveyChunk in = sampleChunk(team::kSurveyBandsPerChunk);
  const auto bytes = encoded(in);
  EXPECT_EQ(bytes.size(), 16u + 8u * 13u + 2u);  // 122: within the league's 128
  EXPECT_LE(bytes.size(), 128u);
  team::SurveyChunk out;
  ASSERT_EQ(team::decodeSurveyChunk(bytes, out), nullptr);
  EXPECT_EQ(out.team, 3);
  EXPECT_EQ(out.player, 2);
  EXPECT_EQ(out.sequence, 513);
  EXPECT_EQ(out.view, 4);
  EXPECT_EQ(out.views, 12);
  EXPECT_EQ(out.chunk, 1);
  EXPECT_EQ(out.chunks, 2);
  EXPECT_FLOAT_EQ(out.x_m, -2.35f);  // centimetres (-234.5 rounds away from zero)
  EXPECT_FLOAT_EQ(out.y_m, 1.5f);
  EXPECT_FLOAT_EQ(out.heading_deg, 0.0f);
  ASSERT_EQ(out.n, 13);
  for (int i = 0; i < out.n; ++i) {
    const auto& a = in.bands[static_cast<std::size_t>(i)];
    const auto& b = out.bands[static_cast<std::size_t>(i)];
    EXPECT_NEAR(b.left_deg, a.left_deg, 0.005f);  // hundredths of a degree
    EXPECT_NEAR(b.right_deg, a.right_deg, 0.005f);
    EXPECT_EQ(b.y, a.y);
    EXPECT_EQ(b.v, a.v);
    EXPECT_EQ(b.open_left, a.open_left);
    EXPECT_EQ(b.open_right, a.open_right);
    if (i > 0 && i % 3 != 0) {  // a shared edge stays one bearing on the wire
      EXPECT_EQ(b.left_deg, out.bands[static_cast<std::size_t>(i - 1)].right_deg);
    }
  }
  // An empty view is one 18-byte chunk.
  EXPECT_EQ(encoded(sampleChunk(0)).size(), 18u);
}

TEST(SurveyCodec, EncoderRefusesWhatDoesNotFit) {
  team::SurveyPayload p{};
  team::SurveyChunk c = sampleChunk(3);
  c.n = 14;
  EXPECT_EQ(team::encodeSurveyChunk(c, p), 0u);
  c = sampleChunk(3);
  c.view = 12;  // of 12 views: 0..11
  EXPECT_EQ(team::encodeSurveyChunk(c, p), 0u);
  c = sampleChunk(3);
  c.chunks = 9;
  EXPECT_EQ(team::encodeSurveyChunk(c, p), 0u);
  c = sampleChunk(3);
  c.bands[0].left_deg = NAN;  // clamped, never sent as garbage
  c.bands[1].left_deg = 400.0f;
  const std::size_t n = team::encodeSurveyChunk(c, p);
  ASSERT_GT(n, 0u);
  team::SurveyChunk out;
  EXPECT_EQ(team::decodeSurveyChunk(std::span<const std::uint8_t>(p.data(), n), out), nullptr);
}

TEST(SurveyCodec, HostileBytesAreRejectedWithTheirReason) {
  const auto good = encoded(sampleChunk(4));
  EXPECT_EQ(decodeReason({}), "payload size");
  EXPECT_EQ(decodeReason(std::vector<std::uint8_t>(good.begin(), good.end() - 1)), "payload size");
  std::vector<std::uint8_t> b = good;
  b[20] ^= 0x01u;
  EXPECT_EQ(decodeReason(b), "checksum");
  auto field = [&](std::size_t at, std::uint8_t value) {
    std::vector<std::uint8_t> m = good;
    m[at] = value;
    fixCrc(m);
    return decodeReason(m);
  };
  EXPECT_EQ(field(0, 2), "version");
  EXPECT_EQ(field(3, 14), "band count");
  EXPECT_EQ(field(3, 5), "payload size");  // count and length disagree
  EXPECT_EQ(field(4, 12), "view number");
  EXPECT_EQ(field(5, 0), "view number");
  EXPECT_EQ(field(6, 2), "chunk number");
  EXPECT_EQ(field(7, 9), "chunk number");
  EXPECT_EQ(field(15, 0xFF), "heading out of range");       // 0xFFxx hundredths > 360 deg
  EXPECT_EQ(field(17, 0x7F), "band bearing out of range");  // left of band 0 at +327 deg
  EXPECT_EQ(field(16 + 8 + 1, 0x0B),
            "bands out of order");  // band 1 starts at 29.44 deg, left of band 0's end (26.88)
  EXPECT_EQ(field(16 + 7, 4), "reserved flag bits");
}

TEST(SurveyCodec, MutationsNeverCrashAndWhatDecodesReencodesIdentically) {
  std::mt19937 rng(17);
  int decoded = 0;
  for (int trial = 0; trial < 20000; ++trial) {
    std::vector<std::uint8_t> b = encoded(sampleChunk(static_cast<int>(rng() % 14)));
    const int edits = 1 + static_cast<int>(rng() % 4);
    for (int e = 0; e < edits; ++e) {
      switch (rng() % 4) {
        case 0:
          b[rng() % b.size()] ^= static_cast<std::uint8_t>(1u << (rng() % 8));
          break;
        case 1:
          b[rng() % b.size()] = static_cast<std::uint8_t>(rng());
          break;
        case 2:
          b.resize(rng() % (b.size() + 1));
          break;
        default:
          b.push_back(static_cast<std::uint8_t>(rng()));
          break;
      }
      if (b.empty()) b.push_back(1);
    }
    if (rng() % 2 == 0) fixCrc(b);  // half the mutants reach the field checks
    team::SurveyChunk c;
    if (team::decodeSurveyChunk(b, c) != nullptr) continue;
    ++decoded;
    EXPECT_EQ(encoded(c), b) << "trial " << trial;  // one spelling per value
  }
  EXPECT_GT(decoded, 100);  // the checks pass real chunks, not only reject
}

TEST(SurveyCodec, DigestRoundTripAndHostileDigests) {
  team::SurveyDigest d;
  d.team = 3;
  d.player = 1;
  d.n = 2;
  d.players = {1, 3};
  d.views = {0xFFFFFFull, (1ull << 63) | 5ull};
  team::SurveyPayload p{};
  const std::size_t n = team::encodeSurveyDigest(d, p);
  ASSERT_EQ(n, 6u + 9u * 2u);
  std::vector<std::uint8_t> b(p.begin(), p.begin() + static_cast<std::ptrdiff_t>(n));
  EXPECT_TRUE(team::isSurveyDigest(b));
  EXPECT_FALSE(team::isSurveyDigest(encoded(sampleChunk(2))));
  team::SurveyDigest out;
  ASSERT_EQ(team::decodeSurveyDigest(b, out), nullptr);
  EXPECT_FALSE(out.settled);
  EXPECT_EQ(out.n, 2);
  EXPECT_EQ(out.players[1], 3);
  EXPECT_EQ(out.views[0], 0xFFFFFFull);
  EXPECT_EQ(out.views[1], (1ull << 63) | 5ull);
  d.settled = true;  // bit 7 of the entries byte
  ASSERT_EQ(team::encodeSurveyDigest(d, p), n);
  EXPECT_EQ(p[3], 0x82);
  ASSERT_EQ(team::decodeSurveyDigest(std::span<const std::uint8_t>(p.data(), n), out), nullptr);
  EXPECT_TRUE(out.settled);
  EXPECT_EQ(out.n, 2);
  d.settled = false;
  team::SurveyDigest bad = d;
  bad.players = {3, 1};  // not increasing
  EXPECT_EQ(team::encodeSurveyDigest(bad, p), 0u);
  std::vector<std::uint8_t> m = b;
  m[4 + 9] = 1;  // the second entry's player repeats the first's
  fixCrc(m);
  EXPECT_STREQ(team::decodeSurveyDigest(m, out), "digest players");
  m = b;
  m[3] = 8;
  fixCrc(m);
  EXPECT_STREQ(team::decodeSurveyDigest(m, out), "digest entries");
  m = b;
  m[5] ^= 1u;
  EXPECT_STREQ(team::decodeSurveyDigest(m, out), "checksum");
  // Mutations never crash.
  std::mt19937 rng(3);
  for (int t = 0; t < 5000; ++t) {
    m = b;
    m[rng() % m.size()] = static_cast<std::uint8_t>(rng());
    if (rng() % 3 == 0) m.resize(rng() % (m.size() + 1));
    if (rng() % 2 == 0) fixCrc(m);
    (void)team::decodeSurveyDigest(m, out);
  }
}

TEST(SurveyCollector, TakesTeammatesChunksAndCountsRejections) {
  SurveyCollector col(3, 3);
  team::SurveyChunk c = sampleChunk(2);  // player 2, view 4 of 12, chunk 1 of 2
  EXPECT_EQ(col.accept(2, encoded(c)), nullptr);
  EXPECT_STREQ(col.accept(2, encoded(c)), "duplicate chunk");
  EXPECT_STREQ(col.accept(1, encoded(c)), "sender differs from key");
  team::SurveyChunk other = c;
  other.team = 4;
  EXPECT_STREQ(col.accept(2, encoded(other)), "other team");
  other = c;
  other.player = 5;
  EXPECT_STREQ(col.accept(5, encoded(other)), "unknown sender");
  other = c;
  other.chunk = 0;
  other.x_m += 1.0f;  // the view's other chunk from another pose
  EXPECT_STREQ(col.accept(2, encoded(other)), "chunk disagrees with its view");
  std::vector<std::uint8_t> junk = {1, 2, 3};
  EXPECT_STREQ(col.accept(2, junk), "payload size");
  EXPECT_EQ(col.taken(), 1u);
  EXPECT_EQ(col.rejected(), 5u);  // a duplicate (a resend) is counted apart, not as a rejection
  EXPECT_EQ(col.duplicates(), 1u);
  EXPECT_EQ(col.rejectedByReason().count("duplicate chunk"), 0u);
  EXPECT_FALSE(col.complete(2));     // 1 of 12 views, and that one lacks chunk 0
  EXPECT_TRUE(col.views().empty());  // an incomplete view is never used
}

namespace {

// A wall at x = 5 m from y = -3 to 3 in six 1 m stretches of clearly different colours: edges at
// y = -2, -1, 0, 1, 2; plus a dark back wall so every ray hits something.
landmarks::FlatWorld handMadeWall() {
  landmarks::FlatWorld w;
  const float colours[6][3] = {{200, 90, 90},  {60, 160, 80},  {230, 128, 128},
                               {40, 100, 190}, {150, 60, 200}, {100, 200, 40}};
  for (int i = 0; i < 6; ++i)
    w.segments.push_back({5.0, -3.0 + i, 5.0, -2.0 + i, colours[i][0], colours[i][1], colours[i][2], i});
  return w;
}

struct TwoRobots {
  landmarks::Pose2 a{0.0, -0.75, 0.0}, b{0.0, 0.75, 0.0};
  std::vector<std::vector<std::uint8_t>> chunks_a, chunks_b;
};

TwoRobots surveyTheWall() {
  const landmarks::FlatWorld world = handMadeWall();
  landmarks::FlatCamera cam;
  cam.noise_sigma = 1.0;
  std::uint64_t rng = 5;
  TwoRobots t;
  landmarks::BandExtractor ex(landmarks::BandParams{});
  for (int robot = 1; robot <= 2; ++robot) {
    const landmarks::Pose2& pose = robot == 1 ? t.a : t.b;
    HorizonScan scan;
    landmarks::renderFlatScan(world, cam, pose, rng, scan);
    std::vector<landmarks::ColourBand> bands;
    ex.extract(scan, bands);
    std::vector<team::SurveyChunk> chunks;
    chunkView(0, static_cast<std::uint8_t>(robot), 0, 1, pose, bands, chunks);
    for (const auto& c : chunks) (robot == 1 ? t.chunks_a : t.chunks_b).push_back(encoded(c));
  }
  return t;
}

landmarks::LandmarksParams mapParams() {
  landmarks::LandmarksParams p;  // the module's defaults; one pair, so every sighting is kept
  p.map.min_support = 1;
  return p;
}

}  // namespace

TEST(SurveyMap, TwoRobotsBandMessagesGiveTheWallsEdgesWithinTenCentimetres) {
  const TwoRobots t = surveyTheWall();
  ASSERT_FALSE(t.chunks_a.empty());
  SurveyCollector col(0, 2);
  for (const auto& c : t.chunks_a) ASSERT_EQ(col.acceptOwn(c), nullptr);
  for (const auto& c : t.chunks_b) ASSERT_EQ(col.accept(2, c), nullptr);
  EXPECT_TRUE(col.complete(1));
  EXPECT_TRUE(col.complete(2));
  const landmarks::SurveyMap map =
      landmarks::buildSurveyMap(col.views(), mapParams(), landmarks::SurveyPairing{}, 1440, 0.25);
  EXPECT_EQ(map.pairs, 1);
  // Both robots see the wall from y = -1.9 to 1.9 (a 56-degree camera 5 m away, 1.5 m apart): the
  // edges at y = -1, 0, 1 and the band centres at y = -0.5, 0.5 lie in both views. Depth error
  // from one sample (0.19 deg) at 5 m over a 1.5 m baseline: about 0.06 m.
  int edges = 0;
  for (const landmarks::Landmark& l : map.landmarks) {
    EXPECT_NEAR(l.x_m, 5.0, 0.10) << "landmark at y " << l.y_m;
    const double nearest = std::round(l.y_m * 2.0) / 2.0;  // edges on whole metres, centres on halves
    EXPECT_NEAR(l.y_m, nearest, 0.10);
    if (l.kind != landmarks::FeatureKind::kCentre) ++edges;
  }
  EXPECT_GE(edges, 3);
  // Ring distances ahead of the centre: the wall at 5 m (bearing 0 is bin 0).
  ASSERT_EQ(map.distance_m.size(), 1440u);
  EXPECT_NEAR(map.distance_m[0], 5.0, 0.10);
  EXPECT_NEAR(map.distance_m[20], 5.0 / std::cos(5.0 * M_PI / 180.0), 0.12);  // 5 deg left
}

TEST(SurveyCollector, DigestsLeaveOutAViewATeammateLost) {
  // Robot 1 holds robot 2's view complete; robot 3 lost a chunk of it (its digest lists no view
  // of robot 2): robot 1 maps without that view, as robot 3 does, so both build the same map.
  const TwoRobots t = surveyTheWall();
  SurveyCollector col(0, 3);
  for (const auto& c : t.chunks_a) col.acceptOwn(c);
  for (const auto& c : t.chunks_b) col.accept(2, c);
  const team::SurveyDigest own = col.digest(1);
  ASSERT_EQ(own.n, 2);  // players 1 and 2, view 0 each
  EXPECT_EQ(own.views[0], 1u);
  EXPECT_EQ(col.views(&own).size(), 2u);  // no teammate digest yet: all complete views
  team::SurveyDigest from3;
  from3.player = 3;
  from3.n = 1;
  from3.players = {1};
  from3.views = {1u};
  team::SurveyPayload p{};
  const std::size_t n = team::encodeSurveyDigest(from3, p);
  ASSERT_EQ(col.accept(3, std::span<const std::uint8_t>(p.data(), n)), nullptr);
  EXPECT_TRUE(col.hasDigest(3));
  EXPECT_EQ(col.accept(3, std::span<const std::uint8_t>(p.data(), n)), nullptr);  // again: merged
  EXPECT_EQ(col.digestMessages(), 2u);
  const auto views = col.views(&own);
  ASSERT_EQ(views.size(), 1u);
  EXPECT_EQ(views[0].player, 1);
  EXPECT_EQ(col.views().size(), 2u);  // without digests: every complete view
  // A later digest of robot 3 lists robot 2's view (a resend reached it): the view is used again.
  from3.n = 2;
  from3.players = {1, 2};
  from3.views = {1u, 1u};
  const std::size_t n2 = team::encodeSurveyDigest(from3, p);
  ASSERT_EQ(col.accept(3, std::span<const std::uint8_t>(p.data(), n2)), nullptr);
  EXPECT_EQ(col.views(&own).size(), 2u);
}

// What the repair asks of the collector: what a teammate's digests lack of a player's views (the
// views to resend), whether everything is here and listed everywhere, and who said it is settled.
TEST(SurveyCollector, DigestsTellWhatToResendAndWhenTheTeamIsSettled) {
  SurveyCollector col(0, 2);
  team::SurveyChunk a = sampleChunk(1), b = sampleChunk(2);  // view 4 of 12, chunk 1 of 2
  a.player = 1;
  for (team::SurveyChunk* c : {&a, &b}) {
    c->team = 0;
    c->views = 2;
    c->view = 1;
    c->chunks = 1;
    c->chunk = 0;
  }
  EXPECT_EQ(col.acceptOwn(encoded(a)), nullptr);
  EXPECT_EQ(col.announced(1), 3u);     // views 0 and 1
  EXPECT_EQ(col.missingAt(2, 1), 3u);  // no digest of robot 2 yet: everything
  EXPECT_FALSE(col.holdsEverything(2));
  a.view = 0;
  b.view = 0;
  ASSERT_EQ(col.acceptOwn(encoded(a)), nullptr);
  ASSERT_EQ(col.accept(2, encoded(b)), nullptr);
  EXPECT_FALSE(col.holdsEverything(2));  // robot 2's view 1 is missing
  b.view = 1;
  ASSERT_EQ(col.accept(2, encoded(b)), nullptr);
  EXPECT_TRUE(col.holdsEverything(2));
  EXPECT_FALSE(col.digestListsEverything(2, 2));
  team::SurveyDigest d;
  d.player = 2;
  d.n = 2;
  d.players = {1, 2};
  d.views = {1u, 3u};  // robot 2 lacks robot 1's view 1
  team::SurveyPayload p{};
  ASSERT_EQ(col.accept(2, std::span<const std::uint8_t>(p.data(), team::encodeSurveyDigest(d, p))), nullptr);
  EXPECT_EQ(col.missingAt(2, 1), 2u);  // resend view 1
  EXPECT_EQ(col.missingAt(2, 2), 0u);
  EXPECT_FALSE(col.digestListsEverything(2, 2));
  EXPECT_FALSE(col.settled(2));
  d.views = {2u, 3u};  // a later digest: view 1 arrived; with the earlier one, everything
  d.settled = true;
  ASSERT_EQ(col.accept(2, std::span<const std::uint8_t>(p.data(), team::encodeSurveyDigest(d, p))), nullptr);
  EXPECT_EQ(col.missingAt(2, 1), 0u);
  EXPECT_TRUE(col.digestListsEverything(2, 2));
  EXPECT_TRUE(col.settled(2));
  const team::SurveyDigest own = col.digest(1);
  EXPECT_EQ(col.views(&own).size(), 4u);  // both digests merged list all four views
  // A responder's collector (after the own survey): robot 2's process restarted, and its first
  // unsettled digest replaces what its old, settled one said.
  SurveyCollector after(0, 2, SurveyCollector::Digests::kReplaceOnUnsettled);
  ASSERT_EQ(after.acceptOwn(encoded(a)), nullptr);
  a.view = 1;
  ASSERT_EQ(after.acceptOwn(encoded(a)), nullptr);
  const auto digestOf = [&](std::uint64_t views_of_1, bool settled_) {
    team::SurveyDigest e = d;
    e.views = {views_of_1, 3u};
    e.settled = settled_;
    return std::vector<std::uint8_t>(p.data(), p.data() + team::encodeSurveyDigest(e, p));
  };
  ASSERT_EQ(after.accept(2, digestOf(1u, false)), nullptr);  // the old process's two digests
  ASSERT_EQ(after.accept(2, digestOf(2u, true)), nullptr);
  EXPECT_TRUE(after.settled(2));
  EXPECT_EQ(after.missingAt(2, 1), 0u);
  d.views = {0u, 3u};
  d.settled = false;
  ASSERT_EQ(after.accept(2, std::span<const std::uint8_t>(p.data(), team::encodeSurveyDigest(d, p))),
            nullptr);
  EXPECT_FALSE(after.settled(2));
  EXPECT_EQ(after.missingAt(2, 1), 3u);  // both of robot 1's views to send again
  // Merged (during the survey), the same unsettled digest would have changed nothing.
  ASSERT_EQ(col.accept(2, std::span<const std::uint8_t>(p.data(), team::encodeSurveyDigest(d, p))), nullptr);
  EXPECT_TRUE(col.settled(2));
  EXPECT_EQ(col.missingAt(2, 1), 0u);
}

// What the wait before the first chunk asks of the collector: a digest names every player its
// sender heard from (a teammate heard only by its digest with no views), and who names whom.
TEST(SurveyCollector, DigestsNameEveryPlayerHeardFrom) {
  SurveyCollector col(0, 3);
  EXPECT_EQ(col.digest(1).n, 0);  // the hello of a robot that heard no one
  team::SurveyDigest hello;
  hello.player = 3;  // robot 3's hello: it heard no one either
  team::SurveyPayload p{};
  ASSERT_EQ(col.accept(3, std::span<const std::uint8_t>(p.data(), team::encodeSurveyDigest(hello, p))),
            nullptr);
  EXPECT_TRUE(col.heardFrom(3));
  EXPECT_FALSE(col.heardFrom(2));
  EXPECT_FALSE(col.names(3, 1));
  team::SurveyDigest own = col.digest(1);
  ASSERT_EQ(own.n, 1);  // robot 3, none of its views
  EXPECT_EQ(own.players[0], 3);
  EXPECT_EQ(own.views[0], 0u);
  // Robot 3's next digest names robot 1 (it heard robot 1's): no view of robot 1 listed yet.
  hello.n = 1;
  hello.players = {1};
  hello.views = {0u};
  ASSERT_EQ(col.accept(3, std::span<const std::uint8_t>(p.data(), team::encodeSurveyDigest(hello, p))),
            nullptr);
  EXPECT_TRUE(col.names(3, 1));
  EXPECT_FALSE(col.names(3, 2));
  team::SurveyChunk a = sampleChunk(1);
  a.player = 1;
  a.team = 0;
  a.views = 1;
  a.view = 0;
  a.chunks = 1;
  a.chunk = 0;
  ASSERT_EQ(col.acceptOwn(encoded(a)), nullptr);
  EXPECT_EQ(col.missingAt(3, 1), 1u);  // named, yet lacking the view: a resend's
  own = col.digest(1);
  ASSERT_EQ(own.n, 2);
  EXPECT_EQ(own.players[0], 1);
  EXPECT_EQ(own.views[0], 1u);
  EXPECT_EQ(own.views[1], 0u);
  EXPECT_TRUE(col.views(&own).empty());  // robot 3's digest lists no view of robot 1
}

TEST(SurveyMap, TheSameViewsInAnyOrderGiveTheSameMap) {
  const TwoRobots t = surveyTheWall();
  SurveyCollector col(0, 2);
  for (const auto& c : t.chunks_a) col.acceptOwn(c);
  for (const auto& c : t.chunks_b) col.accept(2, c);
  std::vector<landmarks::SurveyView> views = col.views();
  const landmarks::SurveyMap m1 =
      landmarks::buildSurveyMap(views, mapParams(), landmarks::SurveyPairing{}, 1440, 0.25);
  std::reverse(views.begin(), views.end());
  const landmarks::SurveyMap m2 =
      landmarks::buildSurveyMap(views, mapParams(), landmarks::SurveyPairing{}, 1440, 0.25);
  EXPECT_EQ(m1.distance_m, m2.distance_m);
  ASSERT_EQ(m1.landmarks.size(), m2.landmarks.size());
  EXPECT_GT(m1.landmarks.size(), 0u);
}

TEST(SurveyMap, ATeammateThatVanishesMidViewLeavesNoPairAndNoCrash) {
  const TwoRobots t = surveyTheWall();
  SurveyCollector col(0, 2);
  for (const auto& c : t.chunks_a) col.acceptOwn(c);
  // Robot 2 vanished before its view's last chunk went out: robot 1 maps from what came, and a
  // view with a missing chunk is not used.
  for (std::size_t i = 0; i + 1 < t.chunks_b.size(); ++i) col.accept(2, t.chunks_b[i]);
  EXPECT_TRUE(col.complete(1));
  EXPECT_FALSE(col.complete(2));
  EXPECT_EQ(col.views().size(), 1u);
  const landmarks::SurveyMap map =
      landmarks::buildSurveyMap(col.views(), mapParams(), landmarks::SurveyPairing{}, 1440, 0.25);
  EXPECT_EQ(map.pairs, 0);
  EXPECT_TRUE(map.landmarks.empty());
  EXPECT_TRUE(std::all_of(map.distance_m.begin(), map.distance_m.end(), [](float d) { return d == 0.0f; }));
}
