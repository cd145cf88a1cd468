// natlm_bands_peer: robot B (player 2) of the integration test. Publishes its bands on the team
// topic, then two hostile ColourBands samples, waits for robot A's bands, builds the landmark map
// from the two messages and writes it to OUT_FILE ("kind x_m y_m support" per line).
//   natlm_bands_peer PARTICIPANT DOMAIN OUT_FILE
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <optional>
#include <string>

#include "bands_scene.hpp"
#include "natlm/dds/convert.hpp"
#include "natlm/dds/dds_bus.hpp"

using namespace natlm;
using namespace natlm::landmarks;
using namespace std::chrono_literals;

int main(int argc, char** argv) {
  if (argc < 4) {
    std::fprintf(stderr, "usage: natlm_bands_peer PARTICIPANT DOMAIN OUT_FILE\n");
    return 2;
  }
  try {
    const LandmarksParams p = bands_test::params();
    dds::DdsBusOptions o;
    o.profile_files = {std::string(NATLM_SOURCE_DIR) + "/config/dds/local.xml"};
    o.participant_profile = argv[1];
    o.domain_id = std::atoi(argv[2]);
    o.team = bands_test::kTeam;
    o.default_qos = {"natlm_reliable_writer", "natlm_reliable_reader"};
    o.verify.known_players = 0x06u;  // players 1 and 2
    dds::DdsBus bus(o);
    std::optional<ColourBands> teammate;
    bus.subscribe<ColourBands>(bands_test::kTopic, [&](const ColourBands& m) { teammate = m; });
    bus.advertise(bands_test::kTopic, RepresentationName<ColourBands>::value);
    if (!bus.waitForMatch(bands_test::kTopic, 1, 10000ms)) {
      std::fprintf(stderr, "natlm_bands_peer: no teammate matched within 10 s\n");
      return 3;
    }
    const ColourBands own = bands_test::messageOf(2, p);
    bus.publish(bands_test::kTopic, own);
    // Hostile input: one NaN bearing (fails verify), one band count beyond the IDL array.
    idl::ColourBands bad;
    dds::toIdl(own, bad);
    bad.bands()[0].bearing_start_deg(std::nanf(""));
    bus.publishIdl(bands_test::kTopic, bad);
    dds::toIdl(own, bad);
    bad.n_bands(40);
    bus.publishIdl(bands_test::kTopic, bad);

    const auto end = std::chrono::steady_clock::now() + 10s;
    while (!teammate && std::chrono::steady_clock::now() < end) {
      bus.waitForData(20ms);
      bus.poll();
    }
    if (!teammate) {
      std::fprintf(stderr, "natlm_bands_peer: no bands from the teammate within 10 s\n");
      return 4;
    }
    const std::vector<Landmark> map = bands_test::mapFromMessages(*teammate, own, p);
    std::FILE* f = std::fopen(argv[3], "w");
    if (!f) {
      std::fprintf(stderr, "natlm_bands_peer: cannot write %s\n", argv[3]);
      return 5;
    }
    for (const Landmark& l : map)
      std::fprintf(f, "%d %.9f %.9f %d\n", static_cast<int>(l.kind), l.x_m, l.y_m, l.support);
    std::fclose(f);
    if (!bus.waitForAcknowledgments(bands_test::kTopic, 5000ms)) {
      std::fprintf(stderr, "natlm_bands_peer: samples not acknowledged within 5 s\n");
      return 6;
    }
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "natlm_bands_peer: %s\n", e.what());
    return 1;
  }
}
