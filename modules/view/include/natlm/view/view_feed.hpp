#pragma once
// ViewFeed: what natlm view sends its page. Each sample (the serialized bytes of natlm/heading,
// natlm/pose or natlm/team/summary, live from RawTap or from an MCAP file) becomes one JSON text
// (nlohmann::json); per topic and sender it counts samples, undecodable ones and the delay from the
// writer's stamp to here, for a stats message once per period. A natlm/camera frame, at most
// kCameraHz per sender (of wall time: the rest are skipped), becomes a JPEG the page loads from the server
// (camera_jpeg.hpp; FileSink) and a message saying where.
//
// Messages (all with "t", "domain", "player"):
//   heading: stamp_us, pub_ms (the writer's source time, ms since the epoch; 0 from a log), peak_deg (the
//   most
//            likely bin's centre), confidence, yaw_deg, p (360 values scaled to 0..1000 of the peak)
//   pose:    stamp_us, pub_ms, status, hyps ([weight, x_m, y_m, theta_deg] each, best first)
//   team:    stamp_us, x_m, y_m, theta_deg, heading_confidence, flags
//   camera:  stamp_us, w, h, url (the JPEG's address, its stamp as the query)
//   stats:   topics ([key, rate_hz, undecodable, delay_ms]), sent, dropped (the server's)
#include <chrono>
#include <cstdint>
#include <functional>
#include <map>
#include <mutex>
#include <string>
#include <string_view>

#include "natlm/view/view_server.hpp"

namespace natlm::view {

class ViewFeed {
 public:
  using Sink = std::function<void(std::string)>;
  /// Serves a file the page loads: target (e.g. "/camera/41_1.jpg"), body, content type.
  using FileSink = std::function<void(const std::string&, std::string, std::string)>;
  static constexpr double kCameraHz = 4.0;  ///< camera frames shown per second and sender, at most
  /// `live`: samples arrive now (the delay from the writer's stamp is measured); otherwise they come
  /// from a log and pub_ms is 0. Without `files` camera frames are ignored.
  ViewFeed(Sink sink, bool live, FileSink files = {})
      : sink_(std::move(sink)), files_(std::move(files)), live_(live) {}

  /// From any thread. Topics other than the three and natlm/camera are ignored.
  void onSample(int domain, std::string_view topic, const std::uint8_t* data, std::size_t size,
                std::int64_t publish_time_ns);
  /// The stats message over the time since the last call (`period_s`), counters then restarted.
  std::string statsJson(double period_s, const ServerStats& server);
  /// Samples handed in and those that did not decode, since construction.
  [[nodiscard]] std::uint64_t samples() const;
  [[nodiscard]] std::uint64_t undecodable() const;

 private:
  struct Counter {
    std::uint64_t n = 0, bad = 0;
    double delay_ms_sum = 0.0;
  };
  /// Whether a camera frame of `key` is due now (kCameraHz); notes it if so.
  bool cameraDue(const std::string& key);

  Sink sink_;
  FileSink files_;
  bool live_;
  std::map<std::string, std::chrono::steady_clock::time_point> camera_shown_;  // the last shown per sender
  mutable std::mutex mutex_;
  std::map<std::string, Counter> period_;
  std::uint64_t samples_ = 0, undecodable_ = 0;
};

}  // namespace natlm::view
