// DdsBus in one process: profile handling, the loopback rule (builtin transports, UDP without a
// loopback allowlist), QoS that other programs' endpoints match (and the mismatches that are
// reported), verification and drop counting. (Two-process exchange is in test_dds_processes.cpp.)
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <thread>
#include <vector>

#include "dds_test_support.hpp"
#include "natlm/core/config.hpp"
#include "natlm/dds/convert.hpp"
#include "natlm/dds/drop_bus.hpp"
#include "natlm/dds/team_payload_link.hpp"
#include "refusals.hpp"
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
    natlm::testsupport::noteRefusal(e.what());
    EXPECT_NE(std::string(e.what()).find("/nonexistent/natlm_profiles.xml"), std::string::npos) << e.what();
  }
}

TEST(DdsBus, UnknownParticipantProfileFailsNamingIt) {
  auto o = test::localOptions("natlm_no_such_profile", test::domainFor(testName()), false);
  try {
    DdsBus bus(o);
    FAIL() << "expected an error";
  } catch (const std::runtime_error& e) {
    natlm::testsupport::noteRefusal(e.what());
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
    natlm::testsupport::noteRefusal(e.what());
    EXPECT_NE(std::string(e.what()).find("builtin transports"), std::string::npos) << e.what();
  }
  std::filesystem::remove_all(dir);
}

namespace {

/// A scratch profile file with `body` inside <profiles>; removed with the object.
struct ScratchProfiles {
  std::filesystem::path dir;
  std::string file;
  explicit ScratchProfiles(const std::string& body) {
    dir = std::filesystem::temp_directory_path() /
          ("natlm_dds_" + testName() + "_" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir);
    file = (dir / "profiles.xml").string();
    std::ofstream(file) << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
                        << "<dds xmlns=\"http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles\"><profiles>\n"
                        << body << "\n</profiles></dds>\n";
  }
  ~ScratchProfiles() { std::filesystem::remove_all(dir); }
};

std::string errorOf(const DdsBusOptions& o) {
  try {
    DdsBus bus(o);
  } catch (const std::runtime_error& e) {
    natlm::testsupport::noteRefusal(e.what());
    return e.what();
  }
  return "<no error>";
}

}  // namespace

TEST(DdsBus, RefusesAUdpTransportThatCouldLeaveThisHost) {
  // useBuiltinTransports false is not enough: a UDPv4 transport without an interface allowlist binds
  // (and sends discovery on) every interface, one whose allowlist names another address too.
  const ScratchProfiles xml(R"(
<transport_descriptors>
  <transport_descriptor><transport_id>open_udp</transport_id><type>UDPv4</type></transport_descriptor>
  <transport_descriptor><transport_id>lan_udp</transport_id><type>UDPv4</type>
    <interfaceWhiteList><address>127.0.0.1</address><address>10.0.0.7</address></interfaceWhiteList>
  </transport_descriptor>
</transport_descriptors>
<participant profile_name="natlm_test_open_udp"><rtps><useBuiltinTransports>false</useBuiltinTransports>
  <userTransports><transport_id>open_udp</transport_id></userTransports></rtps></participant>
<participant profile_name="natlm_test_lan_udp"><rtps><useBuiltinTransports>false</useBuiltinTransports>
  <userTransports><transport_id>lan_udp</transport_id></userTransports></rtps></participant>)");
  auto o = test::localOptions("natlm_test_open_udp", test::domainFor(testName()), false);
  o.profile_files = {xml.file};
  std::string e = errorOf(o);
  EXPECT_NE(e.find("'natlm_test_open_udp'"), std::string::npos) << e;
  EXPECT_NE(e.find("UDPv4 transport without an interface allowlist"), std::string::npos) << e;
  o.allow_network_profile = "natlm_team";  // allowing another profile changes nothing
  EXPECT_NE(errorOf(o).find("without an interface allowlist"), std::string::npos);
  o.participant_profile = "natlm_test_lan_udp";
  e = errorOf(o);
  EXPECT_NE(e.find("'natlm_test_lan_udp'"), std::string::npos) << e;
  EXPECT_NE(e.find("names '10.0.0.7', not a loopback address"), std::string::npos) << e;
  // The team's byte channel obeys the same rule.
  TeamPayloadLinkOptions t;
  t.profile_files = {xml.file};
  t.participant_profile = "natlm_test_open_udp";
  t.domain_id = o.domain_id;
  try {
    TeamPayloadLink link(t);
    FAIL() << "a UDP transport without an allowlist was accepted";
  } catch (const std::runtime_error& err) {
    EXPECT_NE(std::string(err.what()).find("'natlm_test_open_udp'"), std::string::npos) << err.what();
  }
}

TEST(DdsBus, ProjectProfilesStayOffTheBuiltinTransports) {
  const int domain = test::domainFor(testName());
  for (const char* profile : {"natlm_local", "natlm_local_shm", "natlm_local_udp"}) {
    DdsBus bus(test::localOptions(profile, domain, false));
    EXPECT_FALSE(bus.usesBuiltinTransports()) << profile;
  }
  DdsBusOptions team = test::localOptions("natlm_team", domain, false);
  team.profile_files = {std::string(NATLM_SOURCE_DIR) + "/config/dds/team.xml"};
  team.default_qos = {"natlm_team_writer", "natlm_team_reader"};
  DdsBus bus(team);
  EXPECT_FALSE(bus.usesBuiltinTransports());
}

namespace {

// Endpoints as another program would make them: Fast DDS's defaults but for the one policy named.
const char* kStockEndpoints = R"(
<data_writer profile_name="stock_writer"><qos><reliability><kind>BEST_EFFORT</kind></reliability></qos></data_writer>
<data_reader profile_name="stock_reliable_reader"><qos><reliability><kind>RELIABLE</kind></reliability></qos></data_reader>
<data_reader profile_name="stock_deadline_reader"><qos><deadline><period><sec>0</sec><nanosec>10000000</nanosec></period></deadline></qos></data_reader>)";

/// tx writes on `topic` with `writer`, rx reads with `reader`: whether a sample crosses in 3 s.
bool crosses(const std::string& topic, const std::string& writer, const std::string& reader,
             const std::string& file, std::vector<std::string>* tx_mismatches = nullptr,
             std::vector<std::string>* rx_mismatches = nullptr,
             std::chrono::milliseconds match_timeout = 3000ms) {
  const int domain = test::domainFor(testName());
  auto to = test::localOptions("natlm_local_shm", domain, false);
  to.profile_files.push_back(file);
  to.default_qos = {writer, "natlm_sensor_reader"};
  auto ro = to;
  ro.default_qos = {"natlm_sensor_writer", reader};
  DdsBus tx(to), rx(ro);
  int got = 0;
  rx.subscribe<HeadingLikelihood>(topic, [&](const HeadingLikelihood&) { ++got; });
  tx.advertise(topic, "HeadingLikelihood");
  const bool matched = tx.waitForMatch(topic, 1, match_timeout);
  const auto end = std::chrono::steady_clock::now() + (matched ? 3000ms : 300ms);
  for (int k = 0; got == 0 && std::chrono::steady_clock::now() < end; ++k) {
    tx.publish(topic, test::makeSample(k));
    rx.waitForData(20ms);
    rx.poll();
  }
  if (tx_mismatches) *tx_mismatches = tx.qosMismatches();
  if (rx_mismatches) *rx_mismatches = rx.qosMismatches();
  return got > 0;
}

}  // namespace

TEST(DdsBus, OtherProgramsEndpointsMatchBothWays) {
  const ScratchProfiles xml(kStockEndpoints);
  // natlm's writers offer reliable and a finite deadline: a reliable reader matches (before: best
  // effort, Fast DDS policy 11, incompatible).
  std::vector<std::string> txm, rxm;
  EXPECT_TRUE(crosses("natlm/heading", "natlm_sensor_writer", "stock_reliable_reader", xml.file, &txm, &rxm));
  EXPECT_TRUE(txm.empty() && rxm.empty());
  // natlm's readers ask for no deadline: a writer that offers none (infinite) matches (before: a
  // 66 ms deadline, policy 4).
  EXPECT_TRUE(crosses("natlm/heading", "stock_writer", "natlm_sensor_reader", xml.file, &txm, &rxm));
  EXPECT_TRUE(txm.empty() && rxm.empty());
  // The pose and team profiles the same way.
  EXPECT_TRUE(crosses("natlm/pose", "natlm_state_writer", "stock_reliable_reader", xml.file));
  EXPECT_TRUE(crosses("natlm/pose", "stock_writer", "natlm_state_reader", xml.file));
}

TEST(DdsBus, AQosMismatchIsReportedOnceWithThePolicyAndTopic) {
  // A reader asking for a 10 ms deadline cannot match a writer offering 66 ms: both sides say so.
  const ScratchProfiles xml(kStockEndpoints);
  std::vector<std::string> txm, rxm;
  EXPECT_FALSE(
      crosses("natlm/heading", "natlm_sensor_writer", "stock_deadline_reader", xml.file, &txm, &rxm, 1000ms));
  ASSERT_EQ(txm.size(), 1u);
  EXPECT_NE(txm[0].find("topic 'natlm/heading'"), std::string::npos) << txm[0];
  EXPECT_NE(txm[0].find("DEADLINE (Fast DDS policy 4)"), std::string::npos) << txm[0];
  EXPECT_NE(txm[0].find("a remote reader requests"), std::string::npos) << txm[0];
  ASSERT_EQ(rxm.size(), 1u);
  EXPECT_NE(rxm[0].find("this reader requests a DEADLINE"), std::string::npos) << rxm[0];
  // A best-effort writer and a reliable reader: RELIABILITY (policy 11).
  EXPECT_FALSE(
      crosses("natlm/heading", "stock_writer", "stock_reliable_reader", xml.file, &txm, &rxm, 1000ms));
  ASSERT_EQ(rxm.size(), 1u);
  EXPECT_NE(rxm[0].find("RELIABILITY (Fast DDS policy 11)"), std::string::npos) << rxm[0];
}

TEST(DdsBus, StalenessIsTheReceiversMeasure) {
  // No deadline on the reader: stale_after_ms counts the periods without a new sample instead.
  const int domain = test::domainFor(testName());
  const std::string topic = "natlm/test/stale/" + std::to_string(domain);
  auto o = test::localOptions("natlm_local_shm", domain, false);
  o.default_qos.stale_after_ms = 50.0;
  DdsBus rx(o), tx(o);
  int got = 0;
  rx.subscribe<HeadingLikelihood>(topic, [&](const HeadingLikelihood&) { ++got; });
  tx.advertise(topic, "HeadingLikelihood");
  ASSERT_TRUE(tx.waitForMatch(topic, 1, 5000ms));
  std::this_thread::sleep_for(120ms);
  rx.poll();
  EXPECT_EQ(rx.stats(topic).deadline_missed, 0u);  // nothing counts before the first sample
  ASSERT_TRUE(pollUntil(rx, [&] {
    if (got == 0) tx.publish(topic, test::makeSample(0));
    return got > 0;
  }));
  EXPECT_EQ(rx.stats(topic).deadline_missed, 0u);
  std::this_thread::sleep_for(230ms);  // four periods and a bit without a sample
  rx.poll();
  const auto missed = rx.stats(topic).deadline_missed;
  EXPECT_GE(missed, 4u);
  EXPECT_LE(missed, 6u);
  rx.poll();
  EXPECT_EQ(rx.stats(topic).deadline_missed, missed);  // each period once
}

TEST(DdsBus, MissingWriterProfileFailsNamingTopicAndProfile) {
  auto o = test::localOptions("natlm_local_shm", test::domainFor(testName()), false);
  o.topic_qos["t/x"] = TopicQos{"natlm_no_writer", "natlm_sensor_reader"};
  DdsBus bus(o);
  try {
    bus.publish("t/x", test::makeSample(0));
    FAIL() << "expected an error";
  } catch (const std::runtime_error& e) {
    natlm::testsupport::noteRefusal(e.what());
    EXPECT_NE(std::string(e.what()).find("natlm_no_writer"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("t/x"), std::string::npos) << e.what();
  }
  const int x = 0;
  EXPECT_THROW(bus.publishErased("t/x2", "NoSuchType", &x), std::invalid_argument);  // not a DDS type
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
  send([](idl::HeadingLikelihood& s) { s.p().fill(0.0f); });  // sums to 0
  send([](idl::HeadingLikelihood& s) { s.player(0); });       // unknown sender
  send([](idl::HeadingLikelihood& s) { s.n_modes(5); });      // more modes than the type holds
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
    const std::string type = t == std::string("pose")      ? "PoseHypotheses"
                             : t == std::string("summary") ? "TeamSummary"
                                                           : "ColourBands";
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

// Simulated loss as a key of the bus's config: a DdsBus drops the share drop_rate of what it
// publishes, in DropBus's seeded pattern, and counts it; a rate outside 0..1 is refused naming it.
TEST(DdsBus, DropRateDropsThePredictedSamplesAndCountsThem) {
  const int domain = test::domainFor(testName());
  const std::string topic = "natlm/test/drop/" + std::to_string(domain);
  auto o = test::localOptions("natlm_local_shm", domain, false);
  o.drop_rate = 0.3;
  o.drop_seed = 11;
  DdsBus tx(o);
  std::uint64_t state = 11;
  std::uint64_t expected_drops = 0;
  for (int i = 0; i < 200; ++i) {
    tx.publish(topic, test::makeSample(i));
    expected_drops += DropBus::nextDrop(state, 0.3) ? 1 : 0;
  }
  EXPECT_EQ(tx.stats(topic).dropped_injected, expected_drops);
  EXPECT_EQ(tx.stats(topic).published, 200u - expected_drops);
  EXPECT_NEAR(static_cast<double>(expected_drops), 60.0, 20.0);
  const std::string yaml =
      "profile_files: []\nparticipant_profile: p\ndomain_id: 1\nwriter_profile: w\nreader_profile: r\n"
      "known_players: []\ncheck_stamp_age: 0\nallow_builtin_transports: 0\n";
  EXPECT_EQ(DdsBusOptions::fromConfig(Config::fromString(yaml + "drop_rate: 0.25\n"), ".").drop_rate, 0.25);
  EXPECT_EQ(DdsBusOptions::fromConfig(Config::fromString(yaml), ".").drop_rate, 0.0);
  try {
    (void)DdsBusOptions::fromConfig(Config::fromString(yaml + "drop_rate: 1.5\n", "bus.yml"), ".");
    ADD_FAILURE() << "drop_rate 1.5 accepted";
  } catch (const ConfigError& e) {
    natlm::testsupport::noteRefusal(e.what());
    EXPECT_NE(std::string(e.what()).find("drop_rate"), std::string::npos) << e.what();
  }
}
