// ViewFeed (view_feed.hpp).
#include "natlm/view/view_feed.hpp"

#include <chrono>
#include <cmath>
#include <nlohmann/json.hpp>
#include <vector>

#include "natlm/dds/raw_decode.hpp"
#include "natlm/view/camera_jpeg.hpp"

namespace natlm::view {
namespace {

using nlohmann::json;

double round3(double v) { return std::round(v * 1000.0) / 1000.0; }

std::int64_t systemNowNs() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(
             std::chrono::system_clock::now().time_since_epoch())
      .count();
}

json headingJson(const HeadingLikelihood& h) {
  std::size_t best = 0;
  for (std::size_t k = 1; k < h.p.size(); ++k)
    if (h.p[k] > h.p[best]) best = k;
  const double peak = h.p.empty() ? 0.0 : static_cast<double>(h.p[best]);
  std::vector<int> scaled(h.p.size());
  for (std::size_t k = 0; k < h.p.size(); ++k)
    scaled[k] = peak > 0.0 ? static_cast<int>(std::lround(1000.0 * static_cast<double>(h.p[k]) / peak)) : 0;
  return {
      {"t", "heading"},
      {"player", h.player},
      {"stamp_us", h.stamp_us},
      {"peak_deg", round3(static_cast<double>(best) * h.binWidthDeg())},  // bin k: k degrees +- half a bin
      {"confidence", round3(h.confidence)},
      {"yaw_deg", round3(h.camera_yaw_deg)},
      {"p", scaled}};
}

json poseJson(const PoseHypotheses& p) {
  json hyps = json::array();
  for (int i = 0; i < p.n; ++i) {
    const auto& h = p.hypotheses[static_cast<std::size_t>(i)];
    hyps.push_back({round3(h.weight), round3(h.x_m), round3(h.y_m), round3(h.theta_deg)});
  }
  return {
      {"t", "pose"}, {"player", p.player}, {"stamp_us", p.stamp_us}, {"status", p.status}, {"hyps", hyps}};
}

json teamJson(const TeamSummary& s) {
  return {{"t", "team"},
          {"player", s.player},
          {"stamp_us", s.stamp_us},
          {"x_m", round3(s.x_m)},
          {"y_m", round3(s.y_m)},
          {"theta_deg", round3(s.theta_deg)},
          {"heading_confidence", round3(s.heading_confidence)},
          {"flags", s.flags}};
}

}  // namespace

bool ViewFeed::cameraDue(const std::string& key) {
  const auto now = std::chrono::steady_clock::now();
  std::lock_guard<std::mutex> lock(mutex_);
  const auto it = camera_shown_.find(key);
  if (it != camera_shown_.end() && now - it->second < std::chrono::duration<double>(1.0 / kCameraHz))
    return false;
  camera_shown_[key] = now;
  return true;
}

void ViewFeed::onSample(int domain, std::string_view topic, const std::uint8_t* data, std::size_t size,
                        std::int64_t publish_time_ns) {
  json j;
  const char* bad = nullptr;
  if (topic == "natlm/camera") {
    if (!files_ || size < 6) return;
    const std::string key = std::to_string(domain) + "_" + std::to_string(data[5]);  // (the player key)
    if (!cameraDue(key)) return;
    std::vector<std::uint8_t> pixels;  // (the decoded image: at most kCameraHz frames a second get here)
    CameraFrame f;
    if ((bad = dds::decodeRaw(data, size, pixels, f)) == nullptr) {
      const std::string url = "/camera/" + key + ".jpg";
      files_(url, cameraJpeg(f), "image/jpeg");
      j = {{"t", "camera"},      {"player", f.player},  {"stamp_us", f.stamp_us},
           {"w", f.image.width}, {"h", f.image.height}, {"url", url + "?s=" + std::to_string(f.stamp_us)}};
    }
  } else if (topic == "natlm/heading") {
    HeadingLikelihood h;
    if ((bad = dds::decodeRaw(data, size, h)) == nullptr) j = headingJson(h);
  } else if (topic == "natlm/pose") {
    PoseHypotheses p;
    if ((bad = dds::decodeRaw(data, size, p)) == nullptr) j = poseJson(p);
  } else if (topic == "natlm/team/summary") {
    TeamSummary s;
    if ((bad = dds::decodeRaw(data, size, s)) == nullptr) j = teamJson(s);
  } else {
    return;
  }
  const double delay_ms = static_cast<double>(systemNowNs() - publish_time_ns) / 1e6;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    ++samples_;
    Counter& c = period_[std::to_string(domain) + " " + std::string(topic)];
    ++c.n;
    if (bad != nullptr) {
      ++c.bad;
      ++undecodable_;
      return;
    }
    if (live_) c.delay_ms_sum += delay_ms;
  }
  j["domain"] = domain;
  j["pub_ms"] = live_ ? static_cast<double>(publish_time_ns / 1000) / 1000.0 : 0.0;
  sink_(j.dump());
}

std::string ViewFeed::statsJson(double period_s, const ServerStats& server) {
  json topics = json::array();
  std::lock_guard<std::mutex> lock(mutex_);
  for (const auto& [key, c] : period_) {
    const std::uint64_t good = c.n - c.bad;
    topics.push_back({key, round3(static_cast<double>(c.n) / period_s), c.bad,
                      good > 0 ? round3(c.delay_ms_sum / static_cast<double>(good)) : 0.0});
  }
  period_.clear();
  return json{{"t", "stats"}, {"topics", topics}, {"sent", server.ws_sent}, {"dropped", server.ws_dropped}}
      .dump();
}

std::uint64_t ViewFeed::samples() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return samples_;
}
std::uint64_t ViewFeed::undecodable() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return undecodable_;
}

}  // namespace natlm::view
