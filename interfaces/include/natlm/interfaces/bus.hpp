#pragma once
// The bus: typed publish / subscribe of representations on named topics. Modules see only this
// interface; the transport behind it is a host's choice (architecture.md, "Layers", 3):
// InProcessBus below for tests and single-process firmware, natlm::dds::DdsBus for Fast DDS.
//
// Delivery contract, the same for every bus:
//  - a subscriber's callback runs on the thread that calls publish() (in-process) or poll() (DDS),
//    never concurrently with the module's tick() when the host drives both from one thread;
//  - every sample is verified (representations.hpp) before a callback sees it; a failing sample is
//    dropped and counted in TopicStats::dropped_invalid, and the callback never runs for it;
//  - the reference a callback gets is valid only during the call (copy what you keep).
#include <cstdint>
#include <functional>
#include <map>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "natlm/interfaces/representations.hpp"

namespace natlm {

/// Counters of one topic as seen by one bus (monotonic; a host prints their rates).
struct TopicStats {
  std::uint64_t published = 0;        ///< samples written by this bus
  std::uint64_t received = 0;         ///< samples delivered to callbacks (after verification)
  std::uint64_t dropped_invalid = 0;  ///< samples that failed verify() or could not be converted
  std::uint64_t dropped_injected = 0; ///< samples dropped on purpose by a fault-injection decorator
  std::uint64_t deadline_missed = 0;  ///< periods of the topic's staleness limit without a new sample,
                                      ///< counted by the receiver (DDS only: TopicQos::stale_after_ms)
  std::int64_t latency_last_us = 0;   ///< source timestamp to delivery of the last sample (DDS only)
  std::int64_t latency_max_us = 0;    ///< largest latency since the last resetLatency() (DDS only)
};

class Bus {
 public:
  using ErasedCallback = std::function<void(const void* sample)>;
  using ErasedVerify = VerifyResult (*)(const void* sample, const VerifyContext& ctx);

  virtual ~Bus() = default;

  template <class T>
  void publish(std::string_view topic, const T& sample) {
    publishErased(topic, RepresentationName<T>::value, &sample);
  }
  /// `callback(const T&)` runs for every verified sample on `topic`.
  template <class T, class F>
  void subscribe(std::string_view topic, F callback) {
    subscribeErased(
        topic, RepresentationName<T>::value,
        [cb = std::move(callback)](const void* s) { cb(*static_cast<const T*>(s)); },
        [](const void* s, const VerifyContext& c) { return verify(*static_cast<const T*>(s), c); });
  }

  /// Delivers samples that arrived since the last call (no-op for synchronous buses). Returns how
  /// many callbacks ran.
  virtual int poll() = 0;
  [[nodiscard]] virtual TopicStats stats(std::string_view topic) const = 0;
  [[nodiscard]] virtual std::vector<std::string> topics() const = 0;

  // The type-erased primitives: implemented by buses and forwarded by decorators. `type` is the
  // RepresentationName of the sample's C++ type; a topic carries exactly one type.
  virtual void publishErased(std::string_view topic, std::string_view type, const void* sample) = 0;
  virtual void subscribeErased(std::string_view topic, std::string_view type, ErasedCallback callback,
                               ErasedVerify verify) = 0;
};

/// Synchronous bus inside one process: publish() verifies the sample once and calls every
/// subscriber of the topic before it returns. No copy, no allocation after the subscriptions.
class InProcessBus final : public Bus {
 public:
  explicit InProcessBus(VerifyContext ctx = {}) : ctx_(ctx) {}

  void publishErased(std::string_view topic, std::string_view type, const void* sample) override {
    Topic& t = topicFor(topic, type);
    ++t.stats.published;
    if (t.subscribers.empty()) return;
    if (t.verify != nullptr && t.verify(sample, ctx_) != nullptr) {
      t.stats.dropped_invalid += t.subscribers.size();
      return;
    }
    for (auto& cb : t.subscribers) {
      ++t.stats.received;
      cb(sample);
    }
  }
  void subscribeErased(std::string_view topic, std::string_view type, ErasedCallback callback,
                       ErasedVerify verify) override {
    Topic& t = topicFor(topic, type);
    t.verify = verify;
    t.subscribers.push_back(std::move(callback));
  }
  int poll() override { return 0; }
  [[nodiscard]] TopicStats stats(std::string_view topic) const override {
    const auto it = topics_.find(topic);
    return it == topics_.end() ? TopicStats{} : it->second.stats;
  }
  [[nodiscard]] std::vector<std::string> topics() const override {
    std::vector<std::string> out;
    for (const auto& [name, t] : topics_) out.push_back(name);
    return out;
  }
  VerifyContext& verifyContext() { return ctx_; }

 private:
  struct Topic {
    std::string type;
    ErasedVerify verify = nullptr;
    std::vector<ErasedCallback> subscribers;
    TopicStats stats;
  };
  Topic& topicFor(std::string_view topic, std::string_view type) {
    auto it = topics_.find(topic);
    if (it == topics_.end()) it = topics_.emplace(std::string(topic), Topic{std::string(type), nullptr, {}, {}}).first;
    if (it->second.type != type)
      throw std::logic_error("topic '" + std::string(topic) + "' carries " + it->second.type + ", not " +
                             std::string(type));
    return it->second;
  }
  VerifyContext ctx_;
  std::map<std::string, Topic, std::less<>> topics_;
};

/// Renames topics on the way through: a module keeps its declared topic names and the host's
/// wiring (runtime config) maps them onto the system's topics. Unmapped names pass unchanged.
class RemappingBus final : public Bus {
 public:
  RemappingBus(Bus& inner, std::map<std::string, std::string, std::less<>> map)
      : inner_(inner), map_(std::move(map)) {}
  void publishErased(std::string_view topic, std::string_view type, const void* sample) override {
    inner_.publishErased(resolve(topic), type, sample);
  }
  void subscribeErased(std::string_view topic, std::string_view type, ErasedCallback callback,
                       ErasedVerify verify) override {
    inner_.subscribeErased(resolve(topic), type, std::move(callback), verify);
  }
  int poll() override { return inner_.poll(); }
  [[nodiscard]] TopicStats stats(std::string_view topic) const override { return inner_.stats(resolve(topic)); }
  [[nodiscard]] std::vector<std::string> topics() const override { return inner_.topics(); }
  [[nodiscard]] std::string_view resolve(std::string_view topic) const {
    const auto it = map_.find(topic);
    return it == map_.end() ? topic : std::string_view(it->second);
  }

 private:
  Bus& inner_;
  std::map<std::string, std::string, std::less<>> map_;
};

}  // namespace natlm
