// A client nobody on this project wrote: the example publisher and subscriber Debian's fastddsgen
// generates from natlm's installed IDL (build_stock_programs.sh, changed only where docs/topics.md
// says), in domains of this test's own, against natlm:
// - `natlm run` (synthetic heading + team summary modules, natlm_local_udp: UDP on 127.0.0.1 only)
//   -> the generated subscribers receive natlm/heading and natlm/team/summary; the summaries'
//   payloads decode through natlm's codec and match their keys; the latency from natlm's writer to
//   the generated subscriber (DDS source timestamp to the subscriber's print, both the system clock)
//   is measured and printed;
// - the generated publisher -> natlm's DdsBus reader (conversion, verify()) receives its samples.
#include <gtest/gtest.h>

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "natlm/dds/convert.hpp"
#include "natlm/dds/dds_bus.hpp"
#include "natlm/dds/idl/TeamSummary.h"
#include "natlm/team/team_auth.hpp"
#include "test_domains.hpp"

extern char** environ;

using namespace natlm;
using namespace std::chrono_literals;
namespace fs = std::filesystem;

namespace {

const std::string kStockBin = NATLM_STOCK_BIN;  // build_stock_programs.sh's output
constexpr int kTeam = 9;                        // the team key of this test's samples (both ways)

std::string testName() { return ::testing::UnitTest::GetInstance()->current_test_info()->name(); }

using natlm::testsupport::domainFor;  // (test_domains.hpp)

/// A child process with its stdin on a pipe and stdout + stderr in a file; killed when destroyed.
class Child {
 public:
  Child(const std::string& exe, std::vector<std::string> args, const fs::path& log,
        const std::vector<std::string>& extra_env = {}) {
    int fds[2];
    if (::pipe(fds) != 0) return;
    posix_spawn_file_actions_t fa;
    posix_spawn_file_actions_init(&fa);
    posix_spawn_file_actions_adddup2(&fa, fds[0], 0);
    posix_spawn_file_actions_addclose(&fa, fds[1]);
    posix_spawn_file_actions_addopen(&fa, 1, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    posix_spawn_file_actions_adddup2(&fa, 1, 2);
    args.insert(args.begin(), exe);
    std::vector<char*> argv;
    for (auto& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    std::vector<std::string> env_store(extra_env);
    for (char** e = environ; *e != nullptr; ++e) env_store.emplace_back(*e);
    std::vector<char*> envp;
    for (auto& e : env_store) envp.push_back(e.data());
    envp.push_back(nullptr);
    if (posix_spawn(&pid_, exe.c_str(), &fa, nullptr, argv.data(), envp.data()) != 0) pid_ = -1;
    posix_spawn_file_actions_destroy(&fa);
    ::close(fds[0]);
    in_ = fds[1];
  }
  ~Child() {
    if (in_ >= 0) ::close(in_);
    if (pid_ > 0) {
      ::kill(pid_, SIGKILL);
      ::waitpid(pid_, nullptr, 0);
    }
  }
  Child(const Child&) = delete;
  Child& operator=(const Child&) = delete;

  [[nodiscard]] bool started() const { return pid_ > 0; }
  void type(const std::string& text) const {
    if (in_ >= 0) (void)!::write(in_, text.data(), text.size());
  }
  /// Exit code, or -1 if it did not exit within `timeout`.
  int wait(std::chrono::milliseconds timeout) {
    const auto end = std::chrono::steady_clock::now() + timeout;
    while (pid_ > 0 && std::chrono::steady_clock::now() < end) {
      int status = 0;
      if (::waitpid(pid_, &status, WNOHANG) == pid_) {
        pid_ = -1;
        return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
      }
      std::this_thread::sleep_for(5ms);
    }
    return -1;
  }

 private:
  pid_t pid_ = -1;
  int in_ = -1;
};

std::vector<std::string> linesStarting(const fs::path& file, const std::string& prefix) {
  std::ifstream in(file);
  std::vector<std::string> out;
  for (std::string l; std::getline(in, l);)
    if (l.rfind(prefix, 0) == 0) out.push_back(l);
  return out;
}

std::string slurp(const fs::path& file) {
  std::ifstream in(file);
  return std::string((std::istreambuf_iterator<char>(in)), {});
}

/// Value after the word `key` in a "key value key value" line.
std::string field(const std::string& line, const std::string& key) {
  std::istringstream s(line);
  for (std::string w; s >> w;)
    if (w == key && s >> w) return w;
  return {};
}

class StockClient : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("natlm_interop_" + testName() + "_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override {
    if (!HasFailure()) fs::remove_all(dir_);
  }
  fs::path dir_;
};

}  // namespace

TEST_F(StockClient, ReceivesNatlmsHeadingLikelihoodsAndTeamSummaries) {
  const int local = domainFor(testName());
  const int team = (local + 1) % 233;
  const std::string cfg = std::string(NATLM_SOURCE_DIR) + "/config";
  // natlm's team_summary module as shipped, on a robot of team 9 (this test's key).
  std::ofstream(dir_ / "run.yml")
      << "status_period_s: 1.0\nplugin_dirs: []\nbus: dds\n"
      << "robot: { team: " << kTeam << ", player: 1 }\n"
      << "dds:\n  profile_files: [ \"" << cfg
      << "/dds/local.xml\" ]\n  participant_profile: natlm_local_udp\n"
      << "  domain_id: " << local << "\n  writer_profile: natlm_sensor_writer\n"
      << "  reader_profile: natlm_sensor_reader\n  known_players: [ 1 ]\n  check_stamp_age: false\n"
      << "  allow_builtin_transports: false\n"
      << "team_dds:\n  profile_files: [ \"" << cfg << "/dds/team.xml\" ]\n  participant_profile: natlm_team\n"
      << "  domain_id: " << team << "\n  writer_profile: natlm_team_writer\n"
      << "  reader_profile: natlm_team_reader\n  known_players: [ 1 ]\n  check_stamp_age: false\n"
      << "  allow_builtin_transports: false\n"
      << "modules:\n  - { name: source, plugin: synthetic_heading, config: \"" << cfg
      << "/runtime/synthetic_heading.yml\", rate_hz: 30.0 }\n"
      << "  - { name: team, plugin: team_summary, config: \"" << cfg
      << "/runtime/team_summary.yml\", rate_hz: 10.0 }\n";

  Child heading_sub(kStockBin + "/HeadingLikelihood/HeadingLikelihood", {"subscriber"},
                    dir_ / "heading_sub.log", {"NATLM_INTEROP_DOMAIN=" + std::to_string(local)});
  Child team_sub(kStockBin + "/TeamSummary/TeamSummary", {"subscriber"}, dir_ / "team_sub.log",
                 {"NATLM_INTEROP_DOMAIN=" + std::to_string(team)});
  ASSERT_TRUE(heading_sub.started() && team_sub.started());
  constexpr double kSeconds = 8.0;
  Child natlm(NATLM_EXE,
              {"run", "--config", (dir_ / "run.yml").string(), "--seconds", std::to_string(kSeconds)},
              dir_ / "natlm.log");
  ASSERT_TRUE(natlm.started());
  ASSERT_EQ(natlm.wait(30s), 0) << slurp(dir_ / "natlm.log");
  heading_sub.type("\n");  // the generated subscriber stops on Enter
  team_sub.type("\n");
  EXPECT_EQ(heading_sub.wait(10s), 0) << slurp(dir_ / "heading_sub.log");
  EXPECT_EQ(team_sub.wait(10s), 0) << slurp(dir_ / "team_sub.log");

  // Heading likelihoods: this test's team, natlm's player 1, at 30 Hz for most of the run.
  std::vector<double> latency_us;
  for (const auto& l : linesStarting(dir_ / "heading_sub.log", "natlm-sample")) {
    if (field(l, "team") != std::to_string(kTeam)) continue;  // (another test sharing the domain)
    EXPECT_EQ(field(l, "player"), "1") << l;
    latency_us.push_back((std::stod(field(l, "received_ns")) - std::stod(field(l, "source_ns"))) / 1000.0);
  }
  EXPECT_GE(latency_us.size(), static_cast<std::size_t>(kSeconds * 30 * 0.5))
      << slurp(dir_ / "heading_sub.log");
  ASSERT_FALSE(latency_us.empty());
  std::sort(latency_us.begin(), latency_us.end());
  const auto at = [&](double q) {
    return latency_us[static_cast<std::size_t>(q * static_cast<double>(latency_us.size() - 1))];
  };
  std::printf(
      "natlm writer -> generated subscriber, UDP loopback, 30 Hz HeadingLikelihood: %zu samples, "
      "p50 %.0f us, p99 %.0f us, max %.0f us\n",
      latency_us.size(), at(0.5), at(0.99), latency_us.back());
  RecordProperty("latency_p50_us", static_cast<int>(at(0.5)));
  RecordProperty("latency_p99_us", static_cast<int>(at(0.99)));
  EXPECT_GT(at(0.5), 0.0);  // (one clock on one host: a negative latency would be a wrong stamp)

  // Team summaries: the payload has the length natlm's IDL type has and decodes through natlm's
  // codec (dds::fromIdl) into the keys it travelled under.
  dds::configureTeamSummaryAuth(team::demoTeamKey(), kTeam);  // as natlm's host, team 9 under the demo key
  int summaries = 0;
  for (const auto& l : linesStarting(dir_ / "team_sub.log", "natlm-summary")) {
    if (field(l, "team") != std::to_string(kTeam)) continue;
    idl::TeamSummary s;
    const std::string hex = field(l, "payload");
    ASSERT_EQ(hex.size(), 2 * s.payload().size()) << l;
    for (std::size_t i = 0; i < s.payload().size(); ++i)
      s.payload()[i] = static_cast<std::uint8_t>(std::stoi(hex.substr(2 * i, 2), nullptr, 16));
    s.team(static_cast<std::uint8_t>(std::stoi(field(l, "team"))));
    s.player(static_cast<std::uint8_t>(std::stoi(field(l, "player"))));
    TeamSummary decoded;
    const char* why = dds::fromIdl(s, decoded);
    ASSERT_EQ(why, nullptr) << why << ": " << l;
    EXPECT_EQ(decoded.team, kTeam) << l;
    EXPECT_EQ(decoded.player, s.player()) << l;
    EXPECT_EQ(decoded.player, 1) << l;
    EXPECT_GT(decoded.stamp_us, 0) << l;
    ++summaries;
  }
  std::printf("team summaries received by the generated subscriber: %d\n", summaries);
  EXPECT_GE(summaries, 1) << slurp(dir_ / "team_sub.log") << slurp(dir_ / "natlm.log");
}

TEST_F(StockClient, NatlmReceivesTheGeneratedPublishersSamples) {
  const int domain = domainFor(testName());
  dds::DdsBusOptions o;
  o.profile_files = {std::string(NATLM_SOURCE_DIR) + "/config/dds/local.xml"};
  o.participant_profile = "natlm_local";
  o.domain_id = domain;
  o.verify.known_players = 1u << 3;  // the generated publisher's player
  dds::DdsBus rx(o);
  int good = 0;
  rx.subscribe<HeadingLikelihood>("natlm/heading", [&](const HeadingLikelihood& h) {
    if (h.player == 3) ++good;
  });
  Child pub(kStockBin + "/HeadingLikelihood/HeadingLikelihood", {"publisher"}, dir_ / "pub.log",
            {"NATLM_INTEROP_DOMAIN=" + std::to_string(domain)});
  ASSERT_TRUE(pub.started());
  ASSERT_TRUE(rx.waitForMatch("natlm/heading", 1, 10000ms)) << slurp(dir_ / "pub.log");
  constexpr int kTyped = 20;
  constexpr int kSent = kTyped + 1;  // the generated publisher writes one sample at start, one per 'y'
  for (int k = 0; k < kTyped; ++k) {
    pub.type("y\n");
    const auto end = std::chrono::steady_clock::now() + 50ms;
    while (std::chrono::steady_clock::now() < end) {
      rx.waitForData(10ms);
      rx.poll();
    }
  }
  pub.type("n\n");
  EXPECT_EQ(pub.wait(10s), 0) << slurp(dir_ / "pub.log");
  for (int k = 0; k < 20; ++k) {
    rx.waitForData(10ms);
    rx.poll();
  }
  std::printf("natlm received %d of the generated publisher's %d samples (verified)\n", good, kSent);
  EXPECT_GE(good, kSent / 2) << slurp(dir_ / "pub.log");
  EXPECT_LE(good, kSent);
  EXPECT_EQ(rx.stats("natlm/heading").dropped_invalid, 0u);
  EXPECT_TRUE(rx.qosMismatches().empty());
}
