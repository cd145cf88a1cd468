// natlm view [--domain N[:PROFILE]]... | --file LOG.mcap: the live page (view_server.hpp) fed from
// natlm's DDS topics or from a recorded log at its timing, with a time slider.
#include <atomic>
#include <chrono>
#include <csignal>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <thread>

#include "natlm/cli/options.hpp"
#include "natlm/cli/registry.hpp"
#include "natlm/cli/stop_signals.hpp"
#include "natlm/dds/convert.hpp"
#include "natlm/dds/raw_tap.hpp"
#include "natlm/record/mcap_reader.hpp"
#include "natlm/record/replay_plan.hpp"
#include "natlm/record/topic_catalog.hpp"
#include "natlm/ring/ring.hpp"
#include "natlm/team/team_auth.hpp"
#include "natlm/view/ring_panorama.hpp"
#include "natlm/view/view_feed.hpp"
#include "natlm/view/view_server.hpp"

namespace {

namespace fs = std::filesystem;
std::atomic<bool> g_stop{false};
extern "C" void onViewSignal(int) { g_stop.store(true); }

/// The page's files: --www, else the installed share/natlm/view beside the config folder, else the
/// source tree's.
fs::path pageFolder(const std::string& given) {
  if (!given.empty()) return given;
  const fs::path installed = fs::path(natlm::cli::defaultConfigDir()) / ".." / "view";
  std::error_code ec;
  if (fs::is_regular_file(installed / "index.html", ec)) return installed.lexically_normal();
  return NATLM_VIEW_SOURCE_WWW;
}

/// Team summaries are sealed with a counter that a receiver accepts only rising: a log played again
/// from an earlier point starts a new window (under the demo key, as natlm demo's robots seal).
void restartTeamWindow() { natlm::dds::configureTeamSummaryAuth(natlm::team::demoTeamKey(), 0); }

/// Plays `log` into `feed` at its timing, from the start again at its end; a client's
/// {"seek_s": S} jumps. Sends {"t": "file", position_s, duration_s} five times a second.
void playFile(const natlm::record::McapLog& log, natlm::view::ViewFeed& feed, natlm::view::ViewServer& server,
              std::atomic<double>& seek_s, double speed, double seconds) {
  natlm::record::ReplayOptions ro;
  ro.domain_override = -1;
  std::vector<natlm::record::ReplayItem> plan;
  for (const auto& c : log.channels)
    if (c.topic == "natlm/heading" || c.topic == "natlm/pose" || c.topic == "natlm/team/summary" ||
        c.topic == "natlm/camera")
      ro.topics.push_back(c.topic);
  plan = natlm::record::planReplay(log, ro);
  const double duration = plan.empty() ? 0.0 : static_cast<double>(plan.back().offset_ns) / 1e9;
  const auto started = std::chrono::steady_clock::now();
  std::size_t i = 0;
  auto origin = started;  // steady time of log position 0
  auto next_status = started;
  while (!g_stop.load() && !plan.empty()) {
    const auto now = std::chrono::steady_clock::now();
    if (seconds > 0.0 && now - started >= std::chrono::duration<double>(seconds)) break;
    const double seek = seek_s.exchange(-1.0);
    if (seek >= 0.0) {
      restartTeamWindow();
      i = 0;
      while (i < plan.size() && static_cast<double>(plan[i].offset_ns) / 1e9 < seek) ++i;
      origin = now - std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                         std::chrono::duration<double>(seek / speed));
    }
    if (i >= plan.size()) {
      restartTeamWindow();
      i = 0;
      origin = now;
    }
    const double position = std::chrono::duration<double>(now - origin).count() * speed;
    while (i < plan.size() && static_cast<double>(plan[i].offset_ns) / 1e9 <= position) {
      const auto& it = plan[i];
      const auto d = log.data(log.messages[it.message]);
      feed.onSample(it.domain, it.topic, d.data(), d.size(),
                    static_cast<std::int64_t>(log.messages[it.message].publish_time_ns));
      ++i;
    }
    if (now >= next_status) {
      next_status = now + std::chrono::milliseconds(200);
      server.broadcast(
          nlohmann::json{{"t", "file"}, {"position_s", position}, {"duration_s", duration}}.dump());
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
}

int view(const std::vector<std::string>& args) {
  namespace po = natlm::cli::po;
  po::options_description desc("natlm view");
  std::string bind = "127.0.0.1", file, www, profile_file, participant = "natlm_local", ring_file;
  int port = 8765;
  std::vector<std::string> domain_specs;
  double seconds = 0.0, speed = 1.0;
  desc.add_options()("bind", po::value(&bind)->default_value(bind),
                     "address to listen on (keep 127.0.0.1 unless you mean it)")(
      "port", po::value(&port)->default_value(port), "TCP port, [0, 65535] (0: a free one)")(
      "domain", po::value(&domain_specs)->composing(),
      "live: a DDS domain to show, N or N:PROFILE; repeatable (default 42)")(
      "file", po::value(&file), "a recorded log (natlm record) instead of live topics, with a time slider")(
      "speed", po::value(&speed)->default_value(1.0), "--file: its timing sped up by this factor, (0, 100]")(
      "seconds,s", po::value(&seconds)->default_value(0.0),
      "stop after this many seconds (0: until SIGINT/SIGTERM)")(
      "www", po::value(&www), "the page's folder (default: the installed one)")(
      "ring", po::value(&ring_file),
      "a ring file (natlm ring build): its panorama with each robot's peak on the page")(
      "profile-file", po::value(&profile_file), "Fast DDS XML profiles (default: <config>/dds/local.xml)")(
      "participant-profile", po::value(&participant)->default_value(participant), "participant profile");
  po::variables_map vm;
  const char* usage = "natlm view [--domain N[:PROFILE]]... | --file LOG.mcap [--bind ADDR] [--port P]";
  if (auto rc = natlm::cli::parseOptions(args, desc, vm, usage)) return *rc;
  if (port < 0 || port > 65535 || !(speed > 0.0 && speed <= 100.0)) {
    std::cerr << "natlm: --port must be in 0..65535 and --speed in (0, 100]\nusage: " << usage << "\n";
    return natlm::cli::kUsageError;
  }
  if (profile_file.empty()) profile_file = natlm::cli::defaultConfigDir() + "/dds/local.xml";
  std::vector<std::pair<int, std::string>> domains;  // (domain, participant profile)
  try {
    domains = natlm::record::parseDomainSpecs(domain_specs, participant);
  } catch (const std::invalid_argument& e) {
    std::cerr << "natlm: " << e.what() << "\nusage: " << usage << "\n";
    return natlm::cli::kUsageError;
  }
  natlm::cli::onStopSignals(onViewSignal);

  std::atomic<double> seek_s{-1.0};
  natlm::view::ServerOptions so;
  so.bind = bind;
  so.port = static_cast<unsigned short>(port);
  so.root = pageFolder(www);
  if (!ring_file.empty())  // (a bad ring fails here, naming the file: natlm's errors name it)
    so.generated["/ring.png"] = {natlm::view::ringPanoramaPng(natlm::ring::loadRing(ring_file)), "image/png"};
  natlm::view::ViewServer server(so, [&seek_s](const std::string& text) {
    const auto j = nlohmann::json::parse(text, nullptr, false);
    if (j.is_object() && j.contains("seek_s") && j["seek_s"].is_number() && j["seek_s"].get<double>() >= 0.0)
      seek_s.store(j["seek_s"].get<double>());
  });
  natlm::view::ViewFeed feed([&server](std::string m) { server.broadcast(std::move(m)); }, file.empty(),
                             [&server](const std::string& target, std::string body, std::string type) {
                               server.publishFile(target, std::move(body), std::move(type));
                             });
  std::cout << "natlm view: http://" << (bind == "0.0.0.0" ? "127.0.0.1" : bind) << ":" << server.port()
            << "/ (" << (file.empty() ? "live" : file) << ")" << std::endl;

  std::atomic<bool> stats_stop{false};
  std::thread stats([&] {
    auto last = std::chrono::steady_clock::now();
    while (!stats_stop.load()) {
      std::this_thread::sleep_for(std::chrono::milliseconds(1000));
      const auto now = std::chrono::steady_clock::now();
      server.broadcast(feed.statsJson(std::chrono::duration<double>(now - last).count(), server.stats()));
      last = now;
    }
  });
  int rc = 0;
  if (!file.empty()) {
    const natlm::record::McapLog log = natlm::record::loadMcap(file);
    if (!log.error.empty()) std::cerr << "natlm view: " << log.error << "; showing what was read before it\n";
    try {
      playFile(log, feed, server, seek_s, speed, seconds);
    } catch (const std::invalid_argument& e) {
      std::cerr << "natlm view: " << e.what() << "\n";
      rc = natlm::cli::kFailure;
    }
  } else {
    std::vector<std::unique_ptr<natlm::dds::RawTap>> taps;
    for (const auto& [domain_id, profile] : domains) {
      natlm::dds::RawTapOptions o;
      o.profile_files = {profile_file};
      o.participant_profile = profile;
      o.domain_id = domain_id;
      o.reader_depth = 4;
      auto tap = std::make_unique<natlm::dds::RawTap>(o);
      const int domain = o.domain_id;
      for (const auto& [topic, type] :
           {std::pair<std::string, std::string>{"natlm/heading", "natlm::idl::HeadingLikelihood"},
            {"natlm/pose", "natlm::idl::PoseHypotheses"},
            {"natlm/team/summary", "natlm::idl::TeamSummary"},
            {"natlm/camera", "natlm::idl::CameraFrame"}})
        tap->subscribe(topic, type, [&feed, domain](const natlm::dds::RawArrival& a) {
          feed.onSample(domain, a.topic, a.data, a.size, a.publish_time_ns);
        });
      taps.push_back(std::move(tap));
    }
    const auto start = std::chrono::steady_clock::now();
    while (!g_stop.load() && (seconds <= 0.0 || std::chrono::steady_clock::now() - start <
                                                    std::chrono::duration<double>(seconds)))
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  stats_stop.store(true);
  stats.join();
  const auto s = server.stats();
  std::cout << "natlm view: " << feed.samples() << " samples (" << feed.undecodable() << " undecodable), "
            << s.ws_sent << " messages sent, " << s.ws_dropped << " dropped (slow page), " << s.refused_path
            << " paths and " << s.refused_size << " oversized requests refused" << std::endl;
  return rc;
}

}  // namespace

NATLM_REGISTER_COMMAND("view", "A live web page of natlm's topics or a recorded log (127.0.0.1)", view);
