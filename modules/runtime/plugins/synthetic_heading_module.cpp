// synthetic_heading: publishes a HeadingLikelihood shaped like the real module's output (a von
// Mises peak plus a uniform floor) whose peak turns at a configured rate. A stand-in publisher for
// demos, latency runs and for developing the filter side without a camera.
#include <cmath>
#include <numbers>

#include "natlm/core/config.hpp"
#include "natlm/interfaces/plugin.hpp"

namespace natlm::runtime {

inline constexpr PortInfo kSyntheticHeadingOutputs[] = {port<HeadingLikelihood>(
    "natlm/heading", 0.0, "a turning von Mises peak over a uniform floor, once per tick")};
inline constexpr ParameterInfo kSyntheticHeadingParameters[] = {
    {"turn_deg_per_s", "deg/s", -720, 720, "how fast the peak turns"},
    {"kappa", "", 0, 5000, "von Mises concentration of the peak"},
    {"peak_weight", "", 0, 1, "mass of the peak; the rest is uniform"}};
inline constexpr ModuleInfo kSyntheticHeadingModule{"synthetic_heading",
                                                    "0.2.0",
                                                    "a stand-in heading source",
                                                    "runtime/synthetic_heading.yml",
                                                    {},
                                                    kSyntheticHeadingOutputs,
                                                    kSyntheticHeadingParameters};

class SyntheticHeadingModule final : public Module {
 public:
  SyntheticHeadingModule(const Config& c, const RobotIdentity& robot)
      : turn_deg_per_s_(c.number("turn_deg_per_s", -720.0, 720.0)),
        kappa_(c.number("kappa", 0.0, 5000.0)),
        peak_weight_(c.number("peak_weight", 0.0, 1.0)) {
    out_.p.resize(360);
    out_.player = robot.player;
  }
  [[nodiscard]] const ModuleInfo& info() const override { return kSyntheticHeadingModule; }
  void connect(Bus&) override {}
  void tick(Bus& bus, std::int64_t now_us) override {
    if (start_us_ == 0) start_us_ = now_us;
    const double centre = std::fmod(turn_deg_per_s_ * static_cast<double>(now_us - start_us_) * 1e-6, 360.0);
    double sum = 0.0;
    for (int k = 0; k < 360; ++k) {
      const double d = (k - centre) * std::numbers::pi / 180.0;
      const double v = std::exp(kappa_ * (std::cos(d) - 1.0));
      out_.p[static_cast<std::size_t>(k)] = static_cast<float>(v);
      sum += v;
    }
    for (auto& x : out_.p) x = static_cast<float>(peak_weight_ * x / sum + (1.0 - peak_weight_) / 360.0);
    out_.stamp_us = now_us;
    out_.confidence = static_cast<float>(peak_weight_);
    out_.n_modes = 1;
    out_.modes[0] = HeadingMode{
        static_cast<float>(centre < 0 ? centre + 360.0 : centre), static_cast<float>(peak_weight_),
        static_cast<float>(kappa_ > 0 ? 180.0 / std::numbers::pi / std::sqrt(kappa_) : 180.0)};
    if (out_.modes[0].centre_heading_deg >= 360.0f) out_.modes[0].centre_heading_deg = 0.0f;
    bus.publish("natlm/heading", out_);
  }

 private:
  double turn_deg_per_s_, kappa_, peak_weight_;
  std::int64_t start_us_ = 0;
  HeadingLikelihood out_;
};

}  // namespace natlm::runtime

NATLM_REGISTER_MODULE(natlm::runtime::SyntheticHeadingModule, natlm::runtime::kSyntheticHeadingModule);
