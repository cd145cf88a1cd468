#pragma once
// For the replay tests: the messages of a log by their samples' stamps, and natlm record's
// arguments for one domain over the project's profiles.
#include <cstdint>
#include <cstring>
#include <map>
#include <span>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include <chrono>
#include <thread>

#include "natlm/record/mcap_reader.hpp"
#include "record_test_support.hpp"

namespace natlm::record::test {

/// A sample's stamp from its CDR bytes: the 4-byte header, the team and player keys, then the
/// stamp aligned to 8 (every natlm type).
inline std::int64_t stampOf(std::span<const std::uint8_t> b) {
  std::int64_t v = 0;
  if (b.size() >= 20) std::memcpy(&v, b.data() + 12, 8);
  return v;
}

/// stamp -> bytes of every message on `topic`.
inline std::map<std::int64_t, std::string> byStamp(const McapLog& log, const std::string& topic) {
  std::map<std::int64_t, std::string> out;
  for (const auto& m : log.messages)
    if (log.channel(m.channel_id)->topic == topic) {
      const auto d = log.data(m);
      out[stampOf(d)] = std::string(reinterpret_cast<const char*>(d.data()), d.size());
    }
  return out;
}

/// `natlm record` of `topics` on `domain` into `out`, quiet, over config/dds/local.xml.
inline std::vector<std::string> recordArgs(const std::string& out, int domain,
                                           const std::vector<std::string>& topics) {
  std::vector<std::string> a = {"record",
                                "--out",
                                out,
                                "--domain",
                                std::to_string(domain),
                                "--profile-file",
                                std::string(NATLM_SOURCE_DIR) + "/config/dds/local.xml",
                                "--quiet"};
  for (const auto& t : topics) a.insert(a.end(), {"--topic", t});
  return a;
}

/// How many of a rerun's outputs (stamp -> bytes) equal the recorded output of the same stamp; a
/// rerun output whose stamp no replayed input had, or that differs from the recorded one, fails.
inline int matchedOutputs(const std::map<std::int64_t, std::string>& replayed_inputs,
                          const std::map<std::int64_t, std::string>& recorded_outputs,
                          const std::map<std::int64_t, std::string>& rerun_outputs) {
  int matched = 0;
  for (const auto& [stamp, bytes] : rerun_outputs) {
    EXPECT_TRUE(replayed_inputs.count(stamp)) << "an output of an input that was not replayed: " << stamp;
    if (const auto it = recorded_outputs.find(stamp); it != recorded_outputs.end()) {
      EXPECT_EQ(bytes, it->second) << "stamp " << stamp;
      ++matched;
    }
  }
  return matched;
}

/// A rerun: `natlm record` of `recorded` on `domain` into `out` (logs beside it), a host `natlm run
/// run_args... --domain D --quiet` on that domain, `natlm replay` of `log` into it (`replay_args`:
/// the topic and its profile), checked to publish `expected` messages and refuse none; then the
/// host and the recorder stopped. Fatal failures end it early (check HasFatalFailure()).
inline void rerun(const std::string& log, const std::vector<std::string>& replay_args, std::size_t expected,
                  std::vector<std::string> run_args, int domain, const std::vector<std::string>& recorded,
                  const std::string& out) {
  using namespace std::chrono_literals;
  Child rec(NATLM_EXE, recordArgs(out, domain, recorded), out + ".record.log");
  ASSERT_TRUE(rec.waitFor("natlm record: recording", 20s)) << rec.output();
  run_args.insert(run_args.end(), {"--domain", std::to_string(domain), "--quiet"});
  Child run(NATLM_EXE, run_args, out + ".run.log");
  ASSERT_TRUE(run.waitFor("natlm run: 1 module(s)", 30s)) << run.output();
  std::vector<std::string> r = {"replay",         log,
                                "--domain",       std::to_string(domain),
                                "--profile-file", std::string(NATLM_SOURCE_DIR) + "/config/dds/local.xml"};
  r.insert(r.end(), replay_args.begin(), replay_args.end());
  Child replay(NATLM_EXE, r, out + ".replay.log");
  ASSERT_EQ(replay.wait(60s), 0) << replay.output();
  EXPECT_NE(replay.output().find("published " + std::to_string(expected) + ", refused 0"), std::string::npos)
      << replay.output();
  std::this_thread::sleep_for(300ms);  // the host's last tick
  run.signal(SIGINT);
  EXPECT_EQ(run.wait(30s), 0) << run.output();
  rec.signal(SIGINT);
  ASSERT_EQ(rec.wait(30s), 0) << rec.output();
}

}  // namespace natlm::record::test
