// verify() of every representation: each check, with a hand-made sample that breaks only it.
#include <gtest/gtest.h>

#include <cmath>

#include "natlm/interfaces/representations.hpp"

using namespace natlm;

namespace {

HeadingLikelihood flat() {
  HeadingLikelihood h;
  h.stamp_us = 1'000'000;
  h.player = 2;
  h.p.assign(360, 1.0f / 360.0f);
  return h;
}

PoseHypotheses twoHypotheses() {
  PoseHypotheses p;
  p.stamp_us = 1'000'000;
  p.player = 2;
  p.n = 2;
  p.hypotheses[0] = PoseHypothesis{0.6f, 1.0f, 2.0f, 90.0f, {0.01f, 0.0f, 0.0f, 0.01f, 0.0f, 4.0f}};
  p.hypotheses[1] = PoseHypothesis{0.4f, -1.0f, -2.0f, 270.0f, {0.01f, 0.0f, 0.0f, 0.01f, 0.0f, 4.0f}};
  return p;
}

}  // namespace

TEST(Verify, HeadingLikelihoodChecks) {
  const VerifyContext ctx;  // players 1..7, 360 bins, no age check
  EXPECT_EQ(verify(flat(), ctx), nullptr);
  auto h = flat();
  h.p.resize(180, 2.0f / 360.0f);
  EXPECT_STREQ(verify(h, ctx), "bin count");
  h = flat();
  h.p[0] += 0.01f;  // sum 1.01
  EXPECT_STREQ(verify(h, ctx), "bins not normalised");
  h = flat();
  h.p[0] += 0.0005f;  // within the 1e-3 tolerance
  EXPECT_EQ(verify(h, ctx), nullptr);
  h = flat();
  h.player = 8;
  EXPECT_STREQ(verify(h, ctx), "unknown sender");
  h = flat();
  h.confidence = 1.5f;
  EXPECT_STREQ(verify(h, ctx), "confidence outside 0..1");
  h = flat();
  h.camera_yaw_deg = -180.0f;  // the head turned fully back: allowed
  EXPECT_EQ(verify(h, ctx), nullptr);
  for (const float yaw : {180.5f, std::nanf("")}) {
    h.camera_yaw_deg = yaw;
    EXPECT_STREQ(verify(h, ctx), "camera yaw outside -180..180");
  }
  h = flat();
  h.n_modes = 1;
  h.modes[0].spread_deg = -1.0f;
  EXPECT_STREQ(verify(h, ctx), "mode out of range");
}

TEST(Verify, StampWindowWhenTheReceiverKnowsTheTime) {
  VerifyContext ctx;
  ctx.now_us = 10'000'000;
  auto h = flat();
  h.stamp_us = 10'000'000 - 2'000'001;  // 1 us older than max_age
  EXPECT_STREQ(verify(h, ctx), "stamp outside the accepted window");
  h.stamp_us = 10'000'000 - 2'000'000;  // exactly max_age: accepted
  EXPECT_EQ(verify(h, ctx), nullptr);
  h.stamp_us = 10'000'000 + 200'001;    // from the future
  EXPECT_STREQ(verify(h, ctx), "stamp outside the accepted window");
}

TEST(Verify, PoseHypothesesChecks) {
  const VerifyContext ctx;
  EXPECT_EQ(verify(twoHypotheses(), ctx), nullptr);
  auto p = twoHypotheses();
  p.hypotheses[1].weight = 0.3f;  // weights sum to 0.9
  EXPECT_STREQ(verify(p, ctx), "weights not normalised");
  p = twoHypotheses();
  p.hypotheses[0].cov[5] = -4.0f;
  EXPECT_STREQ(verify(p, ctx), "negative variance");
  p = twoHypotheses();
  p.hypotheses[0].cov[1] = std::nanf("");
  EXPECT_STREQ(verify(p, ctx), "covariance not finite");
  p = twoHypotheses();
  p.n = 13;
  EXPECT_STREQ(verify(p, ctx), "hypothesis count");
  p = twoHypotheses();
  p.hypotheses[0].theta_deg = 360.5f;
  EXPECT_STREQ(verify(p, ctx), "pose out of range");
}

TEST(Verify, TeamSummaryAndColourBandsChecks) {
  const VerifyContext ctx;
  TeamSummary s;
  s.stamp_us = 5;
  s.player = 1;
  s.n_modes = 2;
  s.modes[0] = VonMisesMode{10.0f, 5.0f, 0.6f};
  s.modes[1] = VonMisesMode{200.0f, 5.0f, 0.4f};
  EXPECT_EQ(verify(s, ctx), nullptr);
  s.modes[1].weight = 0.5f;  // 1.1 in all
  EXPECT_STREQ(verify(s, ctx), "mode weights above 1");
  s.modes[1].weight = 0.4f;
  s.corr_xy = -1.2f;
  EXPECT_STREQ(verify(s, ctx), "covariance out of range");
  s.corr_xy = 0.0f;
  s.camera_yaw_deg = std::nanf("");
  EXPECT_STREQ(verify(s, ctx), "camera yaw outside -180..180");

  ColourBands b;
  b.stamp_us = 5;
  b.player = 3;
  b.n = 1;
  b.bands[0] = ColourBand{350.0f, 10.0f, 20.0f, 128.0f, 128.0f};  // a band across 0 degrees is fine
  EXPECT_EQ(verify(b, ctx), nullptr);
  b.bands[0].u = 256.0f;
  EXPECT_STREQ(verify(b, ctx), "band colour out of range");
  b.bands[0].u = 128.0f;
  b.n = 33;
  EXPECT_STREQ(verify(b, ctx), "band count");
}

TEST(Verify, CameraFrameChecksItsOccluderBoxes) {
  const VerifyContext ctx;
  const std::uint8_t pixels[12] = {};
  CameraFrame f;
  f.stamp_us = 5;
  f.image = ImageView{pixels, 2, 2, 6, PixelFormat::kBgr8};
  EXPECT_EQ(verify(f, ctx), nullptr);
  f.n_occluders = 1;
  f.occluders[0] = ImageBox{10.0f, 20.0f, 30.0f, 40.0f};
  EXPECT_EQ(verify(f, ctx), nullptr);
  f.occluders[0].u1 = 5.0f;
  EXPECT_STREQ(verify(f, ctx), "occluder box corners out of order");
  f.occluders[0].u1 = NAN;
  EXPECT_STREQ(verify(f, ctx), "occluder box not finite");
  f.occluders[0].u1 = 30.0f;
  f.n_occluders = CameraFrame::kMaxOccluders + 1;
  EXPECT_STREQ(verify(f, ctx), "occluder count out of range");
  f.n_occluders = -1;
  EXPECT_STREQ(verify(f, ctx), "occluder count out of range");
  f.image.data = nullptr;
  EXPECT_STREQ(verify(f, ctx), "empty image");
}
