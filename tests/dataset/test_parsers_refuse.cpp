// Bad input gets a clear error naming the file, line or key: a camera out of any plausible range, a
// number that does not fit an int, an image whose header claims another size, a FIFO where a file
// belongs, a malformed row among good ones (skipped, the rest kept).
#include <sys/stat.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "fixture.hpp"
#include "natlm/core/error.hpp"
#include "natlm/dataset/dataset.hpp"
#include "refusals.hpp"

using namespace natlm;
namespace fs = std::filesystem;

namespace {

const std::string kYml =
    "%YAML:1.0\n---\nname: \"fixture\"\ncamera:\n   width: 320\n   height: 240\n   fx: 299.0\n   fy: 299.0\n"
    "   cx: 159.5\n   cy: 119.5\n   height_m: 0.5\nring_frames: \"ring_frames.csv\"\nframes: "
    "\"frames.csv\"\n";

/// loadDataset's message for dataset.yml with `from` replaced by `to`, or "loaded".
std::string ymlMessage(const fs::path& d, const std::string& from, const std::string& to) {
  std::string y = kYml;
  const auto at = y.find(from);
  if (at == std::string::npos) return "fixture has no " + from;
  y.replace(at, from.size(), to);
  std::ofstream(d / "dataset.yml") << y;
  try {
    (void)dataset::loadDataset(d.string());
  } catch (const InputError& e) {
    natlm::testsupport::noteRefusal(e.what());
    return e.what();
  }
  return "loaded";
}

}  // namespace

TEST(ParsersRefuse, ACameraOutOfAnyPlausibleRangeNamesItsKey) {
  const auto d = test::tempDir("camera");
  std::ofstream(d / "ring_frames.csv") << "image,u0,v0,u1,v1,x,y,heading_deg\n";
  std::ofstream(d / "frames.csv") << "image,u0,v0,u1,v1\n";
  const std::pair<std::string, std::string> cases[] = {
      {"fx: 299.0", "fx: 1e-300"},      {"fx: 299.0", "fx: 1e300"},    {"fx: 299.0", "fx: .nan"},
      {"fy: 299.0", "fy: 1e-300"},      {"width: 320", "width: 1e20"}, {"height: 240", "height: -3"},
      {"width: 320", "width: 320.5"},   {"cx: 159.5", "cx: 1e9"},      {"cy: 119.5", "cy: -1"},
      {"height_m: 0.5", "height_m: 0"},
  };
  for (const auto& [from, to] : cases) {
    const std::string key = "camera." + from.substr(0, from.find(':'));
    const std::string msg = ymlMessage(d, from, to);
    EXPECT_NE(msg.find("dataset.yml"), std::string::npos) << to << ": " << msg;
    EXPECT_NE(msg.find("field '" + key + "'"), std::string::npos) << to << ": " << msg;
  }
  EXPECT_EQ(ymlMessage(d, "fx: 299.0", "fx: 299.0"), "loaded");
}

TEST(ParsersRefuse, ARobotNumberThatDoesNotFitIsARowErrorNamingItsLine) {
  const auto d = test::tempDir("robot");
  std::ofstream(d / "dataset.yml") << "%YAML:1.0\n---\ncamera:\n   width: 320\n   height: 240\n   fx: 299.0\n"
                                      "   cx: 159.5\n   cy: 119.5\nsequence: \"sequence.csv\"\n";
  std::ofstream(d / "sequence.csv") << "t_s,robot,odom_dx_m,odom_dy_m,odom_dtheta_deg\n"
                                       "0.0,1,0,0,0\n"
                                       "0.1,1e10,0,0,0\n"
                                       "0.2,-1,0,0,0\n"
                                       "0.3,1.5,0,0,0\n"
                                       "0.4,2,0,0,0\n";
  const auto ds = dataset::loadDataset(d.string());
  ASSERT_EQ(ds.sequence.size(), 2u);
  EXPECT_EQ(ds.sequence[1].robot, 2);
  ASSERT_EQ(ds.row_errors.size(), 3u);
  for (int i = 0; i < 3; ++i) {
    EXPECT_NE(ds.row_errors[i].find("sequence.csv:" + std::to_string(3 + i) + ": field 'robot'"),
              std::string::npos)
        << ds.row_errors[i];
  }
}

TEST(ParsersRefuse, AMalformedRowIsSkippedNamingFileAndLineAndTheRestKept) {
  const auto d = test::tempDir("rows");
  test::writeYaml(d);
  std::ofstream(d / "ring_frames.csv") << "image,u0,v0,u1,v1,x,y,heading_deg\n";
  std::ofstream(d / "frames.csv") << "image,u0,v0,u1,v1\n"
                                     "images/a.png,0,1,2,3\n"
                                     "images/b.png,0,1,2\n"
                                     "images/c.png,0,1,2,3,4,5\n"
                                     "images/d.png,0,1,2,3\n";
  const auto ds = dataset::loadDataset(d.string());
  ASSERT_EQ(ds.frames.size(), 2u);
  EXPECT_EQ(ds.frames[1].image, "images/d.png");
  EXPECT_EQ(ds.frames[1].line, 5);
  ASSERT_EQ(ds.row_errors.size(), 2u);
  EXPECT_NE(ds.row_errors[0].find("frames.csv:3: row has 4 fields, header has 5"), std::string::npos)
      << ds.row_errors[0];
  EXPECT_NE(ds.row_errors[1].find("frames.csv:4: row has 7 fields"), std::string::npos) << ds.row_errors[1];
}

TEST(ParsersRefuse, AFifoWhereAFileBelongsIsRefusedNotWaitedFor) {
  const auto d = test::tempDir("fifo");
  test::writeYaml(d);
  std::ofstream(d / "ring_frames.csv") << "image,u0,v0,u1,v1,x,y,heading_deg\n";
  ASSERT_EQ(::mkfifo((d / "frames.csv").c_str(), 0600), 0);
  try {
    (void)dataset::loadDataset(d.string());
    FAIL() << "a FIFO as frames.csv loaded";
  } catch (const InputError& e) {
    natlm::testsupport::noteRefusal(e.what());
    EXPECT_NE(std::string(e.what()).find("frames.csv: CSV file is not a regular file"), std::string::npos)
        << e.what();
  }
  fs::remove(d / "frames.csv");
  std::ofstream(d / "frames.csv") << "image,u0,v0,u1,v1\nimages/pipe.png,0,119.5,319,119.5\n";
  ASSERT_EQ(::mkfifo((d / "images/pipe.png").c_str(), 0600), 0);
  const auto ds = dataset::loadDataset(d.string());
  try {
    (void)dataset::loadImage(ds, "images/pipe.png", 2, "frames.csv");
    FAIL() << "a FIFO as an image loaded";
  } catch (const InputError& e) {
    natlm::testsupport::noteRefusal(e.what());
    EXPECT_NE(std::string(e.what()).find("frames.csv:2"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("image is not a regular file"), std::string::npos) << e.what();
  }
  fs::remove(d / "dataset.yml");
  ASSERT_EQ(::mkfifo((d / "dataset.yml").c_str(), 0600), 0);
  EXPECT_THROW((void)dataset::loadDataset(d.string()), InputError);
}

TEST(ParsersRefuse, AnImageWhoseHeaderClaimsAnotherSizeIsRefusedBeforeDecoding) {
  const auto d = test::tempDir("header");
  test::writeYaml(d);
  std::ofstream(d / "ring_frames.csv") << "image,u0,v0,u1,v1,x,y,heading_deg\n";
  std::ofstream(d / "frames.csv") << "image,u0,v0,u1,v1\n";
  cv::imwrite((d / "images/ok.png").string(), test::stripes(0.0));
  cv::imwrite((d / "images/ok.jpg").string(), test::stripes(0.0));
  // The PNG's IHDR patched to claim 60000 x 60000 (10.8 GB of BGR): refused from the header.
  std::string png;
  {
    std::ifstream in(d / "images/ok.png", std::ios::binary);
    png.assign(std::istreambuf_iterator<char>(in), {});
  }
  ASSERT_GT(png.size(), 24u);
  const char big[] = "\x00\x00\xea\x60\x00\x00\xea\x60";
  png.replace(16, 8, std::string(big, 8));
  std::ofstream(d / "images/big.png", std::ios::binary) << png;
  const auto ds = dataset::loadDataset(d.string());
  EXPECT_NO_THROW((void)dataset::loadImage(ds, "images/ok.png", 2, "frames.csv"));
  EXPECT_NO_THROW((void)dataset::loadImage(ds, "images/ok.jpg", 2, "frames.csv"));
  try {
    (void)dataset::loadImage(ds, "images/big.png", 3, "frames.csv");
    FAIL() << "a 60000x60000 header was decoded";
  } catch (const InputError& e) {
    natlm::testsupport::noteRefusal(e.what());
    EXPECT_NE(std::string(e.what()).find("frames.csv:3"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("is 60000x60000, camera is 320x240 (from the file's header"),
              std::string::npos)
        << e.what();
  }
  std::string jpg;
  {
    std::ifstream in(d / "images/ok.jpg", std::ios::binary);
    jpg.assign(std::istreambuf_iterator<char>(in), {});
  }
  const auto size = dataset::imageSizeFromHeader(jpg);
  ASSERT_TRUE(size.has_value());
  EXPECT_EQ(size->first, 320);
  EXPECT_EQ(size->second, 240);
  EXPECT_FALSE(dataset::imageSizeFromHeader("BM not a known header").has_value());
}

TEST(ParsersRefuse, MalformedYamlEndsWithTheFileAndLine) {
  // Inputs on which OpenCV 4.6's YAML reader loops forever (found by fuzzing): libyaml ends on each
  // with the file and the line. Non-ASCII text in quotes and comments is fine.
  const auto d = test::tempDir("hang");
  const std::pair<std::string, std::string> cases[] = {
      {"%YAML:1.0\n---\nna\n-" + std::string(85, '\xff') + "--\nname: \"x\"\n", "dataset.yml:4:"},
      {"%YAML:1.0\n c:-%[AM[-Y-[[[[L:1\nn-.-ame[[[:n\n0\nth:\n", "dataset.yml:"},
      {"name: a\n---\nname: b\n", "more than one YAML document"},
      {"camera: &c {width: 2}\nfield: *c\n", "anchor"},
      {std::string(40, '[') + std::string(40, ']') + "\n", "nested deeper than"},
  };
  for (const auto& [text, expect] : cases) {
    std::ofstream(d / "dataset.yml") << text;
    try {
      (void)dataset::loadDataset(d.string());
      ADD_FAILURE() << "loaded " << text;
    } catch (const InputError& e) {
      natlm::testsupport::noteRefusal(e.what());
      EXPECT_NE(std::string(e.what()).find(expect), std::string::npos) << e.what();
    }
  }
  std::ofstream(d / "dataset.yml") << kYml << "# Zürich, 2° C\n";
  std::ofstream(d / "ring_frames.csv") << "image,u0,v0,u1,v1,x,y,heading_deg\n";
  std::ofstream(d / "frames.csv") << "image,u0,v0,u1,v1\n";
  EXPECT_EQ(dataset::loadDataset(d.string()).name, "fixture");
  std::string quoted = kYml;
  quoted.replace(quoted.find("\"fixture\""), 9, "\"Zürich\"");
  std::ofstream(d / "dataset.yml") << quoted;
  EXPECT_EQ(dataset::loadDataset(d.string()).name, "Zürich");
  std::ofstream(d / "dataset.yml") << kYml << "bad: \x01\n";
  EXPECT_THROW((void)dataset::loadDataset(d.string()), InputError);
}
