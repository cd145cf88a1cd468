// The dataset reader: values, ground-truth columns, bad rows named by file and line.
#include <gtest/gtest.h>

#include "fixture.hpp"
#include "natlm/core/error.hpp"
#include "natlm/dataset/csv.hpp"
#include "natlm/dataset/dataset.hpp"
#include "refusals.hpp"

using namespace natlm;

TEST(Csv, NamesFileLineAndColumnOfABadValue) {
  const auto t = dataset::CsvTable::parse("a,b\n1,2\n3,nan\n4,x\n", "t.csv");
  EXPECT_EQ(t.number(0, "b"), 2.0);
  try {
    (void)t.number(1, "b");
    FAIL();
  } catch (const InputError& e) {
    natlm::testsupport::noteRefusal(e.what());
    EXPECT_EQ(std::string(e.what()), "t.csv:3: field 'b': 'nan' is not a finite number");
  }
  EXPECT_THROW((void)t.number(2, "b"), InputError);
  // A row of another field count is skipped, named by file and line; the other rows stay.
  const auto skip = dataset::CsvTable::parse("a,b\n1,2,3\n4,5\n", "t.csv");
  ASSERT_EQ(skip.rows(), 1u);
  EXPECT_EQ(skip.number(0, "a"), 4.0);
  ASSERT_EQ(skip.skipped().size(), 1u);
  EXPECT_EQ(skip.skipped()[0], "t.csv:2: row has 3 fields, header has 2");
  EXPECT_THROW(dataset::CsvTable::parse("", "t.csv"), InputError);
  EXPECT_THROW(t.requireColumns({"c"}), InputError);
  EXPECT_FALSE(t.optionalNumber(0, "missing").has_value());
}

TEST(Dataset, ReadsFramesAndKeepsGoodRowsWhenSomeAreBad) {
  const auto d = test::tempDir("ds");
  test::writeYaml(d);
  test::writeRingFrames(d);
  std::ofstream(d / "frames.csv")
      << "image,u0,v0,u1,v1,x,y,heading_deg,pitch_deg,roll_deg,centre_heading_deg,extra\n"
         "images/a.png,0,100,319,104,1.5,-2,10,3,0.5,12.5,ignored\n"
         "images/b.png,0,NaN,319,104,1.5,-2,10,3,0.5,12.5,x\n"
         "images/c.png,0,100,319,104,,,,,,,\n";
  const auto ds = dataset::loadDataset(d.string());
  EXPECT_EQ(ds.camera.width, 320);
  EXPECT_DOUBLE_EQ(ds.camera.fx, 299.0);
  ASSERT_EQ(ds.ring_frames.size(), 9u);
  ASSERT_EQ(ds.frames.size(), 2u);
  EXPECT_EQ(ds.frames[0].image, "images/a.png");
  EXPECT_DOUBLE_EQ(ds.frames[0].horizon.v1, 104.0);
  ASSERT_TRUE(ds.frames[0].truth.has_value());
  EXPECT_DOUBLE_EQ(ds.frames[0].truth->y_m, -2.0);
  EXPECT_DOUBLE_EQ(*ds.frames[0].centre_heading_deg, 12.5);
  EXPECT_FALSE(ds.frames[1].truth.has_value());
  ASSERT_EQ(ds.row_errors.size(), 1u);
  EXPECT_NE(ds.row_errors[0].find("frames.csv:3: field 'v0'"), std::string::npos) << ds.row_errors[0];
  std::filesystem::remove_all(d);
}

TEST(Dataset, ImageErrorsNameTheImage) {
  const auto d = test::tempDir("img");
  test::writeYaml(d);
  test::writeRingFrames(d);
  std::ofstream(d / "frames.csv") << "image,u0,v0,u1,v1\n";
  cv::imwrite((d / "images/small.png").string(), cv::Mat(10, 10, CV_8UC3, cv::Scalar(1, 2, 3)));
  std::ofstream(d / "images/corrupt.png") << "not a png";
  const auto ds = dataset::loadDataset(d.string());
  auto msg = [&](const std::string& img) {
    try {
      (void)dataset::loadImage(ds, img, 7, "frames.csv");
    } catch (const InputError& e) {
      natlm::testsupport::noteRefusal(e.what());
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(msg("images/missing.png").find("frames.csv:7"), std::string::npos);
  EXPECT_NE(msg("images/small.png").find("is 10x10, camera is 320x240"), std::string::npos);
  EXPECT_NE(msg("images/corrupt.png").find("corrupt"), std::string::npos);
  EXPECT_THROW(dataset::loadDataset((d / "nowhere").string()), InputError);
  std::filesystem::remove_all(d);
}

TEST(Dataset, WritePngWritesWhatReadsBackAndNamesAPathItCannotWrite) {
  const auto d = test::tempDir("png");
  const cv::Mat img(12, 20, CV_8UC3, cv::Scalar(10, 200, 30));
  const std::string path = (d / "x.png").string();
  dataset::writePng(path, img);
  const cv::Mat back = cv::imread(path);
  ASSERT_EQ(back.size(), img.size());
  EXPECT_EQ(back.at<cv::Vec3b>(5, 5), cv::Vec3b(10, 200, 30));
  const std::string bad = (d / "no" / "such" / "folder.png").string();
  try {
    dataset::writePng(bad, img);
    ADD_FAILURE() << "wrote into a folder that does not exist";
  } catch (const InputError& e) {
    natlm::testsupport::noteRefusal(e.what());
    EXPECT_NE(std::string(e.what()).find(bad), std::string::npos) << e.what();
  }
}

TEST(Dataset, SequenceHeadYawIsReadAndAnImpossibleOneNamed) {
  const auto d = test::tempDir("seq_yaw");
  std::ofstream(d / "dataset.yml")
      << "%YAML:1.0\n---\nname: \"yaw\"\ncamera:\n   width: 320\n   height: 240\n"
         "   fx: 299.0\n   fy: 299.0\n   cx: 159.5\n   cy: 119.5\n   height_m: 0.5\n"
         "sequence: \"sequence.csv\"\n";
  std::ofstream(d / "sequence.csv") << "t_s,robot,odom_dx_m,odom_dy_m,odom_dtheta_deg,head_yaw_deg\n"
                                       "0.0,1,0,0,0,-45.5\n"
                                       "0.1,1,0,0,0,\n"      // empty: a straight head
                                       "0.2,1,0,0,0,190\n";  // no head turns that far
  const auto ds = dataset::loadDataset(d.string());
  ASSERT_EQ(ds.sequence.size(), 2u);
  EXPECT_DOUBLE_EQ(ds.sequence[0].head_yaw_deg, -45.5);
  EXPECT_DOUBLE_EQ(ds.sequence[1].head_yaw_deg, 0.0);
  ASSERT_EQ(ds.row_errors.size(), 1u);
  EXPECT_NE(ds.row_errors[0].find("sequence.csv:4: field 'head_yaw_deg'"), std::string::npos)
      << ds.row_errors[0];
  std::filesystem::remove_all(d);
}
