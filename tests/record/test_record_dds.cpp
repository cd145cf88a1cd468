// natlm record over DDS on loopback: RawTap carries the bytes natlm's writers put on the wire and
// writes bytes natlm's readers verify; `natlm record` as a process writes an MCAP file that
// independent readers (@mcap/core, @foxglove/omgidl-serialization under node) decode to exactly
// what was published.
#include <gtest/gtest.h>

#include <array>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <mutex>

#include <fastdds/rtps/common/SerializedPayload.h>

#include "dds_test_support.hpp"
#include "natlm/dds/convert.hpp"
#include "natlm/dds/dds_bus.hpp"
#include "natlm/dds/idl/HeadingLikelihoodPubSubTypes.h"
#include "natlm/dds/idl/TeamSummary.h"
#include "natlm/dds/raw_tap.hpp"
#include "natlm/record/mcap_reader.hpp"
#include "record_test_support.hpp"
#include "scratch.hpp"

using namespace natlm;
using namespace std::chrono_literals;
using natlm::dds::test::domainFor;
using natlm::dds::test::makeSample;

namespace {

std::string testName() { return ::testing::UnitTest::GetInstance()->current_test_info()->name(); }

dds::RawTapOptions tapOptions(int domain) {
  dds::RawTapOptions o;
  o.profile_files = {std::string(NATLM_SOURCE_DIR) + "/config/dds/local.xml"};
  o.participant_profile = "natlm_local";
  o.domain_id = domain;
  o.reader_profile = "natlm_reliable_reader";
  o.writer_profile = "natlm_reliable_writer";
  o.reader_depth = 1000;
  return o;
}

/// The bytes Fast DDS's generated type serializes a heading likelihood to (what travels).
std::vector<std::uint8_t> wireBytes(const HeadingLikelihood& h) {
  idl::HeadingLikelihood v;
  EXPECT_TRUE(dds::toIdl(h, 0, v));
  idl::HeadingLikelihoodPubSubType type;
  eprosima::fastrtps::rtps::SerializedPayload_t payload(type.m_typeSize);
  EXPECT_TRUE(type.serialize(&v, &payload));
  return {payload.data, payload.data + payload.length};
}

PoseHypotheses makePose(int k, std::uint8_t player) {
  PoseHypotheses p;
  p.stamp_us = 2'000'000 + k;
  p.player = player;
  p.n = 2;
  p.hypotheses[0] = {0.75f,
                     1.0f + 0.01f * static_cast<float>(k),
                     -0.5f,
                     static_cast<float>(k % 360),
                     {0.01f, 0, 0, 0.02f, 0, 4.0f}};
  p.hypotheses[1] = {0.25f,
                     -1.0f - 0.01f * static_cast<float>(k),
                     0.5f,
                     static_cast<float>((k + 180) % 360),
                     {0.01f, 0, 0, 0.02f, 0, 4.0f}};
  p.status = static_cast<std::uint32_t>(k % 5);
  return p;
}

}  // namespace

TEST(RawTap, ReadsTheBytesNatlmWroteAndWritesWhatNatlmVerifies) {
  const int domain = domainFor(testName());
  auto opts = dds::test::localOptions("natlm_local", domain, true);
  dds::DdsBus bus(opts);
  dds::RawTap tap(tapOptions(domain));

  std::mutex m;
  std::vector<std::vector<std::uint8_t>> got;
  std::vector<std::int64_t> publish_ns;
  tap.subscribe("natlm/heading", "natlm::idl::HeadingLikelihood", [&](const dds::RawArrival& a) {
    std::lock_guard<std::mutex> lock(m);
    got.emplace_back(a.data, a.data + a.size);
    publish_ns.push_back(a.publish_time_ns);
    EXPECT_GE(a.receive_time_ns, a.publish_time_ns - 1'000'000'000);
  });
  bus.advertise("natlm/heading", "HeadingLikelihood");
  ASSERT_TRUE(bus.waitForMatch("natlm/heading", 1, 10s));
  constexpr int kN = 50;
  for (int k = 0; k < kN; ++k) bus.publish("natlm/heading", makeSample(k));
  ASSERT_TRUE(bus.waitForAcknowledgments("natlm/heading", 10s));
  for (int i = 0; i < 500; ++i) {
    {
      std::lock_guard<std::mutex> lock(m);
      if (got.size() >= kN) break;
    }
    std::this_thread::sleep_for(10ms);
  }
  std::vector<std::vector<std::uint8_t>> recorded;
  {
    std::lock_guard<std::mutex> lock(m);  // (not held below: a write may deliver into this process)
    recorded = got;
    ASSERT_EQ(got.size(), static_cast<std::size_t>(kN));
    for (int k = 0; k < kN; ++k) {
      EXPECT_EQ(got[static_cast<std::size_t>(k)], wireBytes(makeSample(k))) << k;
      EXPECT_GT(publish_ns[static_cast<std::size_t>(k)], 0);
    }
  }

  // The other way: the recorded bytes published again reach a DdsBus reader, verified, bit for bit.
  const int domain2 = domainFor(testName() + "-replay");
  dds::DdsBus reader(dds::test::localOptions("natlm_local", domain2, true));
  std::vector<HeadingLikelihood> back;
  reader.subscribe<HeadingLikelihood>("natlm/heading",
                                      [&](const HeadingLikelihood& h) { back.push_back(h); });
  dds::RawTap writer(tapOptions(domain2));
  writer.advertise("natlm/heading", "natlm::idl::HeadingLikelihood");
  ASSERT_TRUE(writer.waitForMatch("natlm/heading", 1, 10s));
  const std::uint8_t garbage[8] = {0, 1, 0, 0, 1, 2, 3, 4};  // a header and 4 bytes: no heading likelihood
  EXPECT_FALSE(writer.write("natlm/heading", garbage, sizeof garbage));
  for (const auto& b : recorded) ASSERT_TRUE(writer.write("natlm/heading", b.data(), b.size()));
  for (int i = 0; i < 500 && back.size() < kN; ++i) {
    reader.waitForData(20ms);
    reader.poll();
  }
  ASSERT_EQ(back.size(), static_cast<std::size_t>(kN));
  for (int k = 0; k < kN; ++k)
    EXPECT_TRUE(dds::test::bitEqual(back[static_cast<std::size_t>(k)], makeSample(k))) << k;
  EXPECT_EQ(reader.stats("natlm/heading").dropped_invalid, 0u);
  EXPECT_THROW(writer.write("natlm/pose", garbage, sizeof garbage), std::logic_error);
  EXPECT_THROW(tap.subscribe("natlm/x", "natlm::idl::Nothing", {}), std::invalid_argument);
}

TEST(RecordCommand, ItsFileIsReadByIndependentReadersWithEveryCountAndField) {
  natlm::testsupport::ScratchDir dir;
  const int domain = domainFor(testName());
  const std::string out = dir.file("match.mcap");
  record::test::Child rec(
      NATLM_EXE,
      {"record", "--out", out, "--domain", std::to_string(domain), "--topic", "natlm/heading", "--topic",
       "natlm/pose", "--topic", "natlm/team/summary", "--reader-profile", "natlm_reliable_reader", "--depth",
       "1000", "--profile-file", std::string(NATLM_SOURCE_DIR) + "/config/dds/local.xml", "--quiet"},
      dir.file("record.log"));
  ASSERT_TRUE(rec.waitFor("natlm record: recording 3 topic(s)", 20s)) << rec.output();

  auto opts = dds::test::localOptions("natlm_local", domain, true);
  dds::DdsBus bus(opts);
  for (const char* t : {"natlm/heading", "natlm/pose", "natlm/team/summary"})
    bus.advertise(t, std::string(t) == "natlm/heading" ? "HeadingLikelihood"
                     : std::string(t) == "natlm/pose"  ? "PoseHypotheses"
                                                       : "TeamSummary");
  for (const char* t : {"natlm/heading", "natlm/pose", "natlm/team/summary"})
    ASSERT_TRUE(bus.waitForMatch(t, 1, 20s)) << t;

  constexpr int kHeadings = 40, kPoses = 30, kSummaries = 5;
  std::ostringstream expected;
  expected << "{\"counts\":{\"natlm/heading 1\":" << kHeadings << ",\"natlm/heading 2\":" << kHeadings
           << ",\"natlm/pose 3\":" << kPoses << ",\"natlm/team/summary 4\":" << kSummaries
           << "},\"messages\":[";
  const auto floats = [](const auto& v, std::size_t n) {
    std::ostringstream s;
    s.precision(9);
    s << "[";
    for (std::size_t i = 0; i < n; ++i) s << (i ? "," : "") << +v[i];  // (+: octets as numbers)
    return s.str() + "]";
  };
  bool first = true;
  for (int k = 0; k < kHeadings; ++k)
    for (const std::uint8_t player : {std::uint8_t{1}, std::uint8_t{2}}) {
      HeadingLikelihood h = makeSample(k, player);
      bus.publish("natlm/heading", h);
      std::ostringstream e;
      e.precision(9);
      e << (first ? "" : ",") << "{\"topic\":\"natlm/heading\",\"player\":" << int(player)
        << ",\"index\":" << k << ",\"fields\":{\"stamp_us\":" << h.stamp_us
        << ",\"confidence\":" << h.confidence << ",\"camera_yaw_deg\":" << h.camera_yaw_deg
        << ",\"n_modes\":" << h.n_modes << ",\"p\":" << floats(h.p, 360) << "}}";
      expected << e.str();
      first = false;
    }
  for (int k = 0; k < kPoses; ++k) {
    const PoseHypotheses p = makePose(k, 3);
    bus.publish("natlm/pose", p);
    expected << ",{\"topic\":\"natlm/pose\",\"player\":3,\"index\":" << k
             << ",\"fields\":{\"stamp_us\":" << p.stamp_us << ",\"n_hypotheses\":2,\"status\":" << p.status
             << "}}";
  }
  for (int k = 0; k < kSummaries; ++k) {
    idl::TeamSummary s;
    s.team(0);
    s.player(4);
    std::array<std::uint8_t, 72> payload{};
    for (std::size_t i = 0; i < payload.size(); ++i)
      payload[i] = static_cast<std::uint8_t>(k * 7 + static_cast<int>(i));
    s.payload(payload);
    bus.publishIdl("natlm/team/summary", s);
    expected << ",{\"topic\":\"natlm/team/summary\",\"player\":4,\"index\":" << k
             << ",\"fields\":{\"payload\":" << floats(payload, payload.size()) << "}}";
  }
  expected << "]}";
  for (const char* t : {"natlm/heading", "natlm/pose", "natlm/team/summary"})
    ASSERT_TRUE(bus.waitForAcknowledgments(t, 20s)) << t;
  rec.signal(SIGINT);
  ASSERT_EQ(rec.wait(30s), 0) << rec.output();
  EXPECT_NE(rec.output().find("messages on 4 channel(s)"), std::string::npos) << rec.output();
  EXPECT_NE(rec.output().find("dropped 0 (queue full)"), std::string::npos) << rec.output();

  // natlm's own reader first.
  const record::McapLog log = record::loadMcap(out);
  ASSERT_TRUE(log.complete) << log.error;
  EXPECT_EQ(log.messages.size(), static_cast<std::size_t>(2 * kHeadings + kPoses + kSummaries));
  EXPECT_FALSE(std::filesystem::exists(out + ".part"));

  // Then the independent readers.
  const std::string expected_file = dir.write("expected.json", expected.str());
  const std::string check = std::string(NATLM_SOURCE_DIR) + "/tools/mcap-check";
  ASSERT_TRUE(std::filesystem::exists(check + "/node_modules/@mcap/core"))
      << check << ": its npm packages are missing (scripts/setup.sh runs npm ci there)";
  std::string output;
  const int rc = record::test::runCommand(
      std::string(NATLM_NODE) + " " + check + "/check.mjs " + out + " " + expected_file, output);
  const std::string tail = output.size() > 3000 ? output.substr(output.size() - 3000) : output;
  EXPECT_EQ(rc, 0) << tail;
  EXPECT_NE(output.find("\"natlm/heading 2\":40"), std::string::npos) << tail;
  EXPECT_NE(output.find("\"fields_compared\":" + std::to_string(2 * kHeadings * 5 + kPoses * 3 + kSummaries)),
            std::string::npos)
      << tail;
  std::cout << output;
}
