// The ColourBands message in one process: round trip to float precision, the rules that rebuild
// open sides and touching bands, the capacity bound, hostile values, and that a map built from
// round-tripped bands is the map built from the extractor's own bands.
#include <gtest/gtest.h>

#include <cmath>

#include "bands_scene.hpp"
#include "natlm/core/angles.hpp"
#include "natlm/landmarks/bands_message.hpp"

namespace natlm::landmarks {
namespace {

ColourBand band(int first, int last, float left_deg, float right_deg, float y, bool open_l = false,
                bool open_r = false) {
  ColourBand b;
  b.first_col = first;
  b.last_col = last;
  b.bearing_left_deg = left_deg;
  b.bearing_right_deg = right_deg;
  b.y = y;
  b.u = 100.0f;
  b.v = 150.0f;
  b.open_left = open_l;
  b.open_right = open_r;
  return b;
}

// Three touching bands, a gap (a narrow band dropped), then one more; the view is cut on both ends.
std::vector<ColourBand> sequence() {
  return {band(0, 9, 30.0f, 27.9f, 50.0f, true), band(10, 19, 27.9f, 25.8f, 90.0f),
          band(20, 29, 25.8f, 23.7f, 130.0f), band(33, 60, 23.1f, 17.5f, 170.0f, false, true)};
}

TEST(BandsMessage, FieldBearingsAndPoseInTheMessage) {
  const Pose2 pose{1.25, -0.5, 350.0};
  const ColourBands m = toMessage(4, 2, 123456, pose, sequence());
  EXPECT_EQ(m.player, 4);
  EXPECT_EQ(m.team, 2);
  EXPECT_EQ(m.stamp_us, 123456);
  EXPECT_EQ(m.n, 4);
  EXPECT_FLOAT_EQ(m.x_m, 1.25f);
  EXPECT_FLOAT_EQ(m.theta_deg, 350.0f);
  // 350 + 30 wraps to 20; 350 + 17.5 to 7.5 (hand-computed).
  EXPECT_NEAR(m.bands[0].bearing_start_deg, 20.0f, 1e-4);
  EXPECT_NEAR(m.bands[3].bearing_end_deg, 7.5f, 1e-4);
  EXPECT_FLOAT_EQ(m.bands[2].y, 130.0f);
  EXPECT_EQ(verify(m, VerifyContext{}), nullptr);
}

TEST(BandsMessage, RoundTripRecoversBearingsColoursAndOpenSides) {
  const Pose2 pose{-2.0, 3.0, -10.0};  // heading sent as 350
  const auto in = sequence();
  Pose2 back;
  std::vector<ColourBand> out;
  ASSERT_TRUE(fromMessage(toMessage(1, 0, 1, pose, in), back, out));
  EXPECT_DOUBLE_EQ(back.x_m, -2.0);
  EXPECT_NEAR(wrap180(back.heading_deg - pose.heading_deg), 0.0, 1e-5);
  ASSERT_EQ(out.size(), in.size());
  for (std::size_t i = 0; i < in.size(); ++i) {
    EXPECT_NEAR(out[i].bearing_left_deg, in[i].bearing_left_deg, 1e-4) << i;
    EXPECT_NEAR(out[i].bearing_right_deg, in[i].bearing_right_deg, 1e-4) << i;
    EXPECT_EQ(out[i].y, in[i].y);
  }
  // Open sides where the view is cut (both ends), closed where bands touch; the gap is the next test.
  EXPECT_TRUE(out[0].open_left);
  EXPECT_FALSE(out[0].open_right);
  EXPECT_FALSE(out[1].open_left);
  EXPECT_FALSE(out[1].open_right);
  EXPECT_FALSE(out[2].open_left);
  EXPECT_TRUE(out[3].open_right);
  // Touching exactly where the sender's bands touch: 0-1 and 1-2, not 2-3 (the dropped band).
  EXPECT_EQ(out[0].last_col + 1, out[1].first_col);
  EXPECT_EQ(out[1].last_col + 1, out[2].first_col);
  EXPECT_NE(out[2].last_col + 1, out[3].first_col);
}

TEST(BandsMessage, ASideNextToAGapIsOpenOnReceipt) {
  // The sender's band 3 has a real left edge, but its neighbour was too narrow and dropped: the
  // message cannot say so, and the receiver must not invent an edge there.
  Pose2 back;
  std::vector<ColourBand> out;
  fromMessage(toMessage(1, 0, 1, Pose2{}, sequence()), back, out);
  EXPECT_TRUE(out[2].open_right);
  EXPECT_TRUE(out[3].open_left);
}

TEST(BandsMessage, TooManyBandsAreCutToTheCapacity) {
  std::vector<ColourBand> many;
  for (int i = 0; i < 40; ++i)
    many.push_back(
        band(5 * i, 5 * i + 4, 30.0f - static_cast<float>(i), 29.0f - static_cast<float>(i), 60.0f));
  const ColourBands m = toMessage(1, 0, 1, Pose2{}, many);
  EXPECT_EQ(m.n, ColourBands::kMax);
  EXPECT_NEAR(m.bands[31].bearing_end_deg, wrap360(29.0 - 31.0), 1e-4);  // the first 32, in order

  ColourBands hostile = m;
  hostile.n = 40;  // a C++ value built by hand can claim more than it holds
  Pose2 back;
  std::vector<ColourBand> out;
  EXPECT_FALSE(fromMessage(hostile, back, out));
  EXPECT_EQ(out.size(), static_cast<std::size_t>(ColourBands::kMax));
  EXPECT_STREQ(verify(hostile, VerifyContext{}), "band count");
}

TEST(BandsMessage, NonFiniteBandsAreSkippedAndReported) {
  ColourBands m = toMessage(1, 0, 1, Pose2{}, sequence());
  m.bands[1].bearing_start_deg = std::nanf("");
  EXPECT_STREQ(verify(m, VerifyContext{}), "band bearing out of range");
  Pose2 back;
  std::vector<ColourBand> out;
  EXPECT_FALSE(fromMessage(m, back, out));
  ASSERT_EQ(out.size(), 3u);
  EXPECT_EQ(out[1].y, 130.0f);  // band 2 moved up; it no longer touches band 0
  EXPECT_TRUE(out[0].open_right);
}

TEST(BandsMessage, ReceiverReusesItsBuffer) {
  Pose2 back;
  std::vector<ColourBand> out;
  const ColourBands m = toMessage(1, 0, 1, Pose2{}, sequence());
  fromMessage(m, back, out);
  const ColourBand* data = out.data();
  EXPECT_GE(out.capacity(), static_cast<std::size_t>(ColourBands::kMax));
  fromMessage(m, back, out);
  EXPECT_EQ(out.data(), data);
}

TEST(BandsMessage, MapFromMessagesEqualsMapFromTheExtractorsBands) {
  const LandmarksParams p = bands_test::params();
  const auto b1 = bands_test::observe(1, p), b2 = bands_test::observe(2, p);
  ASSERT_GE(b1.size(), 4u);
  ASSERT_LE(b1.size(), static_cast<std::size_t>(ColourBands::kMax));
  const auto direct = bands_test::buildMap(bands_test::poseOf(1), b1, bands_test::poseOf(2), b2, p);
  const auto viaMsg =
      bands_test::mapFromMessages(bands_test::messageOf(2, p), bands_test::messageOf(1, p), p);
  ASSERT_GE(direct.size(), 5u);
  ASSERT_EQ(viaMsg.size(), direct.size());
  for (std::size_t i = 0; i < direct.size(); ++i) {
    EXPECT_EQ(viaMsg[i].kind, direct[i].kind) << i;
    EXPECT_NEAR(viaMsg[i].x_m, direct[i].x_m, 1e-4) << i;
    EXPECT_NEAR(viaMsg[i].y_m, direct[i].y_m, 1e-4) << i;
    EXPECT_EQ(viaMsg[i].support, direct[i].support) << i;
  }
}

}  // namespace
}  // namespace natlm::landmarks
