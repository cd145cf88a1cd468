#pragma once
// landmarks: the firmware module of the report's cooperative method (appendix 8.1.1). Each camera
// frame's horizon band becomes colour bands (edges where |dY|+|dU|+|dV| >= 30, noise dropped); on
// tick the latest frame's bands go out with the pose they were seen from (the filter's best
// hypothesis, the optical axis at its heading plus the frame's head yaw) while the filter is sure
// of that pose, for teammates' and a survey's triangulation. With a landmark map (a survey's,
// landmark_map_io.hpp) it also relocalises, at most every relocalise_every_s: the bands' edges
// against the map, from the optical-axis headings of the filter's best hypotheses and their mirrored
// twins, verified against every observation (relocalisation.hpp); a dominant pose goes out as a
// candidate for the filter, converted back to the body's heading with the frame's head yaw.
// Band extraction allocates nothing per frame; a relocalisation allocates (hence the rate limit).
#include <cstdint>
#include <vector>

#include "natlm/horizon/horizon_sampler.hpp"
#include "natlm/interfaces/module.hpp"
#include "natlm/landmarks/bands.hpp"
#include "natlm/landmarks/params.hpp"
#include "natlm/landmarks/relocalisation.hpp"

namespace natlm::landmarks {

inline constexpr PortInfo kLandmarksInputs[] = {
    port<CameraFrame>("natlm/camera", 30.0,
                      "camera frame with the kinematic horizon and the head's yaw (in-process)"),
    port<PoseHypotheses>("natlm/pose", 30.0, "the filter's hypotheses: where the bands were seen from")};
inline constexpr PortInfo kLandmarksOutputs[] = {
    port<ColourBands>("natlm/bands", 30.0,
                      "the colour bands of the latest frame with the pose they were seen from"),
    port<PoseHypotheses>("natlm/pose_candidates", 0.0,
                         "relocalisation candidates (body heading), when dominant")};
inline constexpr ParameterInfo kLandmarksParameters[] = {
    {"landmarks_config", "path", 0, 0, "bands, matching, relocalisation parameters (config/landmarks.yml)"},
    {"horizon_config", "path", 0, 0, "horizon sampler parameters (config/horizon.yml)"},
    {"map", "path", 0, 0, "optional: a landmark map to relocalise against (\"\": bands only)"},
    {"max_pose_sigma_m", "m", 0.01, 10,
     "bands go out only while the best hypothesis is this sure of its position"},
    {"max_heading_sigma_deg", "deg", 0.1, 180, "... and of its heading"},
    {"relocalise_every_s", "s", 0.1, 3600, "at most one relocalisation per this many seconds"},
    {"candidate_sigma_m", "m", 0.01, 5, "position 1-sigma given to a candidate"},
    {"candidate_sigma_deg", "deg", 0.1, 90, "heading 1-sigma given to a candidate"}};
inline constexpr ModuleInfo kLandmarksModule{
    "landmarks",
    "0.2.0",
    "colour bands of the horizon and relocalisation against a landmark map",
    "runtime/landmarks.yml",
    kLandmarksInputs,
    kLandmarksOutputs,
    kLandmarksParameters};

class LandmarksModule final : public Module {
 public:
  LandmarksModule(const Config& config, const RobotIdentity& robot);
  [[nodiscard]] const ModuleInfo& info() const override { return kLandmarksModule; }
  void connect(Bus& bus) override;
  void tick(Bus& bus, std::int64_t now_us) override;
  /// Relocalisations run and candidates published so far.
  [[nodiscard]] std::uint64_t relocalisations() const { return relocalisations_; }
  [[nodiscard]] std::uint64_t candidatesPublished() const { return candidates_; }

 private:
  void relocalise(Bus& bus, std::int64_t now_us);

  RobotIdentity robot_;
  LandmarksParams params_;
  horizon::HorizonSampler sampler_;
  BandExtractor extractor_;
  std::vector<Landmark> map_;
  double max_pose_sigma_m_, max_heading_sigma_deg_, candidate_sigma_m_, candidate_sigma_deg_;
  std::int64_t relocalise_every_us_;
  HorizonScan scan_;
  std::vector<ColourBand> bands_;
  std::vector<Observation> observations_;
  PoseHypotheses pose_{};
  bool have_pose_ = false, fresh_ = false;
  std::int64_t frame_us_ = 0, last_reloc_us_ = 0;
  float head_yaw_deg_ = 0.0f;
  std::uint64_t relocalisations_ = 0, candidates_ = 0;
};

}  // namespace natlm::landmarks
