// natlm_dds_peer: the other process of the DDS tests. Publishes a deterministic stream of
// HeadingLikelihood samples (dds_test_support.hpp) on a topic, optionally through a DropBus, or a
// fixed list of hostile samples, then waits for acknowledgments and exits.
//   natlm_dds_peer PARTICIPANT DOMAIN TOPIC COUNT RATE_HZ MODE [DROP_FRACTION]
//   MODE: reliable | sensor | forever (sensor QoS until killed) | hostile
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>
#include <thread>

#include "dds_test_support.hpp"
#include "natlm/dds/convert.hpp"
#include "natlm/dds/drop_bus.hpp"

using namespace natlm;
using namespace natlm::dds;

namespace {

void hostile(DdsBus& bus, const std::string& topic) {
  // Eight malformed samples, then five good ones (players 1..5). Each bad one breaks one check.
  idl::HeadingLikelihood good;
  toIdl(test::makeSample(0), 0, good);
  auto bad = [&](auto mutate) {
    idl::HeadingLikelihood s = good;
    mutate(s);
    bus.publishIdl(topic, s);
  };
  bad([](idl::HeadingLikelihood& s) { s.p()[17] = std::nanf(""); });              // NaN bin
  bad([](idl::HeadingLikelihood& s) { s.p()[3] = -0.01f; });                      // negative
  bad([](idl::HeadingLikelihood& s) { s.p()[5] += 0.5f; });                       // not normalised
  bad([](idl::HeadingLikelihood& s) { s.player(9); });                            // unknown sender
  bad([](idl::HeadingLikelihood& s) { s.stamp_us(-5); });                         // insane stamp
  bad([](idl::HeadingLikelihood& s) { s.n_modes(200); });                         // oversized count
  bad([](idl::HeadingLikelihood& s) { s.confidence(std::numeric_limits<float>::infinity()); });
  bad([](idl::HeadingLikelihood& s) { s.modes()[0].centre_heading_deg(1e9f); });  // mode out of range
  for (int k = 1; k <= 5; ++k) bus.publish(topic, test::makeSample(k, static_cast<std::uint8_t>(k)));
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 7) {
    std::fprintf(stderr, "usage: natlm_dds_peer PARTICIPANT DOMAIN TOPIC COUNT RATE_HZ MODE [DROP]\n");
    return 2;
  }
  try {
    const std::string participant = argv[1], topic = argv[3], mode = argv[6];
    const int domain = std::atoi(argv[2]), count = std::atoi(argv[4]);
    const double rate_hz = std::atof(argv[5]);
    const double drop = argc > 7 ? std::atof(argv[7]) : 0.0;
    const auto t0 = std::chrono::steady_clock::now();
    DdsBus bus(test::localOptions(participant, domain, mode == "reliable" || mode == "hostile"));
    bus.advertise(topic, RepresentationName<HeadingLikelihood>::value);
    if (!bus.waitForMatch(topic, 1, std::chrono::milliseconds(10000))) {
      std::fprintf(stderr, "natlm_dds_peer: no subscriber matched within 10 s\n");
      return 3;
    }
    std::printf("matched_ms=%.1f\n", std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
    std::fflush(stdout);
    if (mode == "hostile") {
      hostile(bus, topic);
    } else {
      DropBus lossy(bus, drop, 7);
      const auto period = std::chrono::duration<double>(1.0 / rate_hz);
      auto next = std::chrono::steady_clock::now();
      for (int k = 0; mode == "forever" || k < count; ++k) {
        lossy.publish(topic, test::makeSample(k));
        next += std::chrono::duration_cast<std::chrono::steady_clock::duration>(period);
        std::this_thread::sleep_until(next);
      }
    }
    if (!bus.waitForAcknowledgments(topic, std::chrono::milliseconds(5000))) std::fprintf(stderr, "natlm_dds_peer: not all acknowledged\n");
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "natlm_dds_peer: %s\n", e.what());
    return 1;
  }
}
