// Mutated dataset tables and dataset.yml: every input either loads (bad rows reported, none
// crashing) or fails with natlm's InputError naming the file. Deterministic seeds: a failure reproduces.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <random>
#include <string>

#include "fixture.hpp"
#include "mutate.hpp"
#include "natlm/core/error.hpp"
#include "natlm/dataset/csv.hpp"
#include "natlm/dataset/dataset.hpp"
#include "refusals.hpp"

using namespace natlm;

namespace {
const std::string kAlphabet = ",\n\r\"-.e0123456789nanifNaNInf \t;#";
std::string mutate(const std::string& s, std::mt19937& rng) {
  return natlm::testsupport::mutate(s, rng, kAlphabet, 6);
}
}  // namespace

TEST(DatasetFuzz, MutatedCsvTextParsesOrNamesItsOrigin) {
  const std::string good =
      "image,u0,v0,u1,v1,x,y,heading_deg,pitch_deg,roll_deg,centre_heading_deg\n"
      "images/a.png,0,12.5,319,14,0.5,-1,90,1.5,0,91.25\n"
      "images/b.png,0,100,319,100,,,,,,\n";
  std::mt19937 rng(20261214);
  int parsed = 0, rejected = 0;
  for (int i = 0; i < 3000; ++i) {
    const std::string text = mutate(good, rng);
    try {
      const auto t = dataset::CsvTable::parse(text, "fuzz.csv");
      ++parsed;
      rejected += t.skipped().empty() ? 0 : 1;  // (a malformed row is skipped, the rest kept)
      for (const auto& m : t.skipped()) ASSERT_EQ(m.rfind("fuzz.csv:", 0), 0u) << m;
      for (std::size_t r = 0; r < t.rows(); ++r) {
        if (!t.hasColumn("x")) break;
        try {
          (void)t.optionalNumber(r, "x");  // a number, empty, or InputError: never garbage
        } catch (const InputError& e) {
          natlm::testsupport::noteRefusal(e.what());
          ASSERT_NE(std::string(e.what()).find("fuzz.csv"), std::string::npos) << e.what();
        }
      }
    } catch (const InputError& e) {
      natlm::testsupport::noteRefusal(e.what());
      ++rejected;
      ASSERT_NE(std::string(e.what()).find("fuzz.csv"), std::string::npos) << e.what();
    }
  }
  EXPECT_GT(parsed, 100);
  EXPECT_GT(rejected, 100);
}

TEST(DatasetFuzz, MutatedDatasetFolderLoadsOrNamesTheFile) {
  const auto d = test::tempDir("dsfuzz");
  test::writeYaml(d);
  std::string yml;
  {
    std::ifstream in(d / "dataset.yml");
    yml.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  }
  const std::string frames =
      "image,u0,v0,u1,v1,x,y,heading_deg,pitch_deg,roll_deg,centre_heading_deg\n"
      "images/a.png,0,12,319,14,0.5,-1,90,1.5,0,91\n";
  const std::string ring = "image,u0,v0,u1,v1,x,y,heading_deg\nimages/r.png,0,119.5,319,119.5,0,0,0\n";
  std::mt19937 rng(7);
  for (int i = 0; i < 400; ++i) {
    const int which = i % 3;
    std::ofstream(d / "dataset.yml") << (which == 0 ? mutate(yml, rng) : yml);
    std::ofstream(d / "frames.csv") << (which == 1 ? mutate(frames, rng) : frames);
    std::ofstream(d / "ring_frames.csv") << (which == 2 ? mutate(ring, rng) : ring);
    try {
      const auto ds = dataset::loadDataset(d.string());
      for (const auto& f : ds.frames) ASSERT_FALSE(f.image.empty());
    } catch (const InputError& e) {
      natlm::testsupport::noteRefusal(e.what());
      const std::string what = e.what();
      ASSERT_NE(what.find(d.string()), std::string::npos) << what;  // names a file of the dataset
    } catch (const std::exception& e) {
      natlm::testsupport::noteRefusal(e.what());
      std::ifstream in(d / (which == 0 ? "dataset.yml" : which == 1 ? "frames.csv" : "ring_frames.csv"));
      const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
      FAIL() << "iteration " << i << ": " << e.what() << " for:\n" << text;
    }
  }
  std::filesystem::remove_all(d);
}
