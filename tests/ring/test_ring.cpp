// Ring stitching across the seam, gaps, and ring files.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <random>

#include "mutate.hpp"
#include "natlm/core/error.hpp"
#include "natlm/ring/ring.hpp"
#include "refusals.hpp"
#include "scratch.hpp"
#include "synthetic.hpp"

using namespace natlm;

TEST(Ring, StitchesNineViewsAcrossTheSeam) {
  const auto world = test::SegmentWorld::random(7, 20);
  ring::RingBuildReport rep;
  std::vector<HorizonScan> scans;
  std::vector<ring::CalibrationView> views;
  const double half = std::atan2(159.5, 299.0) * kDegPerRad;
  for (int i = 0; i < 9; ++i) scans.push_back(test::scanOf(world, 40.0 * i - half, 320, 299.0, 3));
  for (int i = 0; i < 9; ++i) views.push_back({&scans[static_cast<std::size_t>(i)], 40.0 * i - half});
  const auto ring = ring::buildRing(views, 0.25, &rep);
  EXPECT_EQ(ring.bins, 1440);
  EXPECT_EQ(rep.gap_bins, 0);
  // Bins well inside segments carry the segment's colour, including just either side of 0/360.
  for (double deg : {0.5, 359.5, 90.0, 200.0}) {
    const int k = static_cast<int>(deg / 0.25);
    const auto s = static_cast<std::size_t>(world.at(deg));
    if (std::fabs(world.start_deg[s] - deg) < 1.0) continue;
    EXPECT_NEAR(ring.y[ring.at(1, k)], world.y[s], 1.0) << deg;
    EXPECT_NEAR(ring.v[ring.at(1, k)], world.v[s], 1.0) << deg;
  }
  EXPECT_LT(rep.mean_overlap_disagreement, 5.0);
}

TEST(Ring, ReportsGaps) {
  const auto world = test::SegmentWorld::random(8, 20);
  std::vector<HorizonScan> scans;
  std::vector<ring::CalibrationView> views;
  for (int i = 0; i < 4; ++i) scans.push_back(test::scanOf(world, 90.0 * i, 320, 299.0, 1));
  for (int i = 0; i < 4; ++i) views.push_back({&scans[static_cast<std::size_t>(i)], 90.0 * i});
  ring::RingBuildReport rep;
  const auto ring = ring::buildRing(views, 0.5, &rep);
  // Each view covers 2 * atan(159.5/299) = 56.2 deg: four of them leave 4 gaps of ~33.8 deg.
  EXPECT_NEAR(rep.largest_gap_deg, 90.0 - 56.2, 1.5);
  EXPECT_NEAR(rep.gap_bins * 0.5, 4 * (90.0 - 56.2), 6.0);
  EXPECT_FALSE(ring.valid(static_cast<int>(45.0 / 0.5)));
}

TEST(RingFile, RoundTripsAndRejectsCorruptFiles) {
  const auto ring = test::ringOf(test::SegmentWorld::random(9, 12), 1.0, 3);
  const natlm::testsupport::ScratchDir scratch;
  const std::filesystem::path dir = scratch.path();
  const std::string path = (dir / "ring.yml").string();
  ring::saveRing(ring, path);
  const auto back = ring::loadRing(path);
  EXPECT_EQ(back.bins, ring.bins);
  EXPECT_EQ(back.rows, ring.rows);
  EXPECT_EQ(back.y, ring.y);
  EXPECT_EQ(back.weight, ring.weight);
  // Truncated: half of the file.
  std::ifstream in(path);
  std::string text((std::istreambuf_iterator<char>(in)), {});
  const std::string cut = (dir / "cut.yml").string();
  std::ofstream(cut) << text.substr(0, text.size() / 2);
  try {
    ring::loadRing(cut);
    FAIL() << "a truncated ring loaded";
  } catch (const InputError& e) {
    natlm::testsupport::noteRefusal(e.what());
    EXPECT_NE(std::string(e.what()).find("cut.yml"), std::string::npos) << e.what();
  }
  const std::string other = (dir / "other.yml").string();
  std::ofstream(other) << "%YAML:1.0\n---\nfoo: 1\n";
  EXPECT_THROW(ring::loadRing(other), InputError);
  EXPECT_THROW(ring::loadRing((dir / "missing.yml").string()), InputError);
  std::filesystem::remove_all(dir);
}

TEST(RingFile, SavingAnInconsistentRingNamesTheArrayAndWritesNothing) {
  // A ring assembled by a firmware's own code: short arrays are refused (never read past), a ring
  // without stability is saved as stable everywhere.
  const natlm::testsupport::ScratchDir scratch;
  const std::filesystem::path dir = scratch.path();
  const std::string path = (dir / "r.yml").string();
  auto ring = test::ringOf(test::SegmentWorld::random(9, 12), 1.0, 3);
  ring.stability.clear();
  ring::saveRing(ring, path);
  const auto back = ring::loadRing(path);
  EXPECT_EQ(back.stability, std::vector<float>(static_cast<std::size_t>(ring.bins), 1.0f));
  std::filesystem::remove(path);
  for (const char* field : {"y", "u", "v", "weight", "row_offset_px", "distance_m"}) {
    auto bad = ring;
    const std::string f = field;
    if (f == "y") bad.y.pop_back();
    if (f == "u") bad.u.resize(3);
    if (f == "v") bad.v.clear();
    if (f == "weight") bad.weight.push_back(1.0f);
    if (f == "row_offset_px") bad.row_offset_px.pop_back();
    if (f == "distance_m") bad.distance_m.assign(5, 4.0f);
    try {
      ring::saveRing(bad, path);
      ADD_FAILURE() << "saved a ring with a bad " << f;
    } catch (const InputError& e) {
      natlm::testsupport::noteRefusal(e.what());
      EXPECT_EQ(e.field(), f) << e.what();
    }
    EXPECT_FALSE(std::filesystem::exists(path)) << f;
  }
  std::filesystem::remove_all(dir);
}

TEST(RingFile, AFileWithANegativeWeightNamesTheFileAndTheField) {
  // What findRingProblem refuses loadRing refuses too, so a loaded ring passes every prepare().
  const natlm::testsupport::ScratchDir scratch;
  const std::filesystem::path dir = scratch.path();
  const std::string path = (dir / "neg.yml").string();
  auto ring = test::ringOf(test::SegmentWorld::random(9, 12), 1.0, 3);
  ring::saveRing(ring, path);
  std::ifstream in(path);
  std::string text((std::istreambuf_iterator<char>(in)), {});
  in.close();
  const auto at = text.find("weight:");
  ASSERT_NE(at, std::string::npos);
  const auto data = text.find("data: [", at);
  ASSERT_NE(data, std::string::npos);
  const auto first = text.find_first_of("0123456789.", data + 7);
  ASSERT_NE(first, std::string::npos);
  text.insert(first, "-");  // the first weight made negative
  std::ofstream(path) << text;
  try {
    ring::loadRing(path);
    ADD_FAILURE() << "loaded a negative weight";
  } catch (const InputError& e) {
    natlm::testsupport::noteRefusal(e.what());
    EXPECT_NE(std::string(e.what()).find("neg.yml"), std::string::npos) << e.what();
    EXPECT_EQ(e.field(), "weight") << e.what();
  }
  std::filesystem::remove_all(dir);
}

TEST(RingFile, MutatedFilesLoadOrNameTheFile) {
  // A ring file with distances, mutated many ways: it loads into a consistent ring or fails with an
  // InputError naming the file, never with anything else.
  auto ring = test::ringOf(test::SegmentWorld::random(10, 12), 5.0, 3);
  ring.distance_m.assign(static_cast<std::size_t>(ring.bins), 6.5f);
  const natlm::testsupport::ScratchDir scratch;
  const std::filesystem::path dir = scratch.path();
  const std::string good = (dir / "good.yml").string(), bad = (dir / "bad.yml").string();
  ring::saveRing(ring, good);
  std::ifstream in(good);
  const std::string text((std::istreambuf_iterator<char>(in)), {});
  static const std::string alphabet = ":,[]-.e0123456789 \n\"abc";
  std::mt19937 rng(5);
  for (int i = 0; i < 300; ++i) {
    std::ofstream(bad) << natlm::testsupport::mutate(text, rng, alphabet);
    try {
      const auto r = ring::loadRing(bad);
      ASSERT_EQ(r.y.size(), static_cast<std::size_t>(r.bins * r.rows));
      ASSERT_EQ(r.weight.size(), static_cast<std::size_t>(r.bins));
      ASSERT_TRUE(r.distance_m.empty() || r.distance_m.size() == static_cast<std::size_t>(r.bins));
    } catch (const InputError& e) {
      natlm::testsupport::noteRefusal(e.what());
      ASSERT_NE(std::string(e.what()).find("bad.yml"), std::string::npos) << e.what();
    }
  }
  std::filesystem::remove_all(dir);
}

TEST(Ring, BandMismatchIsNamed) {
  ring::Ring r;
  for (int i = 0; i < 45; ++i) r.row_offset_px.push_back(static_cast<float>(2 * i - 44));
  r.rows = 45;
  EXPECT_TRUE(ring::bandMismatch(r, 45, 2.0).empty());
  EXPECT_TRUE(ring::bandMismatch(r, 63, 2.0).empty());  // a taller band still covers it
  const std::string m = ring::bandMismatch(r, 9, 2.0);
  EXPECT_NE(m.find("-44.0 to 44.0"), std::string::npos) << m;
  EXPECT_NE(m.find("rebuild the ring"), std::string::npos) << m;
}
