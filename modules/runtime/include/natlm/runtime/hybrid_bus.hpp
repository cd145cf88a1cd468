#pragma once
// HybridBus: what a host's modules see. Every sample is delivered in-process, synchronously (no
// copy, no serialisation); samples of types DDS can carry (DdsBus::carries: camera frames only on
// the topics the DDS config lists) also go out on the DDS bus, and remote DDS samples come in
// through poll(). DdsBus skips its own participant's samples, so a local
// subscriber never sees a sample twice. Topics under "natlm/team/" go to the team participant
// (unicast to teammates, config/dds/team.xml) when there is one, the rest to the local one.
#include <algorithm>

#include "natlm/dds/dds_bus.hpp"
#include "natlm/interfaces/bus.hpp"

namespace natlm::runtime {

class HybridBus final : public Bus {
 public:
  HybridBus(InProcessBus& local, dds::DdsBus* remote, dds::DdsBus* team = nullptr)
      : local_(local), remote_(remote), team_(team) {}

  /// The DDS bus a topic travels on, or nullptr (in-process only).
  [[nodiscard]] dds::DdsBus* route(std::string_view topic) const {
    return team_ != nullptr && topic.starts_with("natlm/team/") ? team_ : remote_;
  }

  void publishErased(std::string_view topic, std::string_view type, const void* sample) override {
    local_.publishErased(topic, type, sample);
    if (auto* r = route(topic); r != nullptr && r->carries(topic, type))
      r->publishErased(topic, type, sample);
  }
  void subscribeErased(std::string_view topic, std::string_view type, ErasedCallback callback,
                       ErasedVerify verify) override {
    if (auto* r = route(topic); r != nullptr && r->carries(topic, type))
      r->subscribeErased(topic, type, callback, verify);
    local_.subscribeErased(topic, type, std::move(callback), verify);
  }
  int poll() override {
    return (remote_ != nullptr ? remote_->poll() : 0) + (team_ != nullptr ? team_->poll() : 0);
  }
  [[nodiscard]] TopicStats stats(std::string_view topic) const override {
    TopicStats s = local_.stats(topic);
    const dds::DdsBus* bus = route(topic);
    if (bus == nullptr) return s;
    const TopicStats r = bus->stats(topic);
    s.received += r.received;
    s.dropped_invalid += r.dropped_invalid;
    s.deadline_missed = r.deadline_missed;
    s.latency_last_us = r.latency_last_us;
    s.latency_max_us = r.latency_max_us;
    return s;
  }
  [[nodiscard]] std::vector<std::string> topics() const override {
    std::vector<std::string> t = local_.topics();
    for (const dds::DdsBus* bus : {remote_, team_})
      if (bus != nullptr)
        for (auto& r : bus->topics())
          if (std::find(t.begin(), t.end(), r) == t.end()) t.push_back(r);
    return t;
  }

 private:
  InProcessBus& local_;
  dds::DdsBus* remote_;
  dds::DdsBus* team_;
};

}  // namespace natlm::runtime
