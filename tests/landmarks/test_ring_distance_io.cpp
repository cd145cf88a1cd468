// The ring-distance CSV that natlm ring build --distances reads: header, one row per bin, unknown
// bins (0, negative, NaN) empty, and a file the dataset CSV reader takes back with the same values.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <limits>
#include <sstream>

#include "natlm/core/error.hpp"
#include "natlm/dataset/csv.hpp"
#include "natlm/landmarks/ring_distance.hpp"
#include "natlm/landmarks/ring_distance_io.hpp"
#include "refusals.hpp"
#include "scratch.hpp"

namespace natlm::landmarks {
namespace {

TEST(RingDistanceIo, HeaderOneRowPerBinUnknownEmpty) {
  const float nan = std::numeric_limits<float>::quiet_NaN();
  std::ostringstream os;
  writeRingDistances(os, {4.5f, 0.0f, 3.25f, -1.0f, nan, 12.0004f}, 60.0);
  EXPECT_EQ(os.str(),
            "bearing_deg,distance_m\n"
            "0.000,4.500\n"
            "60.000,\n"
            "120.000,3.250\n"
            "180.000,\n"
            "240.000,\n"
            "300.000,12.000\n");
}

TEST(RingDistanceIo, QuarterDegreeBinsEndBelow360) {
  std::ostringstream os;
  writeRingDistances(os, std::vector<float>(1440, 2.0f), 0.25);
  std::istringstream is(os.str());
  std::string line, last;
  int n = 0;
  while (std::getline(is, line)) {
    last = line;
    ++n;
  }
  EXPECT_EQ(n, 1441);  // header + 1440 bins
  EXPECT_EQ(last, "359.750,2.000");
}

TEST(RingDistanceIo, FileReadsBackWithTheSameValues) {
  const natlm::testsupport::ScratchDir scratch;
  const auto path = scratch.file("ring_distance_io.csv");
  std::vector<float> d(720, 0.0f);
  for (std::size_t k = 100; k < 200; ++k) d[k] = 3.0f + 0.01f * static_cast<float>(k - 100);
  writeRingDistances(path, d, 0.5);
  const auto t = dataset::CsvTable::read(path);
  ASSERT_EQ(t.rows(), 720u);
  EXPECT_DOUBLE_EQ(t.number(150, "bearing_deg"), 75.0);
  ASSERT_TRUE(t.optionalNumber(150, "distance_m").has_value());
  EXPECT_NEAR(*t.optionalNumber(150, "distance_m"), 3.5, 1e-3);
  EXPECT_FALSE(t.optionalNumber(99, "distance_m").has_value());
  EXPECT_FALSE(t.optionalNumber(200, "distance_m").has_value());
  std::filesystem::remove(path);
}

TEST(RingDistanceIo, UnwritablePathNamesTheFile) {
  try {
    writeRingDistances("/nonexistent-dir/x.csv", {1.0f}, 1.0);
    FAIL() << "no error";
  } catch (const InputError& e) {
    natlm::testsupport::noteRefusal(e.what());
    EXPECT_NE(std::string(e.what()).find("/nonexistent-dir/x.csv"), std::string::npos);
  }
}

}  // namespace
}  // namespace natlm::landmarks
