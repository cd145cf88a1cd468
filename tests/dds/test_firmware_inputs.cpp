// The firmware's inputs over DDS (odometry, field features, game events): the conversion keeps
// every value, refuses what does not fit, names what is malformed; a host carries them only on the
// topics its options list.
#include <gtest/gtest.h>

#include "dds_test_support.hpp"
#include "natlm/dds/convert.hpp"
#include "refusals.hpp"

using namespace natlm;
using namespace natlm::dds;

namespace {
template <class Idl, class Cpp>
const char* refusal(const Idl& in, Cpp& out) {
  const char* why = fromIdl(in, out);
  if (why != nullptr) natlm::testsupport::noteRefusal(why);
  return why;
}
}  // namespace

TEST(FirmwareInputsIdl, OdometryRoundTrips) {
  const Odometry o{0.0123, -0.0045, 1.75, 123456789, 4};
  idl::Odometry wire;
  ASSERT_TRUE(toIdl(o, 9, wire));
  EXPECT_EQ(wire.team(), 9);
  Odometry back;
  ASSERT_EQ(fromIdl(wire, back), nullptr);
  EXPECT_EQ(back.dx_m, o.dx_m);
  EXPECT_EQ(back.dy_m, o.dy_m);
  EXPECT_EQ(back.dtheta_deg, o.dtheta_deg);
  EXPECT_EQ(back.stamp_us, o.stamp_us);
  EXPECT_EQ(back.player, o.player);
}

TEST(FirmwareInputsIdl, FieldFeaturesRoundTripAndRefuseBadCountsAndKinds) {
  FieldFeatures f;
  f.stamp_us = 77;
  f.player = 2;
  f.n = 3;
  f.features[0] = FieldFeature{FieldFeatureKind::kTJunction, 3.25, -40.5, 0.15, 2.5};
  f.features[1] = FieldFeature{FieldFeatureKind::kPenaltySpot, 1.0, 10.0, 0.05, 1.0};
  f.features[2] = FieldFeature{FieldFeatureKind::kCentreCircle, 6.0, 179.0, 0.3, 4.0};
  idl::FieldFeatures wire;
  ASSERT_TRUE(toIdl(f, 0, wire));
  FieldFeatures back;
  ASSERT_EQ(fromIdl(wire, back), nullptr);
  ASSERT_EQ(back.n, 3);
  for (int i = 0; i < 3; ++i) {
    const auto& a = f.features[static_cast<std::size_t>(i)];
    const auto& b = back.features[static_cast<std::size_t>(i)];
    EXPECT_EQ(a.kind, b.kind);
    EXPECT_EQ(a.range_m, b.range_m);
    EXPECT_EQ(a.bearing_deg, b.bearing_deg);
    EXPECT_EQ(a.range_sigma_m, b.range_sigma_m);
    EXPECT_EQ(a.bearing_sigma_deg, b.bearing_sigma_deg);
  }
  f.n = FieldFeatures::kMax + 1;
  EXPECT_FALSE(toIdl(f, 0, wire));
  idl::FieldFeatures bad = wire;
  bad.n_features(33);
  EXPECT_STREQ(refusal(bad, back), "feature count");
  bad = wire;
  bad.features()[1].kind(5);
  EXPECT_STREQ(refusal(bad, back), "feature kind");
  bad.n_features(1);  // (a bad kind past the count is not read)
  EXPECT_EQ(fromIdl(bad, back), nullptr);
}

TEST(FirmwareInputsIdl, GameEventRoundTripsAndAnUnknownKindIsNamed) {
  idl::GameEvent wire;
  ASSERT_TRUE(toIdl(GameEvent{55, 3, GameEvent::kPickedUp}, 1, wire));
  GameEvent back;
  ASSERT_EQ(fromIdl(wire, back), nullptr);
  EXPECT_EQ(back.stamp_us, 55);
  EXPECT_EQ(back.player, 3);
  wire.kind(2);
  EXPECT_STREQ(refusal(wire, back), "unknown game event");
}

TEST(FirmwareInputsDds, TravelOnlyOnListedTopics) {
  auto o = test::localOptions("natlm_local_shm", test::domainFor("FirmwareInputsDds"), false);
  o.topic_qos["natlm/odometry"] = o.default_qos;
  const DdsBus bus(o);
  EXPECT_TRUE(bus.carries("natlm/odometry", "Odometry"));
  EXPECT_FALSE(bus.carries("natlm/features", "FieldFeatures"));
  EXPECT_FALSE(bus.carries("natlm/game_event", "GameEvent"));
  EXPECT_TRUE(bus.carries("natlm/pose", "PoseHypotheses"));
}
