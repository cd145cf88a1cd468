// natlm view: the server refuses paths outside its files and oversized requests; the page, opened
// in Debian's chromium (headless) and fed by `natlm view --file` from a recorded log, draws every
// panel and shows the log's heading at the time it shows.
#include <arpa/inet.h>
#include <gtest/gtest.h>

#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>
#include <opencv2/imgcodecs.hpp>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <thread>
#include <utility>
// (the standard headers Boost.Asio 1.74 assumes, first)
#include <boost/asio.hpp>
#include <boost/beast.hpp>
#include <boost/beast/websocket.hpp>

#include <fastdds/rtps/common/SerializedPayload.h>

#include "dds_test_support.hpp"
#include "natlm/dds/convert.hpp"
#include "natlm/dds/idl/CameraFramePubSubTypes.h"
#include "natlm/dds/idl/HeadingLikelihoodPubSubTypes.h"
#include "natlm/dds/idl/PoseHypothesesPubSubTypes.h"
#include "natlm/dds/idl/TeamSummaryPubSubTypes.h"
#include "natlm/dds/raw_decode.hpp"
#include "natlm/record/mcap_reader.hpp"
#include "natlm/record/recorder.hpp"
#include "natlm/view/ring_panorama.hpp"
#include "natlm/view/view_server.hpp"
#include "record_test_support.hpp"
#include "scratch.hpp"
#include "synthetic_ring.hpp"

using namespace natlm;
using namespace std::chrono_literals;
namespace fs = std::filesystem;

namespace {

/// One HTTP exchange over a plain socket: the status code of the answer (0: none).
int httpStatus(unsigned short port, const std::string& request) {
  const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_port = htons(port);
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  if (::connect(fd, reinterpret_cast<sockaddr*>(&a), sizeof a) != 0) {
    ::close(fd);
    return 0;
  }
  timeval tv{5, 0};
  ::setsockopt(fd, SOL_SOCKET, SO_RCVTIMEO, &tv, sizeof tv);
  std::size_t sent = 0;
  while (sent < request.size()) {
    const ssize_t n = ::send(fd, request.data() + sent, request.size() - sent, MSG_NOSIGNAL);
    if (n <= 0) break;  // the server may answer and close before reading everything
    sent += static_cast<std::size_t>(n);
  }
  char buf[512];
  const ssize_t n = ::recv(fd, buf, sizeof buf - 1, 0);
  ::close(fd);
  if (n < 12) return 0;
  buf[n] = 0;
  return std::atoi(buf + 9);  // "HTTP/1.1 200 ..."
}

std::string get(const std::string& target) {
  return "GET " + target + " HTTP/1.1\r\nHost: 127.0.0.1\r\nConnection: close\r\n\r\n";
}

template <class Type, class Idl>
std::vector<std::uint8_t> serialize(const Idl& v) {
  Type type;
  eprosima::fastrtps::rtps::SerializedPayload_t payload(type.m_typeSize);
  EXPECT_TRUE(type.serialize(const_cast<Idl*>(&v), &payload));
  return {payload.data, payload.data + payload.length};
}

}  // namespace

TEST(ViewServer, ResolvesOnlyFilesInsideItsFolder) {
  natlm::testsupport::ScratchDir dir;
  const fs::path root = dir.path() / "www";
  fs::create_directories(root / "sub");
  dir.write("www/index.html", "<html></html>");
  dir.write("www/sub/a.js", "x");
  dir.write("secret.txt", "secret");
  fs::create_symlink(dir.path() / "secret.txt", root / "link.txt");
  const fs::path base = fs::canonical(root);
  EXPECT_EQ(view::resolveTarget(root, "/"), base / "index.html");
  EXPECT_EQ(view::resolveTarget(root, "/sub/a.js?v=1"), base / "sub" / "a.js");
  EXPECT_EQ(view::resolveTarget(root, "/sub/./a.js"), base / "sub" / "a.js");
  for (const char* bad :
       {"/../secret.txt", "/sub/../../secret.txt", "/%2e%2e/secret.txt", "/%2E%2E%2Fsecret.txt", "/link.txt",
        "/sub\\..\\..\\secret.txt", "/a%00b", "/%zz", "relative", ""})
    EXPECT_TRUE(view::resolveTarget(root, bad).empty()) << bad;
}

TEST(ViewServer, RefusesPathsOutsideItsFilesAndOversizedRequests) {
  natlm::testsupport::ScratchDir dir;
  fs::create_directories(dir.path() / "www");
  dir.write("www/index.html", "<html>natlm</html>");
  dir.write("secret.txt", "secret");
  fs::create_symlink(dir.path() / "secret.txt", dir.path() / "www" / "link.txt");
  view::ServerOptions o;
  o.root = dir.path() / "www";
  o.max_request_bytes = 4096;
  view::ViewServer server(o);
  const unsigned short port = server.port();
  EXPECT_EQ(httpStatus(port, get("/")), 200);
  EXPECT_EQ(httpStatus(port, get("/../secret.txt")), 403);
  EXPECT_EQ(httpStatus(port, get("/%2e%2e/secret.txt")), 403);
  EXPECT_EQ(httpStatus(port, get("/link.txt")), 403);
  EXPECT_EQ(httpStatus(port, get("/missing.js")), 404);
  EXPECT_EQ(httpStatus(port, "POST / HTTP/1.1\r\nHost: x\r\nContent-Length: 2\r\n\r\nab"), 405);
  EXPECT_EQ(httpStatus(port, "GET / HTTP/1.1\r\nHost: x\r\nX-Big: " + std::string(8000, 'a') + "\r\n\r\n"),
            413);
  EXPECT_EQ(httpStatus(port, "POST / HTTP/1.1\r\nHost: x\r\nContent-Length: 100000\r\n\r\n" +
                                 std::string(100000, 'b')),
            413);
  EXPECT_EQ(httpStatus(port, get("/ws")), 404);  // (no upgrade: no such file)
  const auto s = server.stats();
  EXPECT_EQ(s.refused_path, 3u);
  EXPECT_EQ(s.refused_size, 2u);
  EXPECT_THROW(view::ViewServer(view::ServerOptions{"127.0.0.1", 0, dir.path() / "nothing", 4096, 64, {}}),
               std::runtime_error);
  EXPECT_THROW(view::ViewServer(view::ServerOptions{"not-an-address", 0, o.root, 4096, 64, {}}),
               std::runtime_error);
}

TEST(ViewServer, ASlowPageLosesMessagesInsteadOfHoldingTheSources) {
  natlm::testsupport::ScratchDir dir;
  fs::create_directories(dir.path() / "www");
  dir.write("www/index.html", "<html></html>");
  view::ServerOptions o;
  o.root = dir.path() / "www";
  o.max_queued = 8;
  view::ViewServer server(o);
  // A client that connects and then reads nothing.
  namespace net = boost::asio;
  net::io_context ioc;
  boost::beast::websocket::stream<net::ip::tcp::socket> ws(ioc);
  ws.next_layer().connect({net::ip::make_address("127.0.0.1"), server.port()});
  ws.handshake("127.0.0.1", "/ws");
  for (int i = 0; i < 200 && server.stats().ws_clients == 0; ++i) std::this_thread::sleep_for(10ms);
  ASSERT_EQ(server.stats().ws_clients, 1u);
  const std::string big(256 * 1024, 'x');
  const auto t0 = std::chrono::steady_clock::now();
  for (int i = 0; i < 200; ++i) server.broadcast(big);
  const double took_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  for (int i = 0; i < 300 && server.stats().ws_sent + server.stats().ws_dropped < 200; ++i) {
    std::this_thread::sleep_for(10ms);
    if (server.stats().ws_dropped > 0 && i > 50) break;
  }
  const auto s = server.stats();
  EXPECT_GT(s.ws_dropped, 0u);                // 50 MB for a client that takes none: most dropped
  EXPECT_LE(s.ws_sent, 200u - s.ws_dropped);  // never more than offered
  EXPECT_LT(took_s, 5.0)
      << "broadcast waited for the client";  // (a bound far above its cost, not a speed figure)
}

TEST(ViewPage, EveryPanelDrawsInChromiumAndShowsTheLogsHeading) {
  natlm::testsupport::ScratchDir dir;
  dir.keep();  // the screenshot stays: <scratch>/page/view.png
  // A short match log: two robots on their own domains (heading 30 Hz, pose 30 Hz), their team
  // summaries on the team domain, 4 s, written by the recorder as natlm record writes it.
  const std::string log_path = dir.file("match.mcap");
  std::vector<std::int64_t> camera_stamps;
  {
    record::Recorder rec(log_path, 8192, 8);
    const int th = rec.addTopic({"natlm/heading", "natlm::idl::HeadingLikelihood"});
    const int tp = rec.addTopic({"natlm/pose", "natlm::idl::PoseHypotheses"});
    const int tt = rec.addTopic({"natlm/team/summary", "natlm::idl::TeamSummary"});
    const int tc = rec.addTopic({"natlm/camera", "natlm::idl::CameraFrame"});
    // Robot 1's camera, once a second: a 320 x 240 gradient with the horizon across row 100.
    std::vector<std::uint8_t> pixels(320 * 240 * 3);
    for (std::size_t i = 0; i < pixels.size(); ++i)
      pixels[i] = static_cast<std::uint8_t>((i / 3) % 320 * 255 / 320);
    const std::int64_t t0 = 1'700'000'000'000'000'000;
    for (int k = 0; k < 120; ++k) {
      const std::int64_t t = t0 + static_cast<std::int64_t>(k) * 33'333'333;
      for (std::uint8_t player : {std::uint8_t{1}, std::uint8_t{2}}) {
        idl::HeadingLikelihood h;
        ASSERT_TRUE(dds::toIdl(dds::test::makeSample(k * 10 + player, player), 0, h));
        const auto hb = serialize<idl::HeadingLikelihoodPubSubType>(h);
        rec.push(th, 40 + player, hb.data(), hb.size(), t, t + 1000);
        PoseHypotheses p;
        p.stamp_us = h.stamp_us();
        p.player = player;
        p.n = 2;
        p.hypotheses[0] = {0.7f, player == 1 ? -2.0f : 2.0f, 0.02f * static_cast<float>(k), 30.0f, {}};
        p.hypotheses[1] = {0.3f, player == 1 ? 2.0f : -2.0f, -0.02f * static_cast<float>(k), 210.0f, {}};
        idl::PoseHypotheses pi;
        ASSERT_TRUE(dds::toIdl(p, pi));
        const auto pb = serialize<idl::PoseHypothesesPubSubType>(pi);
        rec.push(tp, 40 + player, pb.data(), pb.size(), t, t + 1000);
        if (k % 30 == 0 && player == 1) {
          CameraFrame f;
          f.stamp_us = h.stamp_us();
          f.player = player;
          f.image = ImageView{pixels.data(), 320, 240, 320 * 3, PixelFormat::kBgr8};
          f.horizon = HorizonLine{0.0, 100.0, 319.0, 100.0};
          f.intrinsics = CameraIntrinsics{320, 240, 300.0, 300.0, 159.5, 119.5, 0.5};
          static idl::CameraFrame fi;  // (2.4 MB bound: not on the stack)
          ASSERT_TRUE(dds::toIdl(f, 0, fi));
          const auto fb = serialize<idl::CameraFramePubSubType>(fi);
          ASSERT_TRUE(rec.push(tc, 40 + player, fb.data(), fb.size(), t, t + 1000));
          camera_stamps.push_back(f.stamp_us);
        }
        if (k % 30 == 0) {
          TeamSummary s;
          s.stamp_us = h.stamp_us();
          s.player = player;
          s.x_m = player == 1 ? -2.0f : 2.0f;
          s.theta_deg = 30.0f;
          idl::TeamSummary si;
          ASSERT_TRUE(dds::toIdl(s, si));
          const auto sb = serialize<idl::TeamSummaryPubSubType>(si);
          rec.push(tt, 40, sb.data(), sb.size(), t, t + 1000);
        }
      }
    }
    rec.finish();
  }
  const record::McapLog log = record::loadMcap(log_path);
  ASSERT_TRUE(log.complete) << log.error;

  const std::string ring_path = dir.file("ring.yml");  // (the ring panel: its panorama and the peaks)
  natlm::testsupport::writeSyntheticRing(ring_path);
  record::test::Child viewer(
      NATLM_EXE, {"view", "--file", log_path, "--ring", ring_path, "--port", "0", "--seconds", "60"},
      dir.file("view.log"));
  ASSERT_TRUE(viewer.waitFor("natlm view: http://127.0.0.1:", 20s)) << viewer.output();
  const std::string out = viewer.output();
  const auto at = out.find("127.0.0.1:") + 10;
  const std::string port = out.substr(at, out.find('/', at) - at);
  const std::string check = std::string(NATLM_SOURCE_DIR) + "/tools/view-check";
  ASSERT_TRUE(fs::exists(check + "/node_modules/playwright-core"))
      << check << ": its npm packages are missing (scripts/setup.sh runs npm ci there)";
  ASSERT_TRUE(fs::exists("/usr/bin/chromium"))
      << "Debian's chromium is missing (scripts/setup.sh installs it)";
  std::string report;
  const int rc =
      record::test::runCommand(std::string(NATLM_NODE) + " " + check + "/check.mjs http://127.0.0.1:" + port +
                                   "/ " + dir.file("page") + " 30",
                               report);
  std::cout << report;
  ASSERT_EQ(rc, 0) << report;
  const auto j = nlohmann::json::parse(report.substr(report.find('{')));
  ASSERT_EQ(j["robots"].size(), 2u);
  ASSERT_EQ(j["canvases"].size(), 6u);  // two polar plots, two waterfalls, the field, the ring
  for (const auto& c : j["canvases"]) EXPECT_GT(c["differing_pixels"].get<int>(), 100) << c;
  EXPECT_EQ(j["field_hypotheses"].get<int>(), 4);
  EXPECT_EQ(j["field_teammates"].get<int>(), 2);
  EXPECT_TRUE(j["file_slider"].get<bool>());
  // Robot 1's camera frame (the log has 4), shown as the JPEG the server made of one of them.
  ASSERT_EQ(j["cameras"].size(), 1u) << j["cameras"];
  EXPECT_EQ(j["cameras"][0]["key"], "41/1");
  EXPECT_EQ(j["cameras"][0]["width"], 320);
  EXPECT_EQ(j["cameras"][0]["height"], 240);
  EXPECT_NE(
      std::find(camera_stamps.begin(), camera_stamps.end(), j["cameras"][0]["stamp_us"].get<std::int64_t>()),
      camera_stamps.end())
      << j["cameras"][0];
  EXPECT_TRUE(fs::exists(dir.file("page/view.png")));
  // The heading each panel shows is the log's at the stamp it shows: its most likely bin.
  for (const auto& r : j["robots"]) {
    const std::int64_t stamp = r["stamp_us"].get<std::int64_t>();
    bool found = false;
    for (const auto& m : log.messages) {
      if (log.channel(m.channel_id)->topic != "natlm/heading") continue;
      HeadingLikelihood h;
      const auto d = log.data(m);
      ASSERT_EQ(dds::decodeRaw(d.data(), d.size(), h), nullptr);
      if (h.stamp_us != stamp ||
          r["key"].get<std::string>() != std::to_string(40 + h.player) + "/" + std::to_string(h.player))
        continue;
      const auto best = static_cast<double>(std::max_element(h.p.begin(), h.p.end()) - h.p.begin());
      EXPECT_DOUBLE_EQ(r["peak_deg"].get<double>(), best) << r;
      EXPECT_EQ(r["shown"].get<std::string>(), std::to_string(static_cast<int>(best)) + ".0");
      found = true;
    }
    EXPECT_TRUE(found) << "no heading in the log with the stamp shown: " << r;
  }
  viewer.signal(SIGINT);
  EXPECT_EQ(viewer.wait(20s), 0) << viewer.output();
}

TEST(ViewServer, ServesTheRingsPanoramaItMadeBeforeItsFolder) {
  // natlm view --ring: the ring's panorama as a PNG at /ring.png, bearing 0 at the left; bins no
  // frame saw are grey.
  ring::Ring r = natlm::testsupport::syntheticRing();
  r.weight[720] = 0.0f;  // (bearing 180: unseen)
  const std::string png = view::ringPanoramaPng(r, 4);
  const cv::Mat img = cv::imdecode(std::vector<unsigned char>(png.begin(), png.end()), cv::IMREAD_COLOR);
  ASSERT_FALSE(img.empty());
  EXPECT_EQ(img.cols, r.bins);
  EXPECT_EQ(img.rows, 4);
  EXPECT_EQ(img.at<cv::Vec3b>(2, 720), cv::Vec3b(128, 128, 128));
  // Bright where the ring's Y is high (sin 3a peaks at 30 deg: bin 120), dark where low (90 deg).
  const auto luma = [&](int k) {
    return img.at<cv::Vec3b>(1, k)[0] + img.at<cv::Vec3b>(1, k)[1] + img.at<cv::Vec3b>(1, k)[2];
  };
  EXPECT_GT(luma(120), luma(360) + 200);

  natlm::testsupport::ScratchDir dir;
  fs::create_directories(dir.path() / "www");
  dir.write("www/index.html", "<html>natlm</html>");
  view::ServerOptions o;
  o.root = dir.path() / "www";
  o.generated["/ring.png"] = {png, "image/png"};
  view::ViewServer server(o);
  EXPECT_EQ(httpStatus(server.port(), get("/ring.png")), 200);
  EXPECT_EQ(httpStatus(server.port(), get("/other.png")), 404);
  EXPECT_THROW((void)view::ringPanoramaPng(ring::Ring{}), std::invalid_argument);
}
