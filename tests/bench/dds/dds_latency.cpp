// natlm_dds_latency: publisher -> subscriber latency between two processes over Fast DDS, the
// figures of docs/topics.md. The subscriber (this process) re-executes itself as the publisher.
// Latency = delivery to the subscriber's callback (after take, conversion and verify()) minus the
// sample's stamp, set just before publish() (same host, same system clock). Also prints the time
// from starting the publisher process to the first sample, and the team summary's size.
//   natlm_dds_latency [--seconds-30hz S] [--seconds-1khz S]
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <thread>
#include <vector>

#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include "natlm/dds/convert.hpp"
#include "natlm/dds/dds_bus.hpp"
#include "natlm/team/team_summary_codec.hpp"

extern char** environ;

using namespace natlm;
using namespace natlm::dds;
using namespace natlm::team;
using Clock = std::chrono::steady_clock;

namespace {

std::int64_t systemUs() {
  return std::chrono::duration_cast<std::chrono::microseconds>(std::chrono::system_clock::now().time_since_epoch()).count();
}

DdsBusOptions options(const std::string& participant, int domain) {
  DdsBusOptions o;
  o.profile_files = {std::string(NATLM_SOURCE_DIR) + "/config/dds/local.xml"};
  o.participant_profile = participant;
  o.domain_id = domain;
  o.default_qos = {"natlm_sensor_writer", "natlm_sensor_reader"};  // the heading topic's QoS
  return o;
}

HeadingLikelihood sample() {
  HeadingLikelihood h;
  h.player = 1;
  h.p.assign(360, 1.0f / 360.0f);
  return h;
}

int publish(const std::string& participant, int domain, const std::string& topic, double rate_hz, int count) {
  DdsBus bus(options(participant, domain));
  bus.advertise(topic, "HeadingLikelihood");
  if (!bus.waitForMatch(topic, 1, std::chrono::milliseconds(10000))) return 3;
  HeadingLikelihood h = sample();
  const auto period = std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(1.0 / rate_hz));
  auto next = Clock::now();
  for (int k = 0; k < count; ++k) {
    h.stamp_us = systemUs();
    bus.publish(topic, h);
    next += period;
    std::this_thread::sleep_until(next);
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(200));  // let the last samples land
  return 0;
}

double percentile(std::vector<double> v, double q) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  return v[static_cast<std::size_t>(q * static_cast<double>(v.size() - 1))];
}

void measure(const char* self, const std::string& participant, double rate_hz, double seconds, int domain) {
  const std::string topic = "natlm/latency/" + std::to_string(domain);
  const int count = static_cast<int>(rate_hz * seconds);
  DdsBus bus(options(participant, domain));
  std::vector<double> lat_us;
  lat_us.reserve(static_cast<std::size_t>(count));
  Clock::time_point first{};
  bus.subscribe<HeadingLikelihood>(topic, [&](const HeadingLikelihood& h) {
    if (lat_us.empty()) first = Clock::now();
    lat_us.push_back(static_cast<double>(systemUs() - h.stamp_us));
  });
  std::vector<std::string> args{self, "--publish", participant, std::to_string(domain), topic, std::to_string(rate_hz),
                                std::to_string(count)};
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  const auto spawned = Clock::now();
  pid_t pid = -1;
  if (posix_spawn(&pid, self, nullptr, nullptr, argv.data(), environ) != 0) {
    std::fprintf(stderr, "cannot start the publisher\n");
    return;
  }
  const auto end = spawned + std::chrono::duration<double>(seconds + 15.0);
  int status = 0;
  bool exited = false;
  while (Clock::now() < end && !exited) {
    bus.waitForData(std::chrono::milliseconds(5));
    bus.poll();
    exited = waitpid(pid, &status, WNOHANG) == pid;
  }
  bus.poll();
  if (!exited) {
    kill(pid, SIGKILL);
    waitpid(pid, &status, 0);
  }
  // The first samples include discovery settling; report the steady state after the first 5 %.
  std::vector<double> steady(lat_us.begin() + static_cast<long>(lat_us.size() / 20), lat_us.end());
  std::printf("| %-4s | %6.0f Hz | %5zu / %5d | %8.1f | %8.1f | %8.1f | %10.1f |\n", participant.substr(12).c_str(), rate_hz,
              lat_us.size(), count, percentile(steady, 0.5), percentile(steady, 0.99),
              steady.empty() ? 0.0 : *std::max_element(steady.begin(), steady.end()),
              lat_us.empty() ? -1.0 : std::chrono::duration<double, std::milli>(first - spawned).count());
  std::fflush(stdout);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc >= 7 && std::string(argv[1]) == "--publish")
    return publish(argv[2], std::atoi(argv[3]), argv[4], std::atof(argv[5]), std::atoi(argv[6]));
  double s30 = 10.0, s1k = 3.0;
  for (int i = 1; i + 1 < argc; i += 2) {
    if (std::string(argv[i]) == "--seconds-30hz") s30 = std::atof(argv[i + 1]);
    if (std::string(argv[i]) == "--seconds-1khz") s1k = std::atof(argv[i + 1]);
  }
  const int base = static_cast<int>(::getpid() % 200);
  std::printf("HeadingLikelihood: CDR %zu bytes max; TeamSummary: payload %zu bytes, CDR sample %zu bytes max\n\n",
              idl::HeadingLikelihood::getMaxCdrSerializedSize() + 4, kTeamSummaryBytes,
              idl::TeamSummary::getMaxCdrSerializedSize() + 4);
  std::printf("| path | rate      | received      | p50 us   | p99 us   | max us   | first ms   |\n");
  std::printf("| ---- | --------- | ------------- | -------- | -------- | -------- | ---------- |\n");
  int d = 0;
  for (const char* participant : {"natlm_local_shm", "natlm_local_udp"}) {
    measure(argv[0], participant, 30.0, s30, base + d++);
    measure(argv[0], participant, 1000.0, s1k, base + d++);
  }
  return 0;
}
