// The fuzz targets as a regular test (any compiler): a corpus of valid encodings made here, each
// mutated (bit flips, truncation, extension), plus random inputs, all through the entry points.
// A broken property aborts the test binary. Deterministic seeds: a failure reproduces.
#include <gtest/gtest.h>

#include <random>
#include <vector>

#include <fastcdr/Cdr.h>
#include <fastcdr/FastBuffer.h>

#include "fuzz_targets.hpp"
#include "natlm/dds/convert.hpp"
#include "natlm/team/team_summary_codec.hpp"

using namespace natlm;

namespace {

template <class Idl>
std::vector<std::uint8_t> encode(std::uint8_t selector, const Idl& sample) {
  std::vector<char> buf(Idl::getMaxCdrSerializedSize() + 8);
  eprosima::fastcdr::FastBuffer fb(buf.data(), buf.size());
  eprosima::fastcdr::Cdr cdr(fb, eprosima::fastcdr::Cdr::DEFAULT_ENDIAN, eprosima::fastcdr::Cdr::DDS_CDR);
  cdr.serialize_encapsulation();
  sample.serialize(cdr);
  std::vector<std::uint8_t> out{selector};
  out.insert(out.end(), buf.begin(), buf.begin() + static_cast<long>(cdr.getSerializedDataLength()));
  return out;
}

std::vector<std::vector<std::uint8_t>> corpus() {
  HeadingLikelihood h;
  h.stamp_us = 10;
  h.player = 1;
  h.p.assign(360, 1.0f / 360.0f);
  idl::HeadingLikelihood ih;
  dds::toIdl(h, 0, ih);
  PoseHypotheses p;
  p.stamp_us = 10;
  p.player = 1;
  p.n = 1;
  p.hypotheses[0].weight = 1.0f;
  idl::PoseHypotheses ip;
  dds::toIdl(p, ip);
  ColourBands b;
  b.stamp_us = 10;
  b.player = 1;
  b.n = 2;
  idl::ColourBands ib;
  dds::toIdl(b, ib);
  TeamSummary s;
  s.stamp_us = 10;
  s.player = 1;
  s.n_modes = 1;
  s.modes[0] = VonMisesMode{90.0f, 10.0f, 0.5f};
  idl::TeamSummary is;
  dds::toIdl(s, is);
  return {encode(0, ih), encode(1, ip), encode(2, ib), encode(3, is)};
}

void mutateAndRun(const std::vector<std::uint8_t>& seed, int (*target)(const std::uint8_t*, std::size_t), int rounds,
                  std::mt19937& rng) {
  ASSERT_EQ(target(seed.data(), seed.size()), 0);
  for (int r = 0; r < rounds; ++r) {
    std::vector<std::uint8_t> m = seed;
    const int flips = 1 + static_cast<int>(rng() % 8);
    for (int f = 0; f < flips && m.size() > 1; ++f) m[1 + rng() % (m.size() - 1)] ^= static_cast<std::uint8_t>(1u << (rng() % 8));
    if (rng() % 4 == 0) m.resize(rng() % (m.size() + 1));          // truncated
    if (rng() % 8 == 0) m.resize(m.size() + rng() % 64, 0xFF);     // extended
    if (rng() % 8 == 0 && m.size() > 8) std::memset(m.data() + 5, 0xFF, 4);  // huge length / count fields
    target(m.data(), m.size());
  }
}

}  // namespace

TEST(FuzzReplay, VerifySampleSurvivesMutatedAndRandomInput) {
  std::mt19937 rng(12345);
  for (const auto& seed : corpus()) mutateAndRun(seed, &fuzz::verifySample, 3000, rng);
  for (int r = 0; r < 5000; ++r) {
    std::vector<std::uint8_t> m(rng() % 2000);
    for (auto& b : m) b = static_cast<std::uint8_t>(rng());
    fuzz::verifySample(m.data(), m.size());
  }
  SUCCEED();  // the property checks abort on failure
}

TEST(FuzzReplay, TeamSummaryDecoderSurvivesMutatedAndRandomInput) {
  std::mt19937 rng(777);
  TeamSummary s;
  s.stamp_us = 42;
  s.player = 2;
  s.n_modes = 3;
  const auto valid = team::encodeTeamSummary(s);
  const std::vector<std::uint8_t> seed(valid.begin(), valid.end());
  int decoded = 0;
  for (int r = 0; r < 20000; ++r) {
    std::vector<std::uint8_t> m = seed;
    m[rng() % m.size()] ^= static_cast<std::uint8_t>(1u << (rng() % 8));
    if (r % 2 == 0) {  // also fix the checksum, so the field checks behind it get exercised
      const auto crc = team::crc16(std::span<const std::uint8_t>(m.data(), 46));
      m[46] = static_cast<std::uint8_t>(crc & 0xFF);
      m[47] = static_cast<std::uint8_t>(crc >> 8);
    }
    TeamSummary d;
    decoded += team::decodeTeamSummary(m, d) == nullptr ? 1 : 0;
    fuzz::teamSummary(m.data(), m.size());
  }
  EXPECT_GT(decoded, 1000);  // the checksum-fixed half mostly decodes: the fields behind it are reached
  for (int r = 0; r < 5000; ++r) {
    std::vector<std::uint8_t> m(rng() % 100);
    for (auto& b : m) b = static_cast<std::uint8_t>(rng());
    fuzz::teamSummary(m.data(), m.size());
  }
}
