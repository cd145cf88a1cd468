// The fuzz targets as a regular test (any compiler): a corpus of valid encodings made here, each
// mutated (bit flips, truncation, extension), plus random inputs, all through the entry points.
// A broken property aborts the test binary. Deterministic seeds: a failure reproduces.
#include <gtest/gtest.h>

#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include <fastcdr/Cdr.h>
#include <fastcdr/FastBuffer.h>

#include "fuzz_targets.hpp"
#include "natlm/core/atomic_file.hpp"
#include "natlm/dds/convert.hpp"
#include "natlm/record/mcap_writer.hpp"
#include "natlm/ring/ring.hpp"
#include "natlm/team/survey_codec.hpp"
#include "natlm/team/team_summary_codec.hpp"
#include "scratch.hpp"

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
  std::vector<std::uint8_t> pixels(8 * 4 * 3);
  for (std::size_t i = 0; i < pixels.size(); ++i) pixels[i] = static_cast<std::uint8_t>(i * 37);
  CameraFrame f;
  f.stamp_us = 10;
  f.player = 1;
  f.image = ImageView{pixels.data(), 8, 4, 24, PixelFormat::kBgr8};
  f.intrinsics = CameraIntrinsics{8, 4, 7.0, 7.0, 3.5, 1.5, 0.5};
  f.horizon = HorizonLine{0.0, 2.0, 7.0, 2.0};
  f.n_occluders = 1;
  f.occluders[0] = ImageBox{1.0f, 1.0f, 3.0f, 2.0f};
  idl::CameraFrame iframe;
  dds::toIdl(f, 0, iframe);
  Odometry o{0.01, -0.002, 1.5, 10, 1};
  idl::Odometry io;
  dds::toIdl(o, 0, io);
  FieldFeatures ff;
  ff.stamp_us = 10;
  ff.player = 1;
  ff.n = 2;
  ff.features[0] = FieldFeature{FieldFeatureKind::kCorner, 2.0, 30.0, 0.1, 2.0};
  ff.features[1] = FieldFeature{FieldFeatureKind::kGoalpost, 4.5, -12.0, 0.2, 3.0};
  idl::FieldFeatures iff;
  dds::toIdl(ff, 0, iff);
  idl::GameEvent ie;
  dds::toIdl(GameEvent{10, 1, GameEvent::kPickedUp}, 0, ie);
  return {encode(0, ih),     encode(1, ip), encode(2, ib),  encode(3, is),
          encode(4, iframe), encode(5, io), encode(6, iff), encode(7, ie)};
}

void mutateAndRun(const std::vector<std::uint8_t>& seed, int (*target)(const std::uint8_t*, std::size_t),
                  int rounds, std::mt19937& rng) {
  ASSERT_EQ(target(seed.data(), seed.size()), 0);
  for (int r = 0; r < rounds; ++r) {
    std::vector<std::uint8_t> m = seed;
    const int flips = 1 + static_cast<int>(rng() % 8);
    for (int f = 0; f < flips && m.size() > 1; ++f)
      m[1 + rng() % (m.size() - 1)] ^= static_cast<std::uint8_t>(1u << (rng() % 8));
    if (rng() % 4 == 0) m.resize(rng() % (m.size() + 1));                    // truncated
    if (rng() % 8 == 0) m.resize(m.size() + rng() % 64, 0xFF);               // extended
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

// --- The committed seed corpus (tests/fuzz/corpus/<target>/): made here from valid encodings and
// small files; NATLM_UPDATE_CORPUS=1 rewrites it after a deliberate format change. The test checks
// that the committed seeds are current and runs every target over each, then over mutations of it.

namespace {

using Bytes = std::vector<std::uint8_t>;
using Target = int (*)(const std::uint8_t*, std::size_t);

Bytes bytesOf(const std::string& s) { return {s.begin(), s.end()}; }

Bytes readBytes(const std::filesystem::path& p);

std::map<std::string, std::vector<std::pair<std::string, Bytes>>> seeds() {
  std::map<std::string, std::vector<std::pair<std::string, Bytes>>> out;
  const auto samples = corpus();
  const char* kinds[] = {"heading", "pose",     "bands",    "summary",
                         "frame",   "odometry", "features", "game_event"};
  for (std::size_t i = 0; i < samples.size(); ++i) out["verify_sample"].emplace_back(kinds[i], samples[i]);

  TeamSummary s;
  s.stamp_us = 1'000'000;
  s.team = 3;
  s.player = 2;
  s.sequence = 7;
  s.x_m = 1.25f, s.y_m = -0.5f, s.theta_deg = 93.5f;
  s.n_modes = 2;
  s.modes[0] = VonMisesMode{90.0f, 12.0f, 0.6f};
  s.modes[1] = VonMisesMode{270.0f, 4.0f, 0.3f};
  const auto ts = team::encodeTeamSummary(s);
  out["team_summary"].emplace_back("two_modes", Bytes(ts.begin(), ts.end()));
  s.n_modes = 0;
  const auto ts0 = team::encodeTeamSummary(s);
  out["team_summary"].emplace_back("no_modes", Bytes(ts0.begin(), ts0.end()));

  team::SurveyChunk c;
  c.team = 3, c.player = 1, c.sequence = 11, c.view = 2, c.views = 6, c.chunk = 0, c.chunks = 2;
  c.x_m = 0.5f, c.y_m = 1.0f, c.heading_deg = 45.0f;
  c.n = 3;
  c.bands[0] = {20.0f, 10.0f, 100, 120, 130, true, false};
  c.bands[1] = {9.0f, -5.0f, 60, 128, 128, false, false};
  c.bands[2] = {-6.0f, -25.0f, 200, 110, 140, false, true};
  team::SurveyPayload p{};
  out["survey_chunk"].emplace_back(
      "three_bands", Bytes(p.begin(), p.begin() + static_cast<long>(team::encodeSurveyChunk(c, p))));
  c.n = 0;
  out["survey_chunk"].emplace_back(
      "empty_view", Bytes(p.begin(), p.begin() + static_cast<long>(team::encodeSurveyChunk(c, p))));

  team::SurveyDigest d;
  d.team = 3, d.player = 2, d.n = 2;
  d.players[0] = 1, d.players[1] = 3;
  d.views[0] = 0x3F, d.views[1] = 0x5;
  out["survey_digest"].emplace_back(
      "two_players", Bytes(p.begin(), p.begin() + static_cast<long>(team::encodeSurveyDigest(d, p))));

  out["dataset_csv"].emplace_back(
      "frames.csv",
      bytesOf("image,u0,v0,u1,v1,x,y,heading_deg,pitch_deg,roll_deg,centre_heading_deg,occluders\n"
              "images/a.png,0,119.5,319,119.5,0.5,-1,90,1.5,0,91.25,10 20 30 40\n"
              "images/b.png,0,100,319,100,,,,,,,\n"));
  out["dataset_csv"].emplace_back(
      "sequence.csv",
      bytesOf("t_s,robot,image,u0,v0,u1,v1,odom_dx_m,odom_dy_m,odom_dtheta_deg,x,y,heading_deg,centre_"
              "heading_deg,kidnapped,head_yaw_deg\n"
              "0.000,1,images/r1_00000.png,0,119,319,121,0.010,0.000,0.5,0.1,0.2,30,31,0,-12.5\n"
              "0.033,2,,,,,,0.010,0.001,0.0,1.0,-1.0,180,,1,0\n"));
  out["dataset_yml"].emplace_back(
      "dataset.yml",
      bytesOf("%YAML:1.0\n---\nname: \"fuzz\"\ncamera:\n   width: 320\n   height: 240\n   fx: 299.0\n"
              "   fy: 299.0\n   cx: 159.5\n   cy: 119.5\n   height_m: 0.5\nring_frames: \"ring_frames.csv\"\n"
              "frames: \"frames.csv\"\nfield:\n   length_m: 9.0\n   width_m: 6.0\n"));
  for (const char* name : {"horizon.yml", "ring.yml"}) {
    std::ifstream in(std::string(NATLM_SOURCE_DIR) + "/config/" + name, std::ios::binary);
    out["config"].emplace_back(name, Bytes(std::istreambuf_iterator<char>(in), {}));
  }

  ring::Ring r;
  r.resolution_deg = 45.0, r.bins = 8, r.rows = 2;
  r.row_offset_px = {-1.0f, 1.0f};
  for (int k = 0; k < 16; ++k) {
    r.y.push_back(static_cast<float>(10 * k));
    r.u.push_back(128.0f);
    r.v.push_back(static_cast<float>(100 + k));
  }
  r.weight.assign(8, 1.0f);
  r.weight[3] = 0.0f;
  r.stability.assign(8, 0.5f);
  r.distance_m = {4, 4, 5, 0, 6, 6, 5, 4};
  const natlm::testsupport::ScratchDir scratch;
  for (const char* name : {"ring.yml", "ring.json"}) {
    ring::saveRing(r, scratch.file(name));
    std::ifstream in(scratch.file(name), std::ios::binary);
    out["ring_file"].emplace_back(name, Bytes(std::istreambuf_iterator<char>(in), {}));
  }

  out["results_line"].emplace_back("results.jsonl",
                                   bytesOf("{\"image\": \"images/a.png\", \"method\": \"default\", "
                                           "\"likelihood\": [0.1, 0.2, 0.3, 0.4], \"elapsed_us\": 41.7, "
                                           "\"confidence\": 0.5, \"modes\": [[90.0, 0.6, 10.0]]}\n"
                                           "{\"image\": \"images/b.png\", \"method\": \"default\", "
                                           "\"likelihood\": [0.25, 0.25, 0.25, 0.25], \"elapsed_us\": 0}\n"));
  out["results_line"].emplace_back("poses.jsonl",
                                   bytesOf("{\"t_s\": 1.23, \"robot\": 2, \"x\": 0.51, \"y\": -1.20, "
                                           "\"heading_deg\": 87.0, \"hypotheses\": 3, \"weight\": 0.91}\n"));

  {  // a natlm record log of two channels, finished (footer and summary) and cut off in a message
    const std::string path = scratch.file("seed.mcap");
    record::McapWriter w(path, "natlm-fuzz");
    const auto s1 = w.addSchema("natlm::idl::TeamSummary", "omgidl",
                                "module natlm { module idl { struct TeamSummary { @key octet team; @key "
                                "octet player; octet payload[72]; }; }; };");
    const auto c1 =
        w.addChannel(s1, "natlm/team/summary", "cdr", {{"domain", "43"}, {"team", "0"}, {"player", "2"}});
    const auto c2 =
        w.addChannel(s1, "natlm/team/summary", "cdr", {{"domain", "43"}, {"team", "0"}, {"player", "3"}});
    Bytes m(78, 0);
    m[1] = 1;
    for (int k = 0; k < 3; ++k) {
      m[5] = static_cast<std::uint8_t>(2 + k % 2);
      m[10] = static_cast<std::uint8_t>(k);
      w.addMessage(k % 2 ? c2 : c1, static_cast<std::uint32_t>(k / 2),
                   1000000u * static_cast<std::uint64_t>(k + 1), 999000u, m.data(), m.size());
    }
    w.finish();
    const Bytes file = readBytes(path);
    out["mcap_file"].emplace_back("two_channels.mcap", file);
    out["mcap_file"].emplace_back("cut.mcap",
                                  Bytes(file.begin(), file.begin() + static_cast<long>(file.size() / 2)));
  }
  return out;
}

const std::map<std::string, Target>& targets() {
  static const std::map<std::string, Target> t = {
      {"verify_sample", &fuzz::verifySample},
      {"team_summary", &fuzz::teamSummary},
      {"survey_chunk", &fuzz::surveyChunk},
      {"survey_digest", &fuzz::surveyDigest},
      {"dataset_csv", &fuzz::datasetCsv},
      {"dataset_yml", &fuzz::datasetYml},
      {"config", &fuzz::config},
      {"ring_file", &fuzz::ringFile},
      {"results_line", &fuzz::resultsLine},
      {"mcap_file", &fuzz::mcapFile},
  };
  return t;
}

Bytes readBytes(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  return Bytes(std::istreambuf_iterator<char>(in), {});
}

}  // namespace

TEST(FuzzCorpus, EveryTargetHasCurrentCommittedSeeds) {
  const std::filesystem::path root(NATLM_FUZZ_CORPUS);
  const bool update = std::getenv("NATLM_UPDATE_CORPUS") != nullptr;
  const auto all = seeds();
  for (const auto& [target, fn] : targets()) {
    (void)fn;
    ASSERT_TRUE(all.count(target)) << target;
    for (const auto& [name, bytes] : all.at(target)) {
      const auto file = root / target / name;
      if (update) {
        std::filesystem::create_directories(file.parent_path());
        natlm::writeFileAtomic(file.string(), bytes);
      }
      ASSERT_TRUE(std::filesystem::exists(file)) << file << " missing (NATLM_UPDATE_CORPUS=1 writes it)";
      if (target == "verify_sample" && name == "summary") {  // (sealed: its counter is the time of sealing)
        EXPECT_EQ(readBytes(file).size(), bytes.size()) << file << " is out of date (NATLM_UPDATE_CORPUS=1)";
        continue;
      }
      EXPECT_EQ(readBytes(file), bytes) << file << " is out of date (NATLM_UPDATE_CORPUS=1 rewrites it)";
    }
  }
}

TEST(FuzzCorpus, EveryTargetSurvivesItsSeedsAndTheirMutations) {
  const std::filesystem::path root(NATLM_FUZZ_CORPUS);
  std::mt19937 rng(2024);
  for (const auto& [target, fn] : targets()) {
    int files = 0;
    for (const auto& e : std::filesystem::directory_iterator(root / target)) {
      const Bytes seed = readBytes(e.path());
      ++files;
      mutateAndRun(seed, fn, 300, rng);
    }
    EXPECT_GT(files, 0) << target;
  }
}
