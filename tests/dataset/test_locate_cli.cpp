// natlm ring build + locate end to end on a fixture, with bad frames in the middle: locate reports
// each by file and line and goes on, writes every good frame's lines, and exits 1.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "fixture.hpp"

namespace {
std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}
std::string natlmBinary() { return std::string(NATLM_BINARY_DIR) + "/bin/natlm"; }
std::string configDirOption() { return " --config-dir " + std::string(NATLM_SOURCE_DIR) + "/config"; }
// natlm ring build on the fixture folder d, its output in d/ring.log (shown on failure).
::testing::AssertionResult buildRing(const std::filesystem::path& d, const std::string& ring) {
  const int rc = std::system((natlmBinary() + " ring build --dataset " + d.string() + " --out " + ring +
                              configDirOption() + " > " + (d / "ring.log").string() + " 2>&1")
                                 .c_str());
  if (rc == 0) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "natlm ring build failed: " << slurp(d / "ring.log");
}
}  // namespace

TEST(LocateCli, GoesOnAfterBadFramesAndKeepsWhatItWrote) {
  const auto d = natlm::test::tempDir("cli");
  natlm::test::writeYaml(d);
  natlm::test::writeRingFrames(d);
  cv::imwrite((d / "images/f0.png").string(), natlm::test::stripes(30.0));
  cv::imwrite((d / "images/f1.png").string(), natlm::test::stripes(200.0));
  cv::imwrite((d / "images/small.png").string(), cv::Mat(20, 20, CV_8UC3, cv::Scalar(0, 0, 0)));
  std::ofstream(d / "frames.csv") << "image,u0,v0,u1,v1,centre_heading_deg\n"
                                     "images/f0.png,0,119.5,319,119.5,30\n"
                                     "images/missing.png,0,119.5,319,119.5,0\n"
                                     "images/small.png,0,119.5,319,119.5,0\n"
                                     "images/f0.png,0,nan,319,119.5,0\n"
                                     "images/f0.png,0,-900,319,-900,0\n"
                                     "images/f1.png,0,119.5,319,119.5,200\n";
  const std::string natlm = natlmBinary(), cfg = configDirOption();
  const std::string ring = (d / "ring.yml").string();
  ASSERT_TRUE(buildRing(d, ring));
  const std::string out = (d / "res.jsonl").string();
  const int rc = std::system((natlm + " locate --dataset " + d.string() + " --ring " + ring +
                              " --method xcorr --method default --out " + out + cfg + " > " +
                              (d / "loc.log").string() + " 2>&1")
                                 .c_str());
  EXPECT_EQ(WEXITSTATUS(rc), 1) << "frames failed: the exit code says so";
  const std::string log = slurp(d / "loc.log");
  EXPECT_NE(log.find("3 frame(s) or row(s) failed"), std::string::npos) << log;
  EXPECT_NE(log.find("frames.csv:3"), std::string::npos) << log;     // missing image
  EXPECT_NE(log.find("frames.csv:4"), std::string::npos) << log;     // wrong size
  EXPECT_NE(log.find("frames.csv:5"), std::string::npos) << log;     // NaN
  EXPECT_NE(log.find("frames.csv:6"), std::string::npos) << log;     // horizon outside the image: noted,
  EXPECT_NE(log.find("flat likelihood"), std::string::npos) << log;  // and answered with a flat line
  const std::string res = slurp(out);
  int lines = 0;
  for (char c : res) lines += c == '\n';
  EXPECT_EQ(lines, 6);  // two good frames and the one without a horizon, x two methods
  // The frame without a horizon: every bin 1/360 for both methods.
  std::istringstream in(res);
  std::string line;
  int flat = 0;
  while (std::getline(in, line)) {
    if (line.find("\"elapsed_us\": 0") == std::string::npos) continue;
    const auto a = line.find('['), b = line.find(']');
    std::istringstream ps(line.substr(a + 1, b - a - 1));
    std::string v;
    int n = 0;
    bool same = true;
    while (std::getline(ps, v, ',')) {
      ++n;
      same = same && std::fabs(std::stod(v) - 1.0 / 360.0) < 1e-6;
    }
    flat += (n == 360 && same);
  }
  EXPECT_EQ(flat, 2) << res;
  EXPECT_NE(res.find("\"image\": \"images/f1.png\", \"method\": \"default\""), std::string::npos);
  EXPECT_NE(res.find("\"elapsed_us\": "), std::string::npos);
  std::filesystem::remove_all(d);
}

TEST(LocateCli, UsesTheOccludersColumnUnlessToldNot) {
  // A box over the whole band leaves the default method nothing to compare: a flat likelihood; with
  // --no-occluders the same frame finds its heading.
  const auto d = natlm::test::tempDir("cli_occ");
  natlm::test::writeYaml(d);
  natlm::test::writeRingFrames(d);
  cv::imwrite((d / "images/f0.png").string(), natlm::test::stripes(30.0));
  std::ofstream(d / "frames.csv") << "image,u0,v0,u1,v1,centre_heading_deg,occluders\n"
                                     "images/f0.png,0,119.5,319,119.5,30,0 0 319 239\n";
  const std::string natlm = natlmBinary(), cfg = configDirOption();
  const std::string ring = (d / "ring.yml").string();
  ASSERT_TRUE(buildRing(d, ring));
  auto peak = [&](const std::string& extra, std::string& log) {
    const std::string out = (d / "res.jsonl").string();
    EXPECT_EQ(std::system((natlm + " locate --dataset " + d.string() + " --ring " + ring + " --out " + out +
                           extra + cfg + " > " + (d / "loc.log").string() + " 2>&1")
                              .c_str()),
              0);
    log = slurp(d / "loc.log");
    const std::string res = slurp(out);
    const auto a = res.find('['), b = res.find(']');
    std::istringstream ps(res.substr(a + 1, b - a - 1));
    std::string v;
    double top = 0.0;
    while (std::getline(ps, v, ',')) top = std::max(top, std::stod(v));
    return top;
  };
  std::string log;
  EXPECT_NEAR(peak("", log), 1.0 / 360.0, 1e-6);
  EXPECT_NE(log.find("1 frame(s) with occluder boxes: 100.0%"), std::string::npos) << log;
  EXPECT_GT(peak(" --no-occluders", log), 10.0 / 360.0);
  EXPECT_EQ(log.find("occluder boxes"), std::string::npos) << log;
  std::filesystem::remove_all(d);
}

TEST(RingBuildCli, NamesACalibrationFrameThatMatchesNoneOfItsNeighbours) {
  // Frame 4 shows what lies 123 degrees away (as if the robot had been turned that far without the
  // heading being written): natlm ring build names that frame, and only that one.
  const auto d = natlm::test::tempDir("cli_unmatched");
  natlm::test::writeYaml(d);
  natlm::test::writeRingFrames(d);
  std::ofstream(d / "frames.csv") << "image,u0,v0,u1,v1\n";
  const double half = std::atan2(159.5, 299.0) * 57.29577951308232;
  cv::imwrite((d / "images/ring_04.png").string(), natlm::test::stripes(160.0 - half + 123.0));
  ASSERT_TRUE(buildRing(d, (d / "ring.yml").string()));
  const std::string log = slurp(d / "ring.log");
  EXPECT_NE(log.find("ring_04.png (view 4) matches none of its neighbours"), std::string::npos) << log;
  EXPECT_EQ(log.find("matches none", log.find("matches none") + 1), std::string::npos) << log;
  std::filesystem::remove_all(d);
}
