#pragma once
// Shared by the DDS tests and their peer process: deterministic samples (so two processes can
// compare bit for bit), per-test domain ids, bus options over the project's profiles.
#include <cmath>
#include <cstdint>
#include <cstring>
#include <functional>
#include <string>

#include "natlm/dds/dds_bus.hpp"
#include "natlm/interfaces/representations.hpp"
#include "test_domains.hpp"

namespace natlm::dds::test {

/// A domain of this test process's own (test_domains.hpp).
using natlm::testsupport::domainFor;

/// Sample k of a stream: distinct, valid, reproducible bins (an LCG seeded by k), stamp 1e6 + k.
inline HeadingLikelihood makeSample(int k, std::uint8_t player = 1) {
  HeadingLikelihood h;
  h.stamp_us = 1'000'000 + k;
  h.player = player;
  h.p.resize(360);
  std::uint64_t s = 0x9E3779B97F4A7C15ull * static_cast<std::uint64_t>(k + 1);
  double sum = 0.0;
  for (auto& x : h.p) {
    s = s * 6364136223846793005ull + 1442695040888963407ull;
    x = static_cast<float>((s >> 40) % 1000 + 1);
    sum += x;
  }
  for (auto& x : h.p) x = static_cast<float>(x / sum);
  h.confidence = static_cast<float>(k % 100) / 100.0f;
  h.camera_yaw_deg = static_cast<float>(k % 361) - 180.0f;
  h.n_modes = 1;
  h.modes[0] = HeadingMode{static_cast<float>(k % 360), 0.25f, 7.5f};
  return h;
}

inline bool bitEqual(const HeadingLikelihood& a, const HeadingLikelihood& b) {
  return a.stamp_us == b.stamp_us && a.player == b.player && a.p.size() == b.p.size() &&
         std::memcmp(a.p.data(), b.p.data(), a.p.size() * sizeof(float)) == 0 &&
         std::memcmp(&a.confidence, &b.confidence, sizeof(float)) == 0 &&
         std::memcmp(&a.camera_yaw_deg, &b.camera_yaw_deg, sizeof(float)) == 0 && a.n_modes == b.n_modes &&
         std::memcmp(a.modes.data(), b.modes.data(), sizeof(a.modes)) == 0;
}

/// Options over config/dds/local.xml. `reliable` picks the reliable profiles (ordered, lossless).
inline DdsBusOptions localOptions(const std::string& participant, int domain, bool reliable) {
  DdsBusOptions o;
  o.profile_files = {std::string(NATLM_SOURCE_DIR) + "/config/dds/local.xml"};
  o.participant_profile = participant;
  o.domain_id = domain;
  o.default_qos = reliable ? TopicQos{"natlm_reliable_writer", "natlm_reliable_reader", 0.0}
                           : TopicQos{"natlm_sensor_writer", "natlm_sensor_reader", 66.0};
  o.verify.known_players = 0x3Eu;  // players 1..5
  return o;
}

}  // namespace natlm::dds::test
