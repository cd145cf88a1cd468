#pragma once
// HybridBus: what a host's modules see. Every sample is delivered in-process, synchronously (no
// copy, no serialisation); samples of types DDS can carry also go out on the DDS bus, and remote
// DDS samples come in through poll(). DdsBus skips its own participant's samples, so a local
// subscriber never sees a sample twice.
#include "natlm/dds/dds_bus.hpp"
#include "natlm/interfaces/bus.hpp"

namespace natlm::runtime {

class HybridBus final : public Bus {
 public:
  HybridBus(InProcessBus& local, dds::DdsBus* remote) : local_(local), remote_(remote) {}

  void publishErased(std::string_view topic, std::string_view type, const void* sample) override {
    local_.publishErased(topic, type, sample);
    if (remote_ != nullptr && dds::ddsSupports(type)) remote_->publishErased(topic, type, sample);
  }
  void subscribeErased(std::string_view topic, std::string_view type, ErasedCallback callback,
                       ErasedVerify verify) override {
    if (remote_ != nullptr && dds::ddsSupports(type)) remote_->subscribeErased(topic, type, callback, verify);
    local_.subscribeErased(topic, type, std::move(callback), verify);
  }
  int poll() override { return remote_ != nullptr ? remote_->poll() : 0; }
  [[nodiscard]] TopicStats stats(std::string_view topic) const override {
    TopicStats s = local_.stats(topic);
    if (remote_ == nullptr) return s;
    const TopicStats r = remote_->stats(topic);
    s.received += r.received;
    s.dropped_invalid += r.dropped_invalid;
    s.deadline_missed = r.deadline_missed;
    s.latency_last_us = r.latency_last_us;
    s.latency_max_us = r.latency_max_us;
    return s;
  }
  [[nodiscard]] std::vector<std::string> topics() const override {
    std::vector<std::string> t = local_.topics();
    if (remote_ != nullptr)
      for (auto& r : remote_->topics())
        if (std::find(t.begin(), t.end(), r) == t.end()) t.push_back(r);
    return t;
  }

 private:
  InProcessBus& local_;
  dds::DdsBus* remote_;
};

}  // namespace natlm::runtime
