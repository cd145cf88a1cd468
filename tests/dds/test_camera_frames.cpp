// Camera frames over DDS: the conversion keeps every value and pixel (the stride dropped), refuses
// what does not fit the bounded type, and a frame crosses between two participants only on a topic
// the options list.
#include <gtest/gtest.h>

#include <chrono>
#include <thread>
#include <vector>

#include "dds_test_support.hpp"
#include "natlm/dds/convert.hpp"
#include "refusals.hpp"

using namespace natlm;
using namespace natlm::dds;
using namespace std::chrono_literals;

namespace {

std::string testName() { return ::testing::UnitTest::GetInstance()->current_test_info()->name(); }

/// A w x h BGR image in rows of `stride` bytes (the padding 0xEE), pixels from an LCG.
struct TestImage {
  TestImage(int w, int h, std::size_t stride) : bytes(stride * static_cast<std::size_t>(h), 0xEE) {
    std::uint32_t s = 12345;
    for (int v = 0; v < h; ++v)
      for (std::size_t i = 0; i < static_cast<std::size_t>(w) * 3; ++i) {
        s = s * 1664525u + 1013904223u;
        bytes[static_cast<std::size_t>(v) * stride + i] = static_cast<std::uint8_t>(s >> 24);
      }
    frame.stamp_us = 4'000'123;
    frame.player = 3;
    frame.image = ImageView{bytes.data(), w, h, stride, PixelFormat::kBgr8};
    frame.horizon = HorizonLine{0.25, 101.5, 319.75, 97.125};
    frame.intrinsics = CameraIntrinsics{w, h, 300.1, 300.2, 159.4, 119.6, 0.51};
    frame.head_yaw_deg = -42.5f;
    frame.n_occluders = 2;
    frame.occluders[0] = ImageBox{1.0f, 2.0f, 30.0f, 40.0f};
    frame.occluders[1] = ImageBox{100.5f, 80.0f, 140.0f, 200.25f};
  }
  std::vector<std::uint8_t> bytes;
  CameraFrame frame;
};

bool samePixels(const CameraFrame& a, const CameraFrame& b) {
  if (a.image.width != b.image.width || a.image.height != b.image.height || a.image.format != b.image.format)
    return false;
  const std::size_t row = static_cast<std::size_t>(a.image.width) * 3;
  for (int v = 0; v < a.image.height; ++v)
    if (std::memcmp(a.image.data + static_cast<std::size_t>(v) * a.image.stride,
                    b.image.data + static_cast<std::size_t>(v) * b.image.stride, row) != 0)
      return false;
  return true;
}

void expectSameFrame(const CameraFrame& a, const CameraFrame& b) {
  EXPECT_EQ(a.stamp_us, b.stamp_us);
  EXPECT_EQ(a.player, b.player);
  EXPECT_TRUE(samePixels(a, b));
  EXPECT_EQ(std::memcmp(&a.horizon, &b.horizon, sizeof a.horizon), 0);
  EXPECT_EQ(a.intrinsics.width, b.intrinsics.width);
  EXPECT_EQ(a.intrinsics.height, b.intrinsics.height);
  EXPECT_EQ(a.intrinsics.fx, b.intrinsics.fx);
  EXPECT_EQ(a.intrinsics.fy, b.intrinsics.fy);
  EXPECT_EQ(a.intrinsics.cx, b.intrinsics.cx);
  EXPECT_EQ(a.intrinsics.cy, b.intrinsics.cy);
  EXPECT_EQ(a.intrinsics.height_m, b.intrinsics.height_m);
  EXPECT_EQ(a.head_yaw_deg, b.head_yaw_deg);
  ASSERT_EQ(a.n_occluders, b.n_occluders);
  for (int i = 0; i < a.n_occluders; ++i) {
    const auto& x = a.occluders[static_cast<std::size_t>(i)];
    const auto& y = b.occluders[static_cast<std::size_t>(i)];
    EXPECT_EQ(std::memcmp(&x, &y, sizeof x), 0) << i;
  }
}

/// fromIdl's reason, noted as a refusal (refusals.hpp).
const char* refusal(const idl::CameraFrame& in, CameraFrame& out) {
  const char* why = fromIdl(in, out);
  if (why != nullptr) natlm::testsupport::noteRefusal(why);
  return why;
}

}  // namespace

TEST(CameraFrameIdl, RoundTripKeepsEveryValueAndPixelWithoutTheStride) {
  TestImage img(320, 240, 320 * 3 + 64);
  idl::CameraFrame wire;
  ASSERT_TRUE(toIdl(img.frame, 7, wire));
  EXPECT_EQ(wire.team(), 7);
  EXPECT_EQ(wire.pixels().size(), 320u * 240u * 3u);  // packed rows
  CameraFrame back;
  ASSERT_EQ(fromIdl(wire, back), nullptr);
  EXPECT_EQ(back.image.stride, 320u * 3u);
  expectSameFrame(img.frame, back);
}

TEST(CameraFrameIdl, RefusesWhatDoesNotFitAndSaysWhatIsMalformed) {
  TestImage img(320, 240, 320 * 3);
  idl::CameraFrame wire;
  CameraFrame f = img.frame;
  f.image.stride = 320 * 3 - 1;  // rows overlap: not an image
  EXPECT_FALSE(toIdl(f, 0, wire));
  f = img.frame;
  f.image.width = 1281;  // above the bound (and beyond the buffer: never read)
  EXPECT_FALSE(toIdl(f, 0, wire));
  f = img.frame;
  f.image.format = PixelFormat::kYuyv;
  f.image.width = 319;  // YUYV pairs pixels
  f.image.stride = 640;
  EXPECT_FALSE(toIdl(f, 0, wire));
  f = img.frame;
  f.n_occluders = CameraFrame::kMaxOccluders + 1;
  EXPECT_FALSE(toIdl(f, 0, wire));

  ASSERT_TRUE(toIdl(img.frame, 0, wire));
  CameraFrame out;
  idl::CameraFrame bad = wire;
  bad.pixels().pop_back();
  EXPECT_STREQ(refusal(bad, out), "pixel bytes do not match the image size");
  bad = wire;
  bad.format(2);
  EXPECT_STREQ(refusal(bad, out), "unknown pixel format");
  bad = wire;
  bad.width(0);
  EXPECT_STREQ(refusal(bad, out), "image size out of range");
  bad = wire;
  bad.n_occluders(17);
  EXPECT_STREQ(refusal(bad, out), "occluder count out of range");
}

TEST(CameraFrameDds, CrossesOnAListedTopicOnly) {
  const int domain = test::domainFor(testName());
  const std::string topic = "natlm/test/camera/" + std::to_string(domain);
  auto o = test::localOptions("natlm_local_shm", domain, false);
  EXPECT_FALSE(DdsBus(o).carries(topic, "CameraFrame"));  // a host does not copy frames onto DDS unasked
  EXPECT_TRUE(DdsBus(o).carries(topic, "HeadingLikelihood"));
  o.topic_qos[topic] = TopicQos{"natlm_frame_writer", "natlm_frame_reader", 0.0};
  DdsBus rx(o), tx(o);
  EXPECT_TRUE(tx.carries(topic, "CameraFrame"));
  TestImage img(320, 240, 320 * 3 + 8);
  int got = 0;
  CameraFrame seen;
  rx.subscribe<CameraFrame>(topic, [&](const CameraFrame& f) {
    ++got;
    seen = f;  // (the image is the bus's until the next poll: compare it inside)
    EXPECT_TRUE(samePixels(f, img.frame));
  });
  tx.advertise(topic, "CameraFrame");
  ASSERT_TRUE(tx.waitForMatch(topic, 1, 5000ms));
  for (int i = 0; i < 200 && got == 0; ++i) {
    tx.publish(topic, img.frame);
    rx.waitForData(20ms);
    rx.poll();
  }
  ASSERT_GT(got, 0);
  EXPECT_EQ(rx.stats(topic).dropped_invalid, 0u);
  const auto published = tx.stats(topic).published;
  tx.publish(topic, CameraFrame{});  // no image: does not fit the type, counted, never sent
  EXPECT_EQ(tx.stats(topic).dropped_invalid, 1u);
  EXPECT_EQ(tx.stats(topic).published, published);
  seen.image = img.frame.image;  // (compared above)
  expectSameFrame(img.frame, seen);
}
