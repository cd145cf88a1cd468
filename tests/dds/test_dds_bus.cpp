// DdsBus in one process: profile handling, the loopback rule, verification and drop counting.
// (Two-process exchange is in test_dds_processes.cpp.)
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <vector>

#include "dds_test_support.hpp"
#include "natlm/dds/convert.hpp"
#include "natlm/dds/drop_bus.hpp"
#include "scratch.hpp"

using namespace natlm;
using namespace natlm::dds;
using namespace std::chrono_literals;

namespace {

std::string testName() { return ::testing::UnitTest::GetInstance()->current_test_info()->name(); }

/// Polls `bus` until `done()` or 5 s.
template <class F>
bool pollUntil(DdsBus& bus, F done) {
  const auto end = std::chrono::steady_clock::now() + 5s;
  while (!done() && std::chrono::steady_clock::now() < end) {
    bus.waitForData(20ms);
    bus.poll();
  }
  return done();
}

}  // namespace

TEST(DdsBus, MissingProfileFileFailsNamingIt) {
  auto o = test::localOptions("natlm_local_shm", test::domainFor(testName()), false);
  o.profile_files = {"/nonexistent/natlm_profiles.xml"};
  try {
    DdsBus bus(o);
    FAIL() << "expected an error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/natlm_profiles.xml"), std::string::npos) << e.what();
  }
}

TEST(DdsBus, UnknownParticipantProfileFailsNamingIt) {
  auto o = test::localOptions("natlm_no_such_profile", test::domainFor(testName()), false);
  try {
    DdsBus bus(o);
    FAIL() << "expected an error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("natlm_no_such_profile"), std::string::npos) << e.what();
  }
}

TEST(DdsBus, RefusesAProfileThatUsesTheBuiltinTransports) {
  // A participant profile that forgets useBuiltinTransports=false would multicast on every interface.
  const natlm::testsupport::ScratchDir scratch;
  const auto dir = scratch.path();
  const auto xml = (dir / "builtin.xml").string();
  std::ofstream(xml) << R"(<?xml version="1.0" encoding="UTF-8"?>
<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles"><profiles>
<participant profile_name="natlm_test_builtin"><rtps><name>builtin</name></rtps></participant>
</profiles></dds>)";
  auto o = test::localOptions("natlm_test_builtin", test::domainFor(testName()), false);
  o.profile_files = {xml};
  try {
    DdsBus bus(o);
    FAIL() << "expected an error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("builtin transports"), std::string::npos) << e.what();
  }
  std::filesystem::remove_all(dir);
}

TEST(DdsBus, ProjectProfilesStayOffTheBuiltinTransports) {
  const int domain = test::domainFor(testName());
  for (const char* profile : {"natlm_local_shm", "natlm_local_udp"}) {
    DdsBus bus(test::localOptions(profile, domain, false));
    EXPECT_FALSE(bus.usesBuiltinTransports()) << profile;
  }
  DdsBusOptions team = test::localOptions("natlm_team", domain, false);
  team.profile_files = {std::string(NATLM_SOURCE_DIR) + "/config/dds/team.xml"};
  team.default_qos = {"natlm_team_writer", "natlm_team_reader"};
  DdsBus bus(team);
  EXPECT_FALSE(bus.usesBuiltinTransports());
}

TEST(DdsBus, MissingWriterProfileFailsNamingTopicAndProfile) {
  auto o = test::localOptions("natlm_local_shm", test::domainFor(testName()), false);
  o.topic_qos["t/x"] = TopicQos{"natlm_no_writer", "natlm_sensor_reader"};
  DdsBus bus(o);
  try {
    bus.publish("t/x", test::makeSample(0));
    FAIL() << "expected an error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("natlm_no_writer"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("t/x"), std::string::npos) << e.what();
  }
  EXPECT_THROW(bus.publish("t/cam", CameraFrame{}), std::invalid_argument);  // not a DDS type
}

TEST(DdsBus, HostileSamplesAreDroppedAndCountedGoodOnesArrive) {
  const int domain = test::domainFor(testName());
  const std::string topic = "natlm/test/hostile/" + std::to_string(domain);
  DdsBus rx(test::localOptions("natlm_local_shm", domain, true));
  DdsBus tx(test::localOptions("natlm_local_shm", domain, true));
  std::vector<HeadingLikelihood> got;
  rx.subscribe<HeadingLikelihood>(topic, [&](const HeadingLikelihood& h) {
    EXPECT_EQ(verify(h, VerifyContext{0, 0, 0, 0x3Eu}), nullptr);  // a callback only ever sees valid samples
    got.push_back(h);
  });
  tx.advertise(topic, "HeadingLikelihood");
  ASSERT_TRUE(tx.waitForMatch(topic, 1, 5000ms));
  idl::HeadingLikelihood good;
  ASSERT_TRUE(toIdl(test::makeSample(0), 0, good));
  auto send = [&](auto mutate) {
    idl::HeadingLikelihood s = good;
    mutate(s);
    tx.publishIdl(topic, s);
  };
  send([](idl::HeadingLikelihood& s) { s.p()[0] = std::nanf(""); });
  send([](idl::HeadingLikelihood& s) { s.p()[1] = -1e-3f; });
  send([](idl::HeadingLikelihood& s) { s.p().fill(0.0f); });     // sums to 0
  send([](idl::HeadingLikelihood& s) { s.player(0); });          // unknown sender
  send([](idl::HeadingLikelihood& s) { s.n_modes(5); });         // more modes than the type holds
  send([](idl::HeadingLikelihood& s) { s.stamp_us(0); });
  send([](idl::HeadingLikelihood& s) { s.camera_yaw_deg(std::numeric_limits<float>::infinity()); });
  tx.publish(topic, test::makeSample(42, 2));
  ASSERT_TRUE(pollUntil(rx, [&] { return !got.empty() && rx.stats(topic).dropped_invalid == 7; }));
  ASSERT_EQ(got.size(), 1u);
  EXPECT_TRUE(test::bitEqual(got[0], test::makeSample(42, 2)));
  EXPECT_EQ(rx.stats(topic).received, 1u);
}

TEST(DdsBus, EveryTypeCrossesAndKeepsItsValues) {
  const int domain = test::domainFor(testName());
  const std::string base = "natlm/test/types/" + std::to_string(domain) + "/";
  DdsBus rx(test::localOptions("natlm_local_shm", domain, true));
  DdsBus tx(test::localOptions("natlm_local_shm", domain, true));
  PoseHypotheses pose;
  pose.stamp_us = 5;
  pose.player = 2;
  pose.n = 2;
  pose.hypotheses[0] = PoseHypothesis{0.75f, 1.5f, -2.0f, 90.0f, {0.01f, 0.0f, 0.0f, 0.02f, 0.0f, 25.0f}};
  pose.hypotheses[1] = PoseHypothesis{0.25f, -1.5f, 2.0f, 270.0f, {0.04f, 0.0f, 0.0f, 0.04f, 0.0f, 100.0f}};
  TeamSummary summary;
  summary.stamp_us = 9;
  summary.player = 3;
  summary.x_m = 1.25f;
  ColourBands bands;
  bands.stamp_us = 11;
  bands.player = 4;
  bands.n = 1;
  bands.bands[0] = ColourBand{10.0f, 20.0f, 100.0f, 128.0f, 130.0f};
  int pose_n = 0, summary_n = 0, bands_n = 0;
  rx.subscribe<PoseHypotheses>(base + "pose", [&](const PoseHypotheses& p) {
    EXPECT_EQ(p.n, 2);
    EXPECT_EQ(p.hypotheses[1].theta_deg, 270.0f);
    EXPECT_EQ(p.hypotheses[1].cov[5], 100.0f);
    ++pose_n;
  });
  rx.subscribe<TeamSummary>(base + "summary", [&](const TeamSummary& s) {
    EXPECT_EQ(s.player, 3);
    EXPECT_FLOAT_EQ(s.x_m, 1.25f);
    ++summary_n;
  });
  rx.subscribe<ColourBands>(base + "bands", [&](const ColourBands& b) {
    EXPECT_EQ(b.n, 1);
    EXPECT_EQ(b.bands[0].v, 130.0f);
    ++bands_n;
  });
  for (const char* t : {"pose", "summary", "bands"}) {
    const std::string type = t == std::string("pose") ? "PoseHypotheses" : t == std::string("summary") ? "TeamSummary" : "ColourBands";
    tx.advertise(base + t, type);
    ASSERT_TRUE(tx.waitForMatch(base + t, 1, 5000ms)) << t;
  }
  tx.publish(base + "pose", pose);
  tx.publish(base + "summary", summary);
  tx.publish(base + "bands", bands);
  EXPECT_TRUE(pollUntil(rx, [&] { return pose_n == 1 && summary_n == 1 && bands_n == 1; }));
}

TEST(DropBus, DropsThePredictedShareAndCountsIt) {
  InProcessBus inner;
  DropBus lossy(inner, 0.3, 7);
  int got = 0;
  inner.subscribe<HeadingLikelihood>("h", [&](const HeadingLikelihood&) { ++got; });
  std::uint64_t state = 7;
  int expected = 0;
  const auto sample = test::makeSample(1);
  for (int i = 0; i < 1000; ++i) {
    lossy.publish("h", sample);
    expected += DropBus::nextDrop(state, 0.3) ? 0 : 1;
  }
  EXPECT_EQ(got, expected);
  EXPECT_EQ(lossy.stats("h").dropped_injected, static_cast<std::uint64_t>(1000 - expected));
  EXPECT_NEAR(1000 - expected, 300, 60);
}

TEST(InProcessBus, VerifiesBeforeDeliveryAndRefusesATypeClash) {
  InProcessBus bus(VerifyContext{0, 0, 0, 0x3Eu});
  int got = 0;
  bus.subscribe<HeadingLikelihood>("h", [&](const HeadingLikelihood&) { ++got; });
  auto bad = test::makeSample(1);
  bad.p[10] = std::nanf("");
  bus.publish("h", bad);
  bus.publish("h", test::makeSample(2));
  EXPECT_EQ(got, 1);
  EXPECT_EQ(bus.stats("h").dropped_invalid, 1u);
  EXPECT_THROW(bus.publish("h", PoseHypotheses{}), std::logic_error);
}
