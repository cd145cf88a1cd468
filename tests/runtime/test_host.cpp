// The host: config parsing, in-process and DDS wiring, and `natlm run` as a process (status lines,
// --seconds, clean stop on SIGTERM).
#include <gtest/gtest.h>

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <memory>
#include <regex>
#include <sstream>
#include <thread>

#include "natlm/core/config.hpp"
#include "natlm/runtime/host.hpp"
#include "refusals.hpp"
#include "scratch.hpp"

extern char** environ;

using namespace natlm;
using namespace natlm::runtime;
namespace fs = std::filesystem;

namespace {

/// A temp folder with a runtime config over the project's module configs and profiles.
class HostFixture : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    scratch_ = std::make_unique<natlm::testsupport::ScratchDir>();
    dir_ = scratch_->path();
    domain_ = static_cast<int>(
        (std::hash<std::string>{}(info->name()) ^ static_cast<std::size_t>(::getpid())) % 233);
  }
  void TearDown() override { scratch_.reset(); }

  std::string writeConfig(const std::string& bus, const std::string& participant = "natlm_local_shm",
                          bool team = false) {
    const std::string src = NATLM_SOURCE_DIR;
    std::ostringstream y;
    y << "%YAML:1.0\n---\nrobot: { team: 0, player: 1 }\nstatus_period_s: 0.2\nplugin_dirs: [ \""
      << NATLM_PLUGIN_DIR << "\" ]\nbus: " << bus << "\n"
      << "dds:\n  profile_files: [ \"" << src
      << "/config/dds/local.xml\" ]\n  participant_profile: " << participant << "\n  domain_id: " << domain_
      << "\n  writer_profile: natlm_sensor_writer\n"
      << "  reader_profile: natlm_sensor_reader\n  known_players: [ 1, 2 ]\n  check_stamp_age: false\n"
      << "  allow_builtin_transports: false\n";
    if (team)
      y << "team_dds:\n  profile_files: [ \"" << src
        << "/config/dds/team.xml\" ]\n  participant_profile: natlm_team\n"
        << "  domain_id: " << (domain_ + 1) % 233 << "\n  writer_profile: natlm_team_writer\n"
        << "  reader_profile: natlm_team_reader\n  known_players: [ 1, 2 ]\n  check_stamp_age: false\n"
        << "  allow_builtin_transports: false\n";
    y << "modules:\n  - { name: source, plugin: synthetic_heading, config: \"" << src
      << "/config/runtime/synthetic_heading.yml\", rate_hz: 50.0 }\n"
      << "  - { name: echo, plugin: echo, config: \"" << src << "/config/runtime/echo.yml\", rate_hz: 50.0,\n"
      << "      remap: [ { from: in, to: natlm/heading }, { from: out, to: natlm/heading_echo } ] }\n";
    if (team)
      y << "  - { name: team, plugin: team_summary, config: \"" << src
        << "/config/runtime/team_summary.yml\", rate_hz: 10.0 }\n";
    const auto path = (dir_ / "host.yml").string();
    std::ofstream(path) << y.str();
    return path;
  }

  std::unique_ptr<natlm::testsupport::ScratchDir> scratch_;
  fs::path dir_;
  int domain_ = 0;
};

}  // namespace

TEST_F(HostFixture, ConfigNamesModulesRatesAndWiring) {
  const HostConfig c = HostConfig::load(writeConfig("inprocess"));
  ASSERT_EQ(c.modules.size(), 2u);
  EXPECT_EQ(c.modules[1].plugin, "echo");
  EXPECT_DOUBLE_EQ(c.modules[1].rate_hz, 50.0);
  EXPECT_EQ(c.modules[1].remap.at("out"), "natlm/heading_echo");
  EXPECT_FALSE(c.dds.has_value());
  EXPECT_TRUE(HostConfig::load(writeConfig("dds")).dds.has_value());
}

TEST_F(HostFixture, BadConfigFailsNamingTheKey) {
  const auto path = (dir_ / "bad.yml").string();
  std::ofstream(path) << "%YAML:1.0\n---\nrobot: { team: 0, player: 1 }\nstatus_period_s: 1.0\nplugin_dirs: "
                         "[]\nbus: carrier_pigeon\n"
                      << "modules: []\n";
  try {
    (void)HostConfig::load(path);
    FAIL();
  } catch (const ConfigError& e) {
    natlm::testsupport::noteRefusal(e.what());
    EXPECT_NE(std::string(e.what()).find("'bus'"), std::string::npos) << e.what();
  }
}

TEST_F(HostFixture, RobotIdentityIsRequiredOnce) {
  std::string text;
  {
    std::ifstream in(writeConfig("inprocess"));
    text.assign(std::istreambuf_iterator<char>(in), {});
  }
  const auto path = (dir_ / "no_robot.yml").string();
  std::ofstream(path) << std::regex_replace(text, std::regex("robot: \\{[^}]*\\}\n"), "");
  try {
    (void)HostConfig::load(path);
    FAIL() << "a host config without robot: was accepted";
  } catch (const ConfigError& e) {
    natlm::testsupport::noteRefusal(e.what());
    EXPECT_NE(std::string(e.what()).find("'robot'"), std::string::npos) << e.what();
  }
}

TEST_F(HostFixture, ARemapOfATopicTheModuleDoesNotDeclareIsRefused) {
  HostConfig c = HostConfig::load(writeConfig("inprocess"));
  c.modules[1].remap = {{"inn", "natlm/heading"}};  // (echo declares "in" and "out")
  try {
    Host host(c);
    FAIL() << "a remap of an undeclared topic was accepted";
  } catch (const std::exception& e) {
    natlm::testsupport::noteRefusal(e.what());
    const std::string what = e.what();
    EXPECT_NE(what.find("'from: inn'"), std::string::npos) << what;
    EXPECT_NE(what.find("nearest: 'in', all: in, out"), std::string::npos) << what;
  }
}

TEST_F(HostFixture, AnInputNoModulePublishesIsNamed) {
  HostConfig c = HostConfig::load(writeConfig("inprocess"));
  {
    Host host(c);
    EXPECT_TRUE(host.wiringNotes().empty()) << host.wiringNotes().front();  // source feeds echo
  }
  c.modules.erase(c.modules.begin());  // echo alone: nobody publishes natlm/heading
  Host host(c);
  ASSERT_EQ(host.wiringNotes().size(), 1u);
  EXPECT_NE(host.wiringNotes()[0].find("module 'echo': input natlm/heading (HeadingLikelihood)"),
            std::string::npos)
      << host.wiringNotes()[0];
  std::ostringstream status;
  const std::atomic<bool> stop{false};
  host.run(0.3, stop, &status);
  EXPECT_NE(status.str().find("nothing arrived on natlm/heading"), std::string::npos) << status.str();
}

TEST_F(HostFixture, InProcessChainDeliversAtTheConfiguredRate) {
  Host host(HostConfig::load(writeConfig("inprocess")));
  ASSERT_EQ(host.moduleCount(), 2u);
  int echoed = 0;
  host.bus().subscribe<HeadingLikelihood>("natlm/heading_echo", [&](const HeadingLikelihood& h) {
    EXPECT_EQ(h.player, 1);
    ++echoed;
  });
  std::atomic<bool> stop{false};
  host.run(0.5, stop, nullptr);
  // 50 Hz for 0.5 s: 25 nominal. A loaded machine may tick less often (no lower bound on wall time
  // here), but the host never bursts to catch up, so never more than 26.
  const auto published = host.bus().stats("natlm/heading").published;
  EXPECT_GE(published, 1u);
  EXPECT_LE(published, 26u);
  EXPECT_GE(echoed + 1, static_cast<int>(published));  // every sample went through the echo module
  const std::string line = host.statusLine(1.0, 1.0);
  EXPECT_NE(line.find("natlm/heading_echo"), std::string::npos) << line;
}

TEST_F(HostFixture, TickCostsAreMeasuredAgainstEachModulesBudget) {
  // The echo module gets a budget no tick can keep (1 ns), the source the default (its period).
  HostConfig c = HostConfig::load(writeConfig("inprocess"));
  c.modules[1].budget_ms = 1e-6;
  Host host(c);
  std::atomic<bool> stop{false};
  host.run(0.3, stop, nullptr);
  const ModuleTiming source = host.timing(0), echo = host.timing(1);
  ASSERT_GE(source.ticks, 1u);
  EXPECT_EQ(echo.over_budget, echo.ticks);
  EXPECT_LE(source.mean_us, source.max_us);
  EXPECT_NEAR(source.budget_us, 1e6 / 50.0, 1.0);  // 50 Hz: 20 ms
  EXPECT_LT(source.over_budget, source.ticks);     // a synthetic peak takes microseconds, not 20 ms
  const std::string line = host.statusLine(1.0, 1.0);
  EXPECT_NE(line.find("echo tick"), std::string::npos) << line;
  EXPECT_NE(line.find("source tick"), std::string::npos) << line;
}

TEST_F(HostFixture, BadBudgetIsNamed) {
  std::string text;
  {
    std::ifstream in(writeConfig("inprocess"));
    text.assign(std::istreambuf_iterator<char>(in), {});
  }
  const auto at = text.find("rate_hz: 50.0 }");
  ASSERT_NE(at, std::string::npos);
  text.replace(at, 15, "rate_hz: 50.0, budget_ms: -2 }");
  const auto path = (dir_ / "budget.yml").string();
  std::ofstream(path) << text;
  try {
    (void)HostConfig::load(path);
    FAIL() << "a negative budget was accepted";
  } catch (const ConfigError& e) {
    natlm::testsupport::noteRefusal(e.what());
    EXPECT_NE(std::string(e.what()).find("modules[0].budget_ms"), std::string::npos) << e.what();
  }
}

TEST_F(HostFixture, DdsHostReachesAnotherParticipant) {
  Host host(HostConfig::load(writeConfig("dds")));
  dds::DdsBusOptions o = *HostConfig::load(writeConfig("dds")).dds;
  dds::DdsBus remote(o);
  int got = 0;
  remote.subscribe<HeadingLikelihood>("natlm/heading_echo", [&](const HeadingLikelihood&) { ++got; });
  std::atomic<bool> stop{false};
  for (int i = 0; i < 30 && got < 5; ++i) {  // at most 3 s, usually a few hundred ms
    host.run(0.1, stop, nullptr);
    remote.poll();
  }
  EXPECT_GE(got, 5);
  // Local delivery happened once (in-process); DDS did not deliver the host's own samples back.
  EXPECT_EQ(host.bus().stats("natlm/heading").dropped_invalid, 0u);
}

TEST_F(HostFixture, TeamSummaryTravelsOnTheTeamParticipant) {
  const HostConfig config = HostConfig::load(writeConfig("dds", "natlm_local_shm", true));
  ASSERT_TRUE(config.team_dds.has_value());
  Host host(config);
  dds::DdsBus teammate(*config.team_dds);  // another robot's team participant
  std::vector<TeamSummary> got;
  teammate.subscribe<TeamSummary>("natlm/team/summary", [&](const TeamSummary& s) { got.push_back(s); });
  std::atomic<bool> stop{false};
  for (int i = 0; i < 30 && got.empty();
       ++i) {  // the first summary goes out at once; discovery bounds the wait
    host.run(0.1, stop, nullptr);
    teammate.poll();
  }
  ASSERT_FALSE(got.empty());
  EXPECT_EQ(got[0].player, 1);
  EXPECT_TRUE((got[0].flags & TeamSummary::kHeadingValid) != 0);
  EXPECT_FALSE((got[0].flags & TeamSummary::kPoseValid) != 0);  // no filter running: no pose
  ASSERT_GE(got[0].n_modes, 1);
  EXPECT_GT(got[0].modes[0].kappa, 10.0f);  // the source's peak: kappa 40
  // Budget-limited: at most one summary per second (min_interval_s), however fast the host ticks;
  // the first may go out before the teammate is discovered.
  const auto published = host.bus().stats("natlm/team/summary").published;
  EXPECT_GE(published, got.size());
  EXPECT_LE(published, 4u);
}

namespace {

struct RunResult {
  int exit_code = -1;
  std::string output;
};

/// Runs `natlm run --config CONFIG extra...`; sends SIGTERM after `term_after` if positive.
RunResult runNatlm(const std::string& config, std::vector<std::string> extra,
                   std::chrono::milliseconds term_after, const fs::path& out_file) {
  std::vector<std::string> args{NATLM_EXE, "run", "--config", config};
  args.insert(args.end(), extra.begin(), extra.end());
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_addopen(&fa, 1, out_file.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&fa, 1, 2);
  pid_t pid = -1;
  RunResult r;
  if (posix_spawn(&pid, NATLM_EXE, &fa, nullptr, argv.data(), environ) != 0) return r;
  posix_spawn_file_actions_destroy(&fa);
  if (term_after.count() > 0) {
    // Signal only once the host is up (its handlers are installed before it prints its modules).
    const auto up_by = std::chrono::steady_clock::now() + std::chrono::seconds(10);
    for (;;) {
      std::ifstream in(out_file);
      const std::string text{std::istreambuf_iterator<char>(in), {}};
      if (text.find("module(s)") != std::string::npos || std::chrono::steady_clock::now() > up_by) break;
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    std::this_thread::sleep_for(term_after);
    kill(pid, SIGTERM);
  }
  const auto end = std::chrono::steady_clock::now() + std::chrono::seconds(10);
  int status = 0;
  while (waitpid(pid, &status, WNOHANG) == 0) {
    if (std::chrono::steady_clock::now() > end) {
      kill(pid, SIGKILL);
      waitpid(pid, &status, 0);
      break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  std::ifstream in(out_file);
  r.output.assign(std::istreambuf_iterator<char>(in), {});
  return r;
}

}  // namespace

TEST_F(HostFixture, NatlmRunPrintsStatusLinesAndStopsAfterSeconds) {
  const RunResult r =
      runNatlm(writeConfig("dds"), {"--seconds", "1.0"}, std::chrono::milliseconds(0), dir_ / "out.txt");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("2 module(s): source (synthetic_heading 0.2.0) echo (echo 0.2.0)"),
            std::string::npos)
      << r.output;
  // A status line per period with the topics and their rates (the numbers depend on the machine's load).
  EXPECT_TRUE(std::regex_search(
      r.output,
      std::regex("t=[0-9]+s \\| natlm/heading pub [0-9]+/s rx [0-9]+/s drop 0 deadline [0-9]+ lat")))
      << r.output;
  EXPECT_NE(r.output.find("natlm run: stopped\n"), std::string::npos) << r.output;
}

TEST_F(HostFixture, NatlmRunStopsCleanlyOnSigterm) {
  const RunResult r =
      runNatlm(writeConfig("dds", "natlm_local_udp"), {}, std::chrono::milliseconds(300), dir_ / "out.txt");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("stopped (signal)"), std::string::npos) << r.output;
}

// The reference wiring of one robot (config/runtime/robot.yml) runs as shipped: the simulated
// source, heading on a ring built with natlm ring build, the filter publishing poses, the team
// summary; a --set of a module nobody declares is a usage error.
TEST_F(HostFixture, TheShippedRobotConfigRunsTheWholePipeline) {
  const std::string ring = (dir_ / "ring.yml").string();
  const std::string build = std::string(NATLM_EXE) + " ring build --dataset " + NATLM_SOURCE_DIR +
                            "/data/sample-match --out " + ring + " > " + (dir_ / "ring.log").string() +
                            " 2>&1";
  ASSERT_EQ(std::system(build.c_str()), 0);
  const std::string robot = std::string(NATLM_SOURCE_DIR) + "/config/runtime/robot.yml";
  const RunResult r = runNatlm(
      robot, {"--set", "heading.ring=" + ring, "--domain", std::to_string(domain_ % 231), "--seconds", "2.5"},
      std::chrono::milliseconds(0), dir_ / "out.txt");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(
      r.output.find("4 module(s): source (sim_source 0.2.0) heading (heading 0.2.0) mhkf (mhkf 0.2.0) team "
                    "(team_summary 0.2.0)"),
      std::string::npos)
      << r.output;
  // Likelihoods and poses at the camera's rate (the numbers depend on the machine's load).
  EXPECT_TRUE(std::regex_search(r.output, std::regex("natlm/heading pub [1-9][0-9]/s"))) << r.output;
  EXPECT_TRUE(std::regex_search(r.output, std::regex("natlm/pose pub [1-9][0-9]/s"))) << r.output;
  const RunResult bad =
      runNatlm(robot, {"--set", "headnig.ring=" + ring}, std::chrono::milliseconds(0), dir_ / "bad.txt");
  EXPECT_EQ(bad.exit_code, 2) << bad.output;
  EXPECT_NE(bad.output.find("no module named 'headnig'"), std::string::npos) << bad.output;
}
