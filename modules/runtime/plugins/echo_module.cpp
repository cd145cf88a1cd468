// echo: the test module of the runtime. Takes every HeadingLikelihood on its input, keeps the
// latest, and on each tick republishes it on its output (when a new one came in) with the
// stamp unchanged, so a chain source -> echo -> subscriber measures the host's wiring and delay.
#include "natlm/core/config.hpp"
#include "natlm/interfaces/plugin.hpp"

namespace natlm::runtime {

inline constexpr PortInfo kEchoInputs[] = {port<HeadingLikelihood>("in", 0.0, "any heading likelihood")};
inline constexpr PortInfo kEchoOutputs[] = {
    port<HeadingLikelihood>("out", 0.0, "the latest input, unchanged")};
inline constexpr ParameterInfo kEchoParameters[] = {
    {"max_age_ms", "ms", 0, 60000, "inputs older than this at tick time are not echoed (0: no limit)"}};
inline constexpr ModuleInfo kEchoModule{"echo",
                                        "0.2.0",
                                        "republishes the latest heading likelihood",
                                        "runtime/echo.yml",
                                        kEchoInputs,
                                        kEchoOutputs,
                                        kEchoParameters};

class EchoModule final : public Module {
 public:
  EchoModule(const Config& c, const RobotIdentity&)
      : max_age_us_(static_cast<std::int64_t>(c.number("max_age_ms", 0.0, 60000.0) * 1000.0)) {
    latest_.p.reserve(3600);
  }
  [[nodiscard]] const ModuleInfo& info() const override { return kEchoModule; }
  void connect(Bus& bus) override {
    bus.subscribe<HeadingLikelihood>("in", [this](const HeadingLikelihood& h) {
      // Every field (the camera's yaw too); the bins within the reserved capacity: no allocation.
      if (h.p.size() > latest_.p.capacity())
        return;  // (more than 3600 bins: not a likelihood verify() passes)
      latest_ = h;
      fresh_ = true;
    });
  }
  void tick(Bus& bus, std::int64_t now_us) override {
    if (!fresh_) return;
    fresh_ = false;
    if (max_age_us_ > 0 && now_us - latest_.stamp_us > max_age_us_) return;
    bus.publish("out", latest_);
  }

 private:
  std::int64_t max_age_us_;
  HeadingLikelihood latest_;
  bool fresh_ = false;
};

}  // namespace natlm::runtime

NATLM_REGISTER_MODULE(natlm::runtime::EchoModule, natlm::runtime::kEchoModule);
