// natlm's MCAP writer and reader: a round trip, a file cut at every byte, corrupted lengths, chunked
// files refused, the .part file of an unfinished log, and the recorder's bounded queue.
#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include "natlm/record/mcap_reader.hpp"
#include "natlm/record/mcap_writer.hpp"
#include "natlm/record/recorder.hpp"
#include "scratch.hpp"

using namespace natlm::record;
namespace fs = std::filesystem;

namespace {

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

/// A sample as natlm's types start: CDR little-endian encapsulation, team, player, then payload.
std::vector<std::uint8_t> sample(std::uint8_t team, std::uint8_t player, int k, std::size_t size = 64) {
  std::vector<std::uint8_t> b(size);
  b[0] = 0x00;
  b[1] = 0x01;
  b[4] = team;
  b[5] = player;
  for (std::size_t i = 6; i < size; ++i) b[i] = static_cast<std::uint8_t>(k * 31 + static_cast<int>(i));
  return b;
}

/// Writes 2 schemas, 3 channels and `n` messages; returns the finished file's path.
std::string writeSmall(const natlm::testsupport::ScratchDir& dir, int n) {
  const std::string path = dir.file("small.mcap");
  McapWriter w(path, "natlm-test");
  const auto s1 = w.addSchema("natlm::idl::HeadingLikelihood", "omgidl", "module natlm { };");
  const auto s2 = w.addSchema("natlm::idl::PoseHypotheses", "omgidl", "module natlm { module idl { }; };");
  const auto c1 = w.addChannel(s1, "natlm/heading", "cdr", {{"domain", "42"}, {"player", "1"}});
  const auto c2 = w.addChannel(s2, "natlm/pose", "cdr", {{"domain", "42"}});
  const auto c3 = w.addChannel(s1, "natlm/heading", "cdr", {{"domain", "44"}, {"player", "2"}});
  EXPECT_EQ(c1, 1);
  EXPECT_EQ(c3, 3);
  for (int k = 0; k < n; ++k) {
    const auto b = sample(0, 1, k, static_cast<std::size_t>(16 + k));
    const std::uint16_t ch = k % 3 == 0 ? c1 : (k % 3 == 1 ? c2 : c3);
    w.addMessage(ch, static_cast<std::uint32_t>(k), 1000u + static_cast<std::uint64_t>(k),
                 500u + static_cast<std::uint64_t>(k), b.data(), b.size());
  }
  w.finish();
  return path;
}

}  // namespace

TEST(McapIo, RoundTripKeepsEveryRecordAndField) {
  natlm::testsupport::ScratchDir dir;
  const std::string path = writeSmall(dir, 30);
  EXPECT_FALSE(fs::exists(path + ".part"));
  const McapLog log = loadMcap(path);
  EXPECT_TRUE(log.complete) << log.error;
  EXPECT_TRUE(log.error.empty()) << log.error;
  ASSERT_EQ(log.schemas.size(), 2u);
  ASSERT_EQ(log.channels.size(), 3u);
  EXPECT_EQ(log.schemas[1].name, "natlm::idl::PoseHypotheses");
  EXPECT_EQ(log.schemas[1].data, "module natlm { module idl { }; };");
  EXPECT_EQ(log.channels[2].topic, "natlm/heading");
  EXPECT_EQ(log.channels[2].meta("domain"), "44");
  EXPECT_EQ(log.channels[2].meta("player"), "2");
  EXPECT_EQ(log.channels[1].meta("player", "none"), "none");
  ASSERT_EQ(log.messages.size(), 30u);
  for (int k = 0; k < 30; ++k) {
    const auto& m = log.messages[static_cast<std::size_t>(k)];
    EXPECT_EQ(m.sequence, static_cast<std::uint32_t>(k));
    EXPECT_EQ(m.log_time_ns, 1000u + static_cast<std::uint64_t>(k));
    EXPECT_EQ(m.publish_time_ns, 500u + static_cast<std::uint64_t>(k));
    EXPECT_EQ(m.channel_id, k % 3 + 1);
    const auto want = sample(0, 1, k, static_cast<std::size_t>(16 + k));
    const auto got = log.data(m);
    ASSERT_EQ(got.size(), want.size());
    EXPECT_EQ(std::memcmp(got.data(), want.data(), want.size()), 0);
  }
}

TEST(McapIo, CutAtEveryByteKeepsWhatWasComplete) {
  natlm::testsupport::ScratchDir dir;
  const std::string full = slurp(writeSmall(dir, 12));
  const McapLog whole = parseMcap(full, "whole");
  ASSERT_TRUE(whole.complete);
  // Where each message record ends: a prefix holds a message iff it holds its whole record.
  std::vector<std::uint64_t> ends;
  for (const auto& m : whole.messages) ends.push_back(m.data_offset + m.size);
  for (std::size_t cut = 0; cut < full.size(); ++cut) {
    const McapLog log = parseMcap(full.substr(0, cut), "cut.mcap");
    ASSERT_FALSE(log.complete) << cut;
    ASSERT_FALSE(log.error.empty()) << cut;
    EXPECT_EQ(log.error.rfind("cut.mcap: offset ", 0), 0u) << log.error;
    EXPECT_LE(log.error_offset, cut);
    std::size_t expect = 0;
    for (auto e : ends) expect += e <= cut ? 1 : 0;
    ASSERT_EQ(log.messages.size(), expect) << "cut at " << cut << ": " << log.error;
    for (std::size_t i = 0; i < log.messages.size(); ++i) {
      const auto a = log.data(log.messages[i]);
      const auto b = whole.data(whole.messages[i]);
      ASSERT_TRUE(a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size()) == 0) << cut;
    }
  }
}

TEST(McapIo, CorruptedLengthOrOpcodeNamesTheOffset) {
  natlm::testsupport::ScratchDir dir;
  const std::string full = slurp(writeSmall(dir, 6));
  const McapLog whole = parseMcap(full, "x");
  // The third message's record starts 22 content bytes (channel, sequence, two times) and 9 header bytes
  // before its data.
  const auto& m = whole.messages[2];
  const std::uint64_t record =
      m.data_offset - 22 - 9;  // u16 + u32 + u64 + u64 = 22 content bytes before the data
  ASSERT_EQ(static_cast<std::uint8_t>(full[record]), 0x05);

  std::string huge = full;
  const std::uint64_t len = 1ull << 40;
  std::memcpy(huge.data() + record + 1, &len, 8);
  McapLog a = parseMcap(huge, "huge.mcap");
  EXPECT_EQ(a.messages.size(), 2u);
  EXPECT_EQ(a.error_offset, record);
  EXPECT_NE(a.error.find("huge.mcap: offset " + std::to_string(record) + ": truncated record"),
            std::string::npos)
      << a.error;

  std::string unknown_channel = full;
  unknown_channel[record + 9] = 99;
  McapLog b = parseMcap(unknown_channel, "ch.mcap");
  EXPECT_EQ(b.messages.size(), 2u);
  EXPECT_NE(b.error.find("unknown channel 99"), std::string::npos) << b.error;

  std::string chunk = full;
  chunk[record] = 0x06;
  McapLog c = parseMcap(chunk, "chunk.mcap");
  EXPECT_EQ(c.messages.size(), 2u);
  EXPECT_NE(c.error.find("Chunk records are not read"), std::string::npos) << c.error;

  McapLog d = parseMcap("not an mcap file", "text.txt");
  EXPECT_EQ(d.error, "text.txt: offset 0: not an MCAP file (no magic)");
  EXPECT_THROW(loadMcap(dir.file("missing.mcap")), std::runtime_error);
}

TEST(McapIo, AnUnfinishedLogLeavesAReadablePartFile) {
  natlm::testsupport::ScratchDir dir;
  const std::string path = dir.file("crash.mcap");
  {
    McapWriter w(path);
    const auto s = w.addSchema("T", "omgidl", "struct T { octet a; };");
    const auto c = w.addChannel(s, "t", "cdr", {});
    const auto b = sample(1, 2, 3);
    for (int k = 0; k < 5; ++k) w.addMessage(c, static_cast<std::uint32_t>(k), 10, 10, b.data(), b.size());
    w.flush();
    w.addMessage(c, 5, 10, 10, b.data(), b.size());  // buffered, not flushed: lost like in a crash
  }
  EXPECT_FALSE(fs::exists(path));
  ASSERT_TRUE(fs::exists(path + ".part"));
  const McapLog log = loadMcap(path + ".part");
  EXPECT_FALSE(log.complete);
  EXPECT_EQ(log.messages.size(), 6u);  // the destructor flushes whole records
  EXPECT_NE(log.error.find("ends without Footer"), std::string::npos) << log.error;
}

TEST(McapIo, RecorderWritesAChannelPerTopicDomainAndSender) {
  natlm::testsupport::ScratchDir dir;
  const std::string path = dir.file("rec.mcap");
  Recorder r(path, 1024);
  const int heading = r.addTopic({"natlm/heading", "natlm::idl::HeadingLikelihood"});
  const int pose = r.addTopic({"natlm/pose", "natlm::idl::PoseHypotheses"});
  EXPECT_THROW(r.addTopic({"x", "natlm::idl::Nothing"}), std::invalid_argument);
  for (int k = 0; k < 40; ++k) {
    const auto b = sample(0, static_cast<std::uint8_t>(1 + k % 2), k);
    ASSERT_TRUE(
        r.push(k % 4 < 2 ? heading : pose, 42 + (k % 3 == 0 ? 2 : 0), b.data(), b.size(), 100 + k, 200 + k));
    if (k % 8 == 0) std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  const std::uint8_t tiny[3] = {0, 1, 0};
  EXPECT_FALSE(r.push(heading, 42, tiny, sizeof tiny, 1, 1));
  r.finish();
  const auto s = r.stats();
  EXPECT_EQ(s.received, 41u);
  EXPECT_EQ(s.written, 40u);
  EXPECT_EQ(s.dropped_malformed, 1u);
  EXPECT_EQ(s.dropped_queue_full, 0u);
  const McapLog log = loadMcap(path);
  ASSERT_TRUE(log.complete) << log.error;
  EXPECT_EQ(log.messages.size(), 40u);
  EXPECT_EQ(log.schemas.size(), 2u);
  // (topic, domain, player): heading/pose x 42/44 x player 1/2, each seen.
  EXPECT_EQ(log.channels.size(), s.channels);
  EXPECT_EQ(log.channels.size(), 8u);
  for (const auto& c : log.channels) {
    EXPECT_EQ(c.message_encoding, "cdr");
    EXPECT_EQ(log.schema(c.schema_id)->encoding, "omgidl");
    EXPECT_NE(log.schema(c.schema_id)->data.find("struct"), std::string::npos);
  }
  std::map<std::uint16_t, std::uint32_t> next;
  for (const auto& m : log.messages) {
    EXPECT_EQ(m.sequence, next[m.channel_id]++);  // per channel, in order
    const auto d = log.data(m);
    EXPECT_EQ(std::to_string(d[5]), log.channel(m.channel_id)->meta("player"));
    EXPECT_EQ(m.log_time_ns, m.publish_time_ns + 100);
  }
}

TEST(McapIo, AFullQueueDropsAndCountsInsteadOfWaiting) {
  natlm::testsupport::ScratchDir dir;
  Recorder r(dir.file("q.mcap"), 2);
  const int t = r.addTopic({"natlm/heading", "natlm::idl::HeadingLikelihood"});
  const auto b = sample(0, 1, 0, 1500);
  int accepted = 0;
  for (int k = 0; k < 20000; ++k) accepted += r.push(t, 42, b.data(), b.size(), 1, 1) ? 1 : 0;
  r.finish();
  const auto s = r.stats();
  EXPECT_EQ(s.received, 20000u);
  EXPECT_EQ(s.written, static_cast<std::uint64_t>(accepted));
  EXPECT_EQ(s.written + s.dropped_queue_full, s.received);
  EXPECT_GT(s.dropped_queue_full, 0u);  // two slots cannot keep up with a tight loop of 20000
  EXPECT_EQ(loadMcap(dir.file("q.mcap")).messages.size(), s.written);
}

TEST(TopicCatalog, ResolvesTopicsTypesAndDomains) {
  EXPECT_EQ(resolveTopic("natlm/pose").idl_type, "natlm::idl::PoseHypotheses");
  EXPECT_EQ(resolveTopic("natlm/heading_echo=HeadingLikelihood").idl_type, "natlm::idl::HeadingLikelihood");
  EXPECT_EQ(resolveTopic("x=natlm::idl::TeamPayload").topic, "x");
  EXPECT_THROW(resolveTopic("natlm/nothing"), std::invalid_argument);
  EXPECT_THROW(resolveTopic("x=Nothing"), std::invalid_argument);
  EXPECT_THROW(resolveTopic("=HeadingLikelihood"), std::invalid_argument);
  EXPECT_NE(idlText("natlm::idl::HeadingLikelihood").find("float p[360];"), std::string::npos);
  EXPECT_NE(idlText("natlm::idl::TeamPayload").find("octet payload[128];"), std::string::npos);
  EXPECT_EQ(parseDomainSpec("42", "natlm_local"), std::make_pair(42, std::string("natlm_local")));
  EXPECT_EQ(parseDomainSpec("43:natlm_local_shm", "natlm_local"),
            std::make_pair(43, std::string("natlm_local_shm")));
  for (const char* bad : {"", "x", "233", "-1", "42:", "4 2", "42x"})
    EXPECT_THROW(parseDomainSpec(bad, "p"), std::invalid_argument) << bad;
}
