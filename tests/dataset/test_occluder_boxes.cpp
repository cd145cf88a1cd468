// The occluders column of frames.csv: boxes read back as written, bad cells named by file, line and
// column (the row skipped, the others kept), and mutated cells parse or say what is wrong.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <random>
#include <string>

#include "fixture.hpp"
#include "mutate.hpp"
#include "natlm/dataset/dataset.hpp"
#include "natlm/dataset/occluder_boxes.hpp"

using namespace natlm;

TEST(OccluderBoxes, ReadBackAsWritten) {
  const std::vector<ImageBox> boxes{{10.0f, 20.5f, 30.0f, 40.0f}, {0.0f, 0.0f, 319.0f, 239.0f}};
  std::vector<ImageBox> back;
  std::string why;
  ASSERT_TRUE(dataset::parseOccluderBoxes(dataset::formatOccluderBoxes(boxes), back, why)) << why;
  ASSERT_EQ(back.size(), 2u);
  EXPECT_FLOAT_EQ(back[0].v0, 20.5f);
  EXPECT_FLOAT_EQ(back[1].u1, 319.0f);
  EXPECT_TRUE(dataset::parseOccluderBoxes("", back, why));
  EXPECT_TRUE(back.empty());
  EXPECT_TRUE(dataset::parseOccluderBoxes(" 1 2 3 4 ; 5 6 7 8 ", back, why)) << why;
  EXPECT_EQ(back.size(), 2u);
  for (const char* trailing : {"1 2 3 4;", "1 2 3 4; "}) {
    EXPECT_TRUE(dataset::parseOccluderBoxes(trailing, back, why)) << trailing << ": " << why;
    EXPECT_EQ(back.size(), 1u);
  }
  for (const char* bad : {"1 2 3", "1 2 3 4 5", "3 2 1 4", "1 4 3 2", "1 2 nan 4", "1 2 3 4;;5 6 7 8",
                          ";1 2 3 4", "a b c d", "1 2 3 1e999"}) {
    EXPECT_FALSE(dataset::parseOccluderBoxes(bad, back, why)) << "'" << bad << "' was accepted";
    EXPECT_TRUE(back.empty());
    EXPECT_FALSE(why.empty());
  }
  std::string many;
  for (int i = 0; i <= CameraFrame::kMaxOccluders; ++i) many += (i ? ";" : "") + std::string("1 2 3 4");
  EXPECT_FALSE(dataset::parseOccluderBoxes(many, back, why));
  CameraFrame f;
  dataset::setOccluders(boxes, f);
  EXPECT_EQ(f.n_occluders, 2);
  EXPECT_FLOAT_EQ(f.occluders[1].v1, 239.0f);
}

TEST(OccluderBoxes, TheDatasetReaderKeepsThemAndNamesABadCell) {
  const auto d = test::tempDir("dsocc");
  test::writeYaml(d);
  test::writeRingFrames(d);
  std::ofstream(d / "frames.csv") << "image,u0,v0,u1,v1,occluders\n"
                                     "images/a.png,0,100,319,104,10 20 30 40;50 60 70 80\n"
                                     "images/b.png,0,100,319,104,10 20 5 40\n"
                                     "images/c.png,0,100,319,104,\n";
  const auto ds = dataset::loadDataset(d.string());
  ASSERT_EQ(ds.frames.size(), 2u);
  ASSERT_EQ(ds.frames[0].occluders.size(), 2u);
  EXPECT_FLOAT_EQ(ds.frames[0].occluders[1].u0, 50.0f);
  EXPECT_TRUE(ds.frames[1].occluders.empty());
  ASSERT_EQ(ds.row_errors.size(), 1u);
  EXPECT_NE(ds.row_errors[0].find("frames.csv:3: field 'occluders'"), std::string::npos) << ds.row_errors[0];
  std::filesystem::remove_all(d);
}

TEST(OccluderBoxes, RingFramesMayCarryThemToo) {
  const auto d = test::tempDir("dsoccring");
  test::writeYaml(d);
  test::writeRingFrames(d);
  std::ofstream(d / "ring_frames.csv") << "image,u0,v0,u1,v1,x,y,heading_deg,occluders\n"
                                          "images/ring_00.png,0,119.5,319,119.5,0,0,0,1 2 3 4\n"
                                          "images/ring_01.png,0,119.5,319,119.5,0,0,40,\n"
                                          "images/ring_02.png,0,119.5,319,119.5,0,0,80,1 2 3\n";
  std::ofstream(d / "frames.csv") << "image,u0,v0,u1,v1\n";
  const auto ds = dataset::loadDataset(d.string());
  ASSERT_EQ(ds.ring_frames.size(), 2u);
  ASSERT_EQ(ds.ring_frames[0].occluders.size(), 1u);
  EXPECT_FLOAT_EQ(ds.ring_frames[0].occluders[0].v1, 4.0f);
  EXPECT_TRUE(ds.ring_frames[1].occluders.empty());
  ASSERT_EQ(ds.row_errors.size(), 1u);
  EXPECT_NE(ds.row_errors[0].find("ring_frames.csv:4: field 'occluders'"), std::string::npos) << ds.row_errors[0];
  std::filesystem::remove_all(d);
}

TEST(OccluderBoxes, MutatedCellsParseOrSayWhy) {
  std::mt19937 rng(1214);
  int parsed = 0, refused = 0;
  for (int i = 0; i < 3000; ++i) {
    const std::string cell =
        testsupport::mutate("10 20.5 30 40;0 0 319 239", rng, "-.e0123456789nanif ;\t", 5);
    std::vector<ImageBox> boxes;
    std::string why;
    if (dataset::parseOccluderBoxes(cell, boxes, why)) {
      ++parsed;
      for (const ImageBox& b : boxes) {
        ASSERT_TRUE(std::isfinite(b.u0) && std::isfinite(b.v0) && std::isfinite(b.u1) && std::isfinite(b.v1))
            << cell;
        ASSERT_LE(b.u0, b.u1) << cell;
        ASSERT_LE(b.v0, b.v1) << cell;
      }
    } else {
      ++refused;
      ASSERT_TRUE(boxes.empty());
      ASSERT_FALSE(why.empty());
    }
  }
  EXPECT_GT(parsed, 100);
  EXPECT_GT(refused, 100);
}
