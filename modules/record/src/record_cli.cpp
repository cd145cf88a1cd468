// natlm record --out FILE.mcap [--domain N]... [--topic SPEC]... [--camera] [--inputs] [--seconds S]: natlm's
// DDS topics on the given domains into an MCAP file (recorder.hpp), until SIGINT / SIGTERM or S seconds.
#include <array>
#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <iostream>
#include <memory>
#include <thread>

#include "natlm/cli/options.hpp"
#include "natlm/cli/registry.hpp"
#include "natlm/cli/stop_signals.hpp"
#include "natlm/dds/raw_tap.hpp"
#include "natlm/record/recorder.hpp"

namespace {

std::atomic<bool> g_stop{false};
extern "C" void onRecordSignal(int) { g_stop.store(true); }

int record(const std::vector<std::string>& args) {
  namespace po = natlm::cli::po;
  po::options_description desc("natlm record");
  std::string out, profile_file, participant = "natlm_local", reader_profile = "natlm_sensor_reader";
  std::vector<std::string> domain_specs;
  std::vector<std::string> topic_specs;
  double seconds = 0.0;
  std::size_t queue = 4096, frame_queue = 16;
  int depth = 64, frame_every = 1;
  bool quiet = false, camera = false, inputs = false;
  desc.add_options()("out,o", po::value(&out),
                     "the MCAP file to write (written as FILE.part, renamed at the end)")(
      "domain", po::value(&domain_specs)->composing(),
      "a DDS domain to record, [0, 232], as N or N:PROFILE (its own participant profile, e.g. "
      "natlm_local_shm "
      "for natlm demo's robots); repeatable (default 42)")(
      "topic", po::value(&topic_specs)->composing(),
      "a topic to record (natlm/heading, natlm/pose, natlm/pose_candidates, natlm/bands, natlm/team/summary, "
      "natlm/team/survey; natlm/camera, camera frames, only when named) or NAME=TYPE for another of a natlm "
      "IDL type; repeatable (default: the first six)")(
      "seconds,s", po::value(&seconds)->default_value(0.0),
      "stop after this many seconds (0: until SIGINT/SIGTERM)")(
      "profile-file", po::value(&profile_file), "Fast DDS XML profiles (default: <config>/dds/local.xml)")(
      "participant-profile", po::value(&participant)->default_value(participant), "participant profile")(
      "reader-profile", po::value(&reader_profile)->default_value(reader_profile),
      "data reader profile (its history depth is replaced by --depth)")(
      "depth", po::value(&depth)->default_value(depth), "samples kept per sender until taken, [1, 4096]")(
      "queue", po::value(&queue)->default_value(queue), "samples the write queue holds, >= 1")(
      "camera", po::bool_switch(&camera),
      "also record natlm/camera (camera frames; the other topics as without it)")(
      "inputs", po::bool_switch(&inputs),
      "also record the firmware's other inputs: natlm/odometry, natlm/features, natlm/game_event")(
      "frame-every", po::value(&frame_every)->default_value(frame_every),
      "camera frames: keep every N-th of each sender, [1, 3600]")(
      "frame-queue", po::value(&frame_queue)->default_value(frame_queue),
      "camera frames the write queue holds (2.4 MB each), [1, 256]")("quiet,q", po::bool_switch(&quiet),
                                                                     "no status lines");
  po::variables_map vm;
  const char* usage =
      "natlm record --out FILE.mcap [--domain N[:PROFILE]]... [--topic SPEC]... [--seconds S]";
  if (auto rc = natlm::cli::parseOptions(args, desc, vm, usage)) return *rc;
  if (out.empty()) {
    std::cerr << "natlm: the option '--out' is required\nusage: " << usage << "\n(see --help)\n";
    return natlm::cli::kUsageError;
  }
  std::vector<std::pair<int, std::string>> domains;  // (domain, participant profile)
  try {
    domains = natlm::record::parseDomainSpecs(domain_specs, participant);
  } catch (const std::invalid_argument& e) {
    std::cerr << "natlm: " << e.what() << "\nusage: " << usage << "\n";
    return natlm::cli::kUsageError;
  }
  if (frame_every < 1 || frame_every > 3600 || frame_queue < 1 || frame_queue > 256) {
    std::cerr << "natlm: --frame-every outside [1, 3600] or --frame-queue outside [1, 256]\nusage: " << usage
              << "\n";
    return natlm::cli::kUsageError;
  }
  if (profile_file.empty()) profile_file = natlm::cli::defaultConfigDir() + "/dds/local.xml";
  std::vector<natlm::record::TopicType> topics;
  try {
    if (topic_specs.empty()) topics = natlm::record::knownTopics();
    for (const auto& s : topic_specs) topics.push_back(natlm::record::resolveTopic(s));
    if (camera) topics.push_back(natlm::record::resolveTopic("natlm/camera"));
    if (inputs)
      for (const char* t : {"natlm/odometry", "natlm/features", "natlm/game_event"})
        topics.push_back(natlm::record::resolveTopic(t));
  } catch (const std::invalid_argument& e) {
    std::cerr << "natlm: --topic: " << e.what() << "\nusage: " << usage << "\n";
    return natlm::cli::kUsageError;
  }
  natlm::cli::onStopSignals(onRecordSignal);

  bool frames = false;
  for (const auto& t : topics) frames = frames || natlm::record::isFrameType(t.idl_type);
  natlm::record::Recorder recorder(out, queue, frames ? frame_queue : 0);
  std::vector<int> topic_index;
  for (const auto& t : topics) topic_index.push_back(recorder.addTopic(t));
  // Camera frames seen per (domain, topic) and sender (player key), for --frame-every.
  std::vector<std::unique_ptr<std::array<std::atomic<std::uint32_t>, 256>>> seen;
  std::vector<std::unique_ptr<natlm::dds::RawTap>> taps;
  for (const auto& [domain, profile] : domains) {
    natlm::dds::RawTapOptions o;
    o.profile_files = {profile_file};
    o.participant_profile = profile;
    o.domain_id = domain;
    o.reader_profile = reader_profile;
    o.reader_depth = depth;
    auto tap = std::make_unique<natlm::dds::RawTap>(o);
    for (std::size_t i = 0; i < topics.size(); ++i) {
      const bool frame = natlm::record::isFrameType(topics[i].idl_type);
      auto* counts = seen.emplace_back(std::make_unique<std::array<std::atomic<std::uint32_t>, 256>>()).get();
      const std::uint32_t every = frame ? static_cast<std::uint32_t>(frame_every) : 1;
      tap->subscribe(
          topics[i].topic, topics[i].idl_type,
          [&recorder, idx = topic_index[i], d = domain, counts, every](const natlm::dds::RawArrival& a) {
            if (every > 1 && a.size > 5 && (*counts)[a.data[5]].fetch_add(1) % every != 0) return;
            recorder.push(idx, d, a.data, a.size, a.publish_time_ns, a.receive_time_ns);
          });
    }
    taps.push_back(std::move(tap));
  }
  std::cout << "natlm record: recording " << topics.size() << " topic(s) on domain(s)";
  for (const auto& d : domains) std::cout << " " << d.first;
  std::cout << " into " << out << std::endl;

  const auto start = std::chrono::steady_clock::now();
  auto next_status = start + std::chrono::seconds(1);
  while (!g_stop.load()) {
    const auto now = std::chrono::steady_clock::now();
    if (seconds > 0.0 && now - start >= std::chrono::duration<double>(seconds)) break;
    if (now >= next_status) {
      next_status += std::chrono::seconds(1);
      if (!quiet) {
        const auto s = recorder.stats();
        std::cout << "natlm record: " << s.written << " written, " << s.channels << " channel(s), " << s.bytes
                  << " bytes, dropped " << s.dropped_queue_full << " (queue full)" << std::endl;
      }
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  std::uint64_t rejected = 0;
  for (const auto& t : taps) rejected += t->rejected();
  taps.clear();  // no more samples arrive
  recorder.finish();
  const auto s = recorder.stats();
  std::cout << "natlm record: " << out << ": " << s.written << " messages on " << s.channels
            << " channel(s), " << s.bytes << " bytes; dropped " << s.dropped_queue_full << " (queue full), "
            << (s.dropped_malformed + rejected) << " (malformed)" << std::endl;
  return 0;
}

}  // namespace

NATLM_REGISTER_COMMAND("record", "Record natlm's DDS topics into an MCAP file", record);
