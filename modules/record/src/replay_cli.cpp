// natlm replay FILE.mcap [--fast | --speed X] [--topic T]... [--domain N | --domain-map A=B]...:
// publishes a recorded log back onto DDS, the bytes as they were recorded, at the recorded timing.
#include <atomic>
#include <chrono>
#include <csignal>
#include <iostream>
#include <map>
#include <memory>
#include <thread>

#include "natlm/cli/options.hpp"
#include "natlm/cli/registry.hpp"
#include "natlm/cli/stop_signals.hpp"
#include "natlm/dds/raw_tap.hpp"
#include "natlm/record/mcap_reader.hpp"
#include "natlm/record/replay_plan.hpp"

namespace {

std::atomic<bool> g_stop{false};
extern "C" void onReplaySignal(int) { g_stop.store(true); }

int replay(const std::vector<std::string>& args) {
  namespace po = natlm::cli::po;
  po::options_description desc("natlm replay");
  std::string file, profile_file, participant = "natlm_local", writer_profile = "natlm_sensor_writer";
  std::vector<std::string> topics, maps;
  int domain = -1;
  double speed = 1.0, wait_s = 5.0;
  bool fast = false;
  desc.add_options()("file", po::value(&file), "the MCAP file (natlm record's)")(
      "topic", po::value(&topics)->composing(),
      "replay only this topic; repeatable (default: every channel)")(
      "domain", po::value(&domain),
      "publish every channel on this DDS domain, [0, 232] (default: each channel's own)")(
      "domain-map", po::value(&maps)->composing(),
      "FROM=TO: a recorded domain published on another; repeatable")(
      "fast", po::bool_switch(&fast), "as fast as possible instead of at the recorded timing")(
      "speed", po::value(&speed)->default_value(1.0),
      "the recorded timing sped up by this factor, (0, 1000]")(
      "wait-s", po::value(&wait_s)->default_value(5.0),
      "seconds to wait for a reader on every topic before publishing, [0, 600]")(
      "profile-file", po::value(&profile_file), "Fast DDS XML profiles (default: <config>/dds/local.xml)")(
      "participant-profile", po::value(&participant)->default_value(participant), "participant profile")(
      "writer-profile", po::value(&writer_profile)->default_value(writer_profile), "data writer profile");
  po::positional_options_description pos;
  pos.add("file", 1);
  po::variables_map vm;
  const char* usage =
      "natlm replay FILE.mcap [--fast | --speed X] [--topic T]... [--domain N | --domain-map A=B]...";
  if (auto rc = natlm::cli::parseOptions(args, desc, vm, usage, &pos)) return *rc;
  const auto usageError = [&](const std::string& why) {
    std::cerr << "natlm: " << why << "\nusage: " << usage << "\n(see --help)\n";
    return natlm::cli::kUsageError;
  };
  if (file.empty()) return usageError("a FILE.mcap is required");
  if (!(speed > 0.0 && speed <= 1000.0))
    return usageError("--speed " + std::to_string(speed) + " outside (0, 1000]");
  if (!(wait_s >= 0.0 && wait_s <= 600.0)) return usageError("--wait-s outside [0, 600]");
  natlm::record::ReplayOptions ro;
  ro.topics = topics;
  if (vm.count("domain")) {
    if (domain < 0 || domain > 232)
      return usageError("--domain " + std::to_string(domain) + " outside 0..232");
    ro.domain_override = domain;
  }
  for (const auto& m : maps) {
    const auto eq = m.find('=');
    int a = -1, b = -1;
    try {
      if (eq != std::string::npos) a = std::stoi(m.substr(0, eq)), b = std::stoi(m.substr(eq + 1));
    } catch (const std::exception&) {
    }
    if (a < 0 || a > 232 || b < 0 || b > 232)
      return usageError("--domain-map " + m + ": expected FROM=TO, both 0..232");
    ro.domain_map[a] = b;
  }
  if (profile_file.empty()) profile_file = natlm::cli::defaultConfigDir() + "/dds/local.xml";

  const natlm::record::McapLog log = natlm::record::loadMcap(file);
  if (!log.error.empty())
    std::cerr << "natlm replay: " << log.error << "; replaying the " << log.messages.size()
              << " messages before it" << std::endl;
  std::vector<natlm::record::ReplayItem> plan;
  try {
    plan = natlm::record::planReplay(log, ro);
  } catch (const std::invalid_argument& e) {
    std::cerr << "natlm replay: " << e.what() << "\n";
    return natlm::cli::kFailure;
  }
  natlm::cli::onStopSignals(onReplaySignal);

  std::map<int, std::unique_ptr<natlm::dds::RawTap>> taps;
  std::map<std::pair<int, std::string>, bool> advertised;
  for (const auto& it : plan) {
    auto& tap = taps[it.domain];
    if (!tap) {
      natlm::dds::RawTapOptions o;
      o.profile_files = {profile_file};
      o.participant_profile = participant;
      o.domain_id = it.domain;
      o.writer_profile = writer_profile;
      tap = std::make_unique<natlm::dds::RawTap>(o);
    }
    if (!advertised[{it.domain, it.topic}]) {
      tap->advertise(it.topic, it.idl_type);
      advertised[{it.domain, it.topic}] = true;
    }
  }
  const auto wait_end = std::chrono::steady_clock::now() + std::chrono::duration<double>(wait_s);
  for (const auto& [key, yes] : advertised)
    while (taps[key.first]->matched(key.second) < 1 && std::chrono::steady_clock::now() < wait_end &&
           !g_stop.load())
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
  std::cout << "natlm replay: " << plan.size() << " messages from " << file << " on " << taps.size()
            << " domain(s)" << (fast ? ", as fast as possible" : "") << std::endl;

  const auto start = std::chrono::steady_clock::now();
  std::uint64_t published = 0, refused = 0;
  for (const auto& it : plan) {
    if (g_stop.load()) break;
    if (!fast) {
      const auto due = start + std::chrono::nanoseconds(
                                   static_cast<std::int64_t>(static_cast<double>(it.offset_ns) / speed));
      std::this_thread::sleep_until(due);
    }
    const auto d = log.data(log.messages[it.message]);
    if (taps[it.domain]->write(it.topic, d.data(), d.size()))
      ++published;
    else
      ++refused;
  }
  const double took = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::cout << "natlm replay: published " << published << ", refused " << refused
            << " (not a sample of their type) in " << took << " s" << (g_stop.load() ? " (signal)" : "")
            << std::endl;
  // Let the last samples leave before the participants go.
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  return refused == 0 ? 0 : natlm::cli::kFailure;
}

}  // namespace

NATLM_REGISTER_COMMAND("replay", "Publish a recorded MCAP log back onto DDS", replay);
