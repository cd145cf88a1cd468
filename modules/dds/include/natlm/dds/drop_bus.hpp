#pragma once
// Fault injection: a Bus decorator that drops a share of the samples published through it, in a
// reproducible pattern (a seeded generator), the way a lossy link would (style.md: "fault
// injection in the transport"). Works over any bus; drops are counted in dropped_injected.
#include <cstdint>
#include <map>
#include <string>

#include "natlm/interfaces/bus.hpp"

namespace natlm::dds {

class DropBus final : public Bus {
 public:
  /// Drops each published sample with probability `drop_fraction` (0..1).
  DropBus(Bus& inner, double drop_fraction, std::uint64_t seed = 1)
      : inner_(inner), threshold_(static_cast<std::uint64_t>(drop_fraction * 1e6)), state_(seed) {}

  /// The decision for the next sample, exposed so a test can predict which samples a peer drops.
  static bool nextDrop(std::uint64_t& state, double drop_fraction) {
    return nextDrop(state, static_cast<std::uint64_t>(drop_fraction * 1e6));
  }
  static bool nextDrop(std::uint64_t& state, std::uint64_t threshold_ppm) {
    state = state * 6364136223846793005ull + 1442695040888963407ull;  // LCG (Knuth's MMIX constants)
    return (state >> 33) % 1000000ull < threshold_ppm;
  }

  void publishErased(std::string_view topic, std::string_view type, const void* sample) override {
    if (nextDrop(state_, threshold_)) {
      auto it = dropped_.find(topic);
      if (it == dropped_.end()) it = dropped_.emplace(std::string(topic), 0).first;  // first drop only
      ++it->second;
      return;
    }
    inner_.publishErased(topic, type, sample);
  }
  void subscribeErased(std::string_view topic, std::string_view type, ErasedCallback callback,
                       ErasedVerify verify) override {
    inner_.subscribeErased(topic, type, std::move(callback), verify);
  }
  int poll() override { return inner_.poll(); }
  [[nodiscard]] TopicStats stats(std::string_view topic) const override {
    TopicStats s = inner_.stats(topic);
    const auto it = dropped_.find(topic);
    if (it != dropped_.end()) s.dropped_injected += it->second;
    return s;
  }
  [[nodiscard]] std::vector<std::string> topics() const override { return inner_.topics(); }

 private:
  Bus& inner_;
  std::uint64_t threshold_;
  std::uint64_t state_;
  std::map<std::string, std::uint64_t, std::less<>> dropped_;
};

}  // namespace natlm::dds
