// Recording a dataset from camera frames as a firmware holds them: the folder reads back as it was
// written, natlm ring build and locate use it, bad frames are refused unwritten, and a recording is
// never overwritten.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "fixture.hpp"
#include "natlm/core/error.hpp"
#include "natlm/dataset/dataset.hpp"
#include "natlm/dataset/dataset_writer.hpp"
#include "natlm/horizon/yuv.hpp"

using namespace natlm;

namespace {
const CameraIntrinsics kCamera{320, 240, 299.0, 299.0, 159.5, 119.5, 0.5};

CameraFrame frameOf(const cv::Mat& bgr) {
  CameraFrame f;
  f.image = ImageView{bgr.data, bgr.cols, bgr.rows, bgr.step[0], PixelFormat::kBgr8};
  f.horizon = {0.0, 119.5, 319.0, 119.5};
  f.intrinsics = kCamera;
  return f;
}

std::filesystem::path freshDir(const std::string& name) {
  auto d = test::tempDir(name);
  std::filesystem::remove_all(d);  // (the recorder makes the folder itself)
  return d;
}

std::size_t filesIn(const std::filesystem::path& d) {
  std::size_t n = 0;
  for ([[maybe_unused]] const auto& e : std::filesystem::directory_iterator(d)) ++n;
  return n;
}
}  // namespace

TEST(DatasetRecorder, WritesFramesThatReadBackAsTheyWere) {
  const auto d = freshDir("rec_read");
  {
    dataset::DatasetRecorder rec(d.string(), "venue-day1", kCamera);
    for (int i = 0; i < 3; ++i) {
      const cv::Mat img = test::stripes(40.0 * i);
      CameraFrame f = frameOf(img);
      if (i == 1) {
        f.n_occluders = 2;
        f.occluders[0] = {10.0f, 20.0f, 60.5f, 200.0f};
        f.occluders[1] = {100.0f, 0.0f, 140.0f, 239.0f};
      }
      EXPECT_EQ(rec.addRingFrame(f, 40.0 * i), "images/ring_000" + std::to_string(i) + ".png");
    }
    const cv::Mat img = test::stripes(75.0);
    CameraFrame f = frameOf(img);
    f.horizon = {0.0, 100.25, 319.0, 110.75};
    EXPECT_EQ(rec.addFrame(f), "images/frame_0000.png");
    EXPECT_EQ(rec.ringFrames(), 3);
    EXPECT_EQ(rec.frames(), 1);
  }
  const dataset::Dataset ds = dataset::loadDataset(d.string());
  EXPECT_TRUE(ds.row_errors.empty()) << ds.row_errors.front();
  EXPECT_EQ(ds.name, "venue-day1");
  EXPECT_EQ(ds.camera.width, 320);
  EXPECT_DOUBLE_EQ(ds.camera.fx, 299.0);
  ASSERT_EQ(ds.ring_frames.size(), 3u);
  for (int i = 0; i < 3; ++i) {
    const auto& rf = ds.ring_frames[static_cast<std::size_t>(i)];
    EXPECT_DOUBLE_EQ(rf.heading_deg, 40.0 * i);
    EXPECT_DOUBLE_EQ(rf.horizon.v0, 119.5);
    EXPECT_EQ(rf.x_m, 0.0);
    // The image is the frame's, pixel for pixel.
    const cv::Mat back = dataset::loadImage(ds, rf.image, rf.line, "ring_frames.csv");
    EXPECT_EQ(cv::norm(back, test::stripes(40.0 * i), cv::NORM_INF), 0.0) << rf.image;
  }
  ASSERT_EQ(ds.ring_frames[1].occluders.size(), 2u);
  EXPECT_FLOAT_EQ(ds.ring_frames[1].occluders[0].u1, 60.5f);
  EXPECT_FLOAT_EQ(ds.ring_frames[1].occluders[1].v1, 239.0f);
  EXPECT_TRUE(ds.ring_frames[0].occluders.empty());
  ASSERT_EQ(ds.frames.size(), 1u);
  EXPECT_DOUBLE_EQ(ds.frames[0].horizon.v1, 110.75);
  EXPECT_FALSE(ds.frames[0].truth.has_value());  // a robot at a venue knows no ground truth
  EXPECT_FALSE(ds.frames[0].centre_heading_deg.has_value());
  std::filesystem::remove_all(d);
}

TEST(DatasetRecorder, ConvertsYuyvWithTheSamplersColours) {
  // Y0 U Y1 V pairs of assorted colours inside the BGR gamut: written as BGR and read back through the
  // sampler's BGR to YUV, each pixel comes back to within the 8-bit rounding.
  std::vector<std::uint8_t> buf(4 * 8 * 2);
  for (std::size_t i = 0; i < buf.size(); ++i)
    buf[i] = static_cast<std::uint8_t>(i % 2 == 0 ? 80 + (i * 37) % 100 : 108 + (i * 29) % 40);
  const ImageView im{buf.data(), 8, 2, 16, PixelFormat::kYuyv};
  const cv::Mat bgr = dataset::toBgr(im);
  ASSERT_EQ(bgr.type(), CV_8UC3);
  for (int r = 0; r < 2; ++r)
    for (int c = 0; c < 8; ++c) {
      const auto px = bgr.at<cv::Vec3b>(r, c);
      const horizon::Yuv yuv = horizon::bgrToYuv(px[0], px[1], px[2]);
      const std::uint8_t* pair = buf.data() + 16 * r + 4 * (c / 2);
      EXPECT_NEAR(yuv.y, pair[c % 2 == 0 ? 0 : 2], 1.0) << r << "," << c;
      EXPECT_NEAR(yuv.u, pair[1], 1.5) << r << "," << c;
      EXPECT_NEAR(yuv.v, pair[3], 1.5) << r << "," << c;
    }
  EXPECT_THROW((void)dataset::toBgr(ImageView{buf.data(), 7, 2, 16, PixelFormat::kYuyv}),
               std::invalid_argument);
  EXPECT_THROW((void)dataset::toBgr(ImageView{buf.data(), 8, 2, 8, PixelFormat::kYuyv}),
               std::invalid_argument);
}

TEST(DatasetRecorder, RefusesBadFramesWithoutWritingThemAndNeverOverwrites) {
  const auto d = freshDir("rec_bad");
  dataset::DatasetRecorder rec(d.string(), "bad", kCamera);
  const cv::Mat img = test::stripes(0.0);
  ASSERT_NO_THROW(rec.addRingFrame(frameOf(img), 0.0));
  const cv::Mat small(120, 160, CV_8UC3, cv::Scalar(9, 9, 9));
  EXPECT_THROW(rec.addRingFrame(frameOf(small), 40.0), std::invalid_argument);
  EXPECT_THROW(rec.addRingFrame(frameOf(img), std::nan("")), std::invalid_argument);
  CameraFrame badBox = frameOf(img);
  badBox.n_occluders = 1;
  badBox.occluders[0] = {50.0f, 0.0f, 10.0f, 20.0f};  // u1 < u0
  EXPECT_THROW(rec.addFrame(badBox), std::invalid_argument);
  CameraFrame noHorizon = frameOf(img);
  noHorizon.horizon.v1 = std::nan("");
  EXPECT_THROW(rec.addFrame(noHorizon), std::invalid_argument);
  EXPECT_EQ(rec.ringFrames(), 1);
  EXPECT_EQ(rec.frames(), 0);
  EXPECT_EQ(filesIn(d / "images"), 1u);  // only the good frame's image
  // A second recorder in the same folder is refused; the first recording is untouched.
  std::ifstream before(d / "ring_frames.csv");
  std::stringstream was;
  was << before.rdbuf();
  EXPECT_THROW(dataset::DatasetRecorder(d.string(), "again", kCamera), InputError);
  std::ifstream after(d / "ring_frames.csv");
  std::stringstream is;
  is << after.rdbuf();
  EXPECT_EQ(is.str(), was.str());
  EXPECT_EQ(dataset::loadDataset(d.string()).ring_frames.size(), 1u);
  // Nor a folder with tables of another origin and no dataset.yml.
  const auto e = freshDir("rec_tables");
  std::filesystem::create_directories(e);
  std::ofstream(e / "frames.csv") << "image,u0,v0,u1,v1\n";
  EXPECT_THROW(dataset::DatasetRecorder(e.string(), "x", kCamera), InputError);
  EXPECT_FALSE(std::filesystem::exists(e / "dataset.yml"));
  std::filesystem::remove_all(e);
  std::filesystem::remove_all(d);
}

TEST(DatasetRecorder, ARecordingIsWhatNatlmRingBuildAndLocateRead) {
  // Nine calibration frames and one frame to localise, recorded as a robot would; then the
  // command-line tools on the folder: the frame's heading is found.
  const auto d = freshDir("rec_cli");
  {
    dataset::DatasetRecorder rec(d.string(), "cli", kCamera);
    const double half = std::atan2(159.5, 299.0) * 57.29577951308232;
    for (int i = 0; i < 9; ++i) {
      const double h = std::fmod(40.0 * i - half + 360.0, 360.0);
      const cv::Mat img = test::stripes(h);
      rec.addRingFrame(frameOf(img), h);
    }
    const cv::Mat img = test::stripes(30.0);
    rec.addFrame(frameOf(img));
  }
  const std::string natlm = std::string(NATLM_BINARY_DIR) + "/bin/natlm",
                    cfg = " --config-dir " + std::string(NATLM_SOURCE_DIR) + "/config";
  const std::string ring = (d / "ring.yml").string(), out = (d / "res.jsonl").string();
  ASSERT_EQ(std::system((natlm + " ring build --dataset " + d.string() + " --out " + ring + cfg + " > " +
                         (d / "log").string() + " 2>&1")
                            .c_str()),
            0);
  ASSERT_EQ(std::system((natlm + " locate --dataset " + d.string() + " --ring " + ring + " --out " + out +
                         cfg + " >> " + (d / "log").string() + " 2>&1")
                            .c_str()),
            0);
  std::ifstream in(out);
  std::string line;
  ASSERT_TRUE(std::getline(in, line));
  const auto a = line.find('['), b = line.find(']');
  std::istringstream ps(line.substr(a + 1, b - a - 1));
  std::string v;
  int k = 0, best = -1;
  double top = -1.0;
  for (; std::getline(ps, v, ','); ++k)
    if (std::stod(v) > top) {
      top = std::stod(v);
      best = k;
    }
  EXPECT_EQ(k, 360);
  EXPECT_NEAR(best, 30, 3) << "peak " << top;
  std::filesystem::remove_all(d);
}
