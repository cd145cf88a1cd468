// The simulator as an evaluation scene: frames rendered by natlm::sim, sampled along the
// kinematic horizon by the horizon module, truth from the sim's static world.
#include <cmath>

#include "eval_scene.hpp"
#include "natlm/cli/options.hpp"
#include "natlm/core/angles.hpp"
#include "natlm/core/config.hpp"
#include "natlm/horizon/frame_from_mat.hpp"
#include "natlm/horizon/horizon_sampler.hpp"
#include "natlm/horizon/params.hpp"
#include "natlm/sim/camera_model.hpp"
#include "natlm/sim/ground_truth.hpp"
#include "natlm/sim/renderer.hpp"
#include "natlm/sim/sim_config.hpp"
#include "natlm/sim/world.hpp"

namespace natlm::landmarks::eval {
namespace {

// "random:<seed>[:<style>]" (style as natlm sim frames --style), "file:<path>" or "<path>.yml", else a preset.
sim::World worldFor(const std::string& spec) {
  if (spec.rfind("random:", 0) == 0) {
    const std::string rest = spec.substr(7);
    const std::size_t colon = rest.find(':');
    const std::uint64_t seed = std::stoull(rest.substr(0, colon));
    return colon == std::string::npos ? sim::randomWorld(seed)
                                      : sim::randomWorld(seed, sim::randomWorldStyle(rest.substr(colon + 1)));
  }
  if (spec.rfind("file:", 0) == 0) return sim::loadWorld(spec.substr(5));
  if (spec.size() > 4 && spec.substr(spec.size() - 4) == ".yml") return sim::loadWorld(spec);
  return sim::presetWorld(spec);
}

class SimScene final : public Scene {
 public:
  SimScene(const std::string& spec, bool occluders)
      : spec_(spec),
        world_(worldFor(spec)),
        params_(sim::loadSimParams(sim::defaultSimParamsPath(sim::defaultConfigDir()))),
        renderer_(world_, params_.camera),
        truth_(world_),
        sampler_(horizon::loadSamplerParams(Config::load(natlm::cli::defaultConfigDir() + "/horizon.yml"))),
        occluders_(occluders) {
  }
  [[nodiscard]] std::string name() const override { return "sim:" + spec_; }
  void scan(const Pose2& pose, std::uint64_t noise_seed, std::uint64_t shared_seed, HorizonScan& out) override {
    sim::Rng shared(shared_seed);
    if (occluders_) renderer_.setOccluders(sim::placeOccluders(world_, shared, pose.x_m, pose.y_m));
    else renderer_.setOccluders({});
    sim::Rng rng(noise_seed);
    // A robot standing still (the report: no edges at all while walking), head slightly down.
    sim::RobotPose rp;
    rp.x_m = pose.x_m;
    rp.y_m = pose.y_m;
    rp.heading_deg = pose.heading_deg;
    rp.pitch_deg = rng.uniform(0.0, 8.0);
    rp.roll_deg = rng.truncatedNormal(1.0, 3.0);
    rp = sim::withHeight(rp, params_.camera);
    const sim::Effects fx = sim::drawEffects(params_.effects, rng, true);
    const cv::Mat& img = renderer_.render(rp, fx, rng);
    const HorizonLine h = sim::kinematicHorizon(params_.camera, rp, params_.horizon.pitch_sigma_deg,
                                                params_.horizon.roll_sigma_deg, rng);
    sampler_.sample(horizon::frameFromMat(img, h, params_.camera.intr), out);
  }
  [[nodiscard]] double range(double x_m, double y_m, double bearing_deg) const override {
    double hx = 0.0, hy = 0.0;
    if (!truth_.hitPoint(x_m, y_m, bearing_deg, params_.camera.intr.height_m, hx, hy)) return INFINITY;
    return std::hypot(hx - x_m, hy - y_m);
  }
  [[nodiscard]] double rangeFromCentre(double bearing_deg) const override {
    // The truth natlm sim frames writes as surroundings.csv.
    return truth_.rangeFromCentre(bearing_deg, params_.camera.intr.height_m);
  }
  [[nodiscard]] double fieldHalfLength() const override { return 0.5 * world_.field.length_m; }
  [[nodiscard]] double fieldHalfWidth() const override { return 0.5 * world_.field.width_m; }

 private:
  std::string spec_;
  sim::World world_;
  sim::SimParams params_;
  sim::Renderer renderer_;
  sim::StaticWorld truth_;
  horizon::HorizonSampler sampler_;
  bool occluders_;
};

}  // namespace

std::unique_ptr<Scene> makeSimScene(const std::string& world, bool occluders) {
  return std::make_unique<SimScene>(world, occluders);
}

}  // namespace natlm::landmarks::eval
