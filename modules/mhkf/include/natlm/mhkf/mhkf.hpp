#pragma once
// Mhkf: a multi-hypothesis extended Kalman filter over (x, y, heading), the plain core (no pub/sub).
// A bounded set of weighted Gaussians; odometry prediction; field features with ambiguous identity;
// heading likelihoods over the centre-heading, which break the field's point symmetry; merging,
// pruning and re-seeding. Ideas from rUNSWift's multi-modal CMKF and B-Human's SelfLocator (Gaussian
// sum, per-hypothesis association, validity-driven resets); docs/mhkf.md gives the equations.
//
// Numerical trouble is a Status, never a crash or an exception. Nothing allocates after construction.
#include <array>
#include <cstdint>
#include <span>

#include <Eigen/Core>

#include "natlm/interfaces/heading_likelihood.hpp"
#include "natlm/mhkf/field_model.hpp"
#include "natlm/mhkf/params.hpp"

namespace natlm::mhkf {

/// Odometry since the previous call, robot frame (x forward, y left): the representation
/// (interfaces/motion_and_features.hpp); predict() takes the stamp separately.
using natlm::Odometry;

/// Where a hypothesis came from: what made the filter consider that pose (reports, tests).
enum class Origin : std::uint8_t {
  kStart,           ///< reset(), setHypotheses(), or the spread of resetUnknown()
  kSeed,            ///< seeded from the first features (start-up)
  kPickup,          ///< seeded after the pick-up signal (kidnapped())
  kFeatureSpawn,    ///< the alternative association of an ambiguous feature
  kTwinHeading,     ///< the mirrored twin, by the heading's sequential test against the output
  kReseedHeading,   ///< a challenger seeded after the heading's test found the output contradicted
  kReseedFeatures,  ///< a challenger seeded after the features' test found the output contradicted
  kPoseCandidate,   ///< a candidate pose of a relocalisation (updatePoseCandidates)
};
[[nodiscard]] const char* originName(Origin o);

/// One Gaussian: mean (x_m, y_m, theta_rad) and covariance (m^2, m*rad, rad^2).
struct Hypothesis {
  double weight = 0.0;
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  Eigen::Matrix3d cov = Eigen::Matrix3d::Identity();
  std::uint32_t id = 0;  ///< stable while the hypothesis lives (merges keep the heavier one's)
  /// A challenger from an automatic re-seed or a relocalisation: it competes in every update but is
  /// not the output (best()) until verified against several cycles of features and heading.
  bool tentative = false;
  Origin origin = Origin::kStart;
  double origin_nats = 0.0;  ///< the accumulated log-likelihood ratio that made it, nats (tests' triggers)
  std::int64_t born_us = 0;  ///< filter time the hypothesis was made
  double rel_feature_ll =
      0.0;  ///< challenger: sum over features since birth of log l(this) - log l(incumbent), nats
  int feature_updates = 0;       ///< challenger: features scored since birth
  int feature_fits = 0;          ///< ... of which fitted it (inside the gate)
  double contra_llr = 0.0;  ///< challenger: the feature test against it, as against the output (CUSUM), nats
  double frame_llr = 0.0;   ///< (this frame's part of it, summed over its features)
  double heading_ll = 0.0;       ///< challenger: heading evidence since birth, sum of log multiplier, nats
  double rel_heading_ll =
      0.0;  ///< ... of which more than the incumbent's: sum of log m(this) - log m(incumbent)
  [[nodiscard]] double headingDeg() const;
};

/// A weighted candidate pose from recognising the surroundings (the landmarks module's
/// relocalisation, report appendix 8.1.1 step 9). Unlike field features it is not symmetric: it
/// says which half the robot is on. theta in degrees; sigmas are 1-sigma errors of the candidate.
struct PoseCandidate {
  double weight = 0.0;  ///< relative, >= 0 (normalised over the call)
  double x_m = 0.0, y_m = 0.0, theta_deg = 0.0;
  double sigma_xy_m = 0.3, sigma_theta_deg = 5.0;
};

/// Bit flags; several may be set by one call.
enum StatusFlag : std::uint32_t {
  kStatusOk = 0,
  kRejectedInput = 1u << 0,       ///< NaN/inf or implausible input: ignored
  kStaleHeading = 1u << 1,        ///< heading likelihood too old: ignored
  kRepairedCovariance = 1u << 2,  ///< a covariance was not positive definite and was repaired
  kDroppedHypothesis = 1u << 3,   ///< a hypothesis became non-finite and was dropped
  kReseeded = 1u << 4,            ///< hypotheses were re-seeded (kidnap or disagreement)
  kAllOutliers = 1u << 5,         ///< no observation fitted any hypothesis
  kHeadingDisagrees = 1u << 6,    ///< a confident heading likelihood fitted no hypothesis
  kSpawned = 1u << 7,             ///< an alternative association spawned a hypothesis
  kChallenged = 1u << 8,          ///< challengers (re-seed candidates) or the mirrored twin were added
  kConfirmed = 1u << 9,           ///< a challenger passed verification and may be the output now
};

struct Status {
  std::uint32_t flags = kStatusOk;
  [[nodiscard]] bool ok() const {
    return (flags & (kRejectedInput | kStaleHeading | kDroppedHypothesis)) == 0;
  }
  [[nodiscard]] bool has(StatusFlag f) const { return (flags & f) != 0; }
};

/// Counters since construction (diagnostics, tests).
struct Diagnostics {
  std::uint64_t rejected_inputs = 0, stale_headings = 0, repaired_covariances = 0, dropped_hypotheses = 0;
  std::uint64_t reseeds = 0, spawns = 0, merges = 0, heading_ekf_updates = 0;
  std::uint64_t twin_challenges = 0;  ///< mirrored twins the heading's sequential test brought in
  std::uint64_t heading_reseeds = 0, feature_reseeds = 0;  ///< re-seeds by the sequential tests
  std::uint64_t confirmed_challengers = 0, rejected_challengers = 0;
  std::uint64_t pose_updates = 0, pose_seeds = 0, pose_challengers = 0;
};

class Mhkf {
 public:
  static constexpr int kCapacity = 32;           ///< working set (spawns) before pruning to max_hypotheses
  static constexpr int kMaxPoseCandidates = 16;  ///< per updatePoseCandidates call

  explicit Mhkf(const MhkfParams& params);

  /// A known pose (kick-off, tests). theta in radians.
  void reset(const Eigen::Vector3d& mean, const Eigen::Matrix3d& cov);
  /// Pose unknown: a spread of broad hypotheses, replaced from the next features (+ heading).
  void resetUnknown();
  /// Replaces the set (restoring a saved state, tests); at most kCapacity, then conditioned (repaired,
  /// merged, pruned). Returns the conditioning status.
  Status setHypotheses(std::span<const Hypothesis> hyps);
  /// Picked up and put down (the framework's fall/pickup signal): re-seed from the next observations.
  void kidnapped();

  /// Time advances to stamp_us and odometry moves every hypothesis.
  Status predict(const Odometry& odom, std::int64_t stamp_us);
  /// Time advances without odometry (missing): covariance grows by the missing-odometry noise.
  Status predictNoOdometry(std::int64_t stamp_us);
  /// Field features observed at the current time (after predict).
  Status updateFeatures(std::span<const FieldFeature> features);
  /// A heading likelihood over the centre-heading of the camera, whose optical axis points at the
  /// body's theta plus h.camera_yaw_deg (the head's yaw); ignored when older than heading_max_age_s.
  Status updateHeading(const HeadingLikelihood& h);
  /// Candidate poses from a relocalisation (mhkf_pose.cpp): while seeding (after a kidnap) they
  /// become the hypotheses; otherwise a Gaussian-mixture measurement (each hypothesis is weighed by
  /// the mixture and updated with its best candidate in the gate), and a heavy candidate that no
  /// hypothesis explains becomes a challenger, verified like the others. All or nothing: a call
  /// with a non-finite or implausible candidate is rejected.
  Status updatePoseCandidates(std::span<const PoseCandidate> candidates);

  [[nodiscard]] std::span<const Hypothesis> hypotheses() const {
    return {hyps_.data(), static_cast<std::size_t>(n_)};
  }
  [[nodiscard]] int size() const { return n_; }
  /// The output: the heaviest verified hypothesis (a challenger only once verified, or when no
  /// verified one is left). There is always at least one.
  [[nodiscard]] const Hypothesis& best() const;
  [[nodiscard]] const Diagnostics& diagnostics() const { return diag_; }
  [[nodiscard]] const MhkfParams& params() const { return params_; }
  [[nodiscard]] std::int64_t now_us() const { return now_us_; }
  /// True while waiting for observations to seed from (after reset/kidnap).
  [[nodiscard]] bool seeding() const { return needs_seed_; }

  /// The sequential tests' accumulated log-likelihood ratios against the output, nats (>= 0):
  /// heading for the mirrored twin, heading for "elsewhere", features for "elsewhere".
  [[nodiscard]] double twinEvidence() const { return twin_llr_; }
  [[nodiscard]] double headingContradiction() const { return heading_off_llr_; }
  [[nodiscard]] double featureContradiction() const { return feature_off_llr_; }

  /// Predicted centre-heading (deg) of a camera turned by camera_yaw_deg against the body of pose s
  /// (x_m, y_m, theta_rad), and its Jacobian w.r.t. s, deg per unit.
  [[nodiscard]] double centreHeadingDeg(const Eigen::Vector3d& s, double camera_yaw_deg = 0.0) const;
  [[nodiscard]] Eigen::RowVector3d centreHeadingJacobian(const Eigen::Vector3d& s,
                                                         double camera_yaw_deg = 0.0) const;

  static constexpr int kRecentFeatures = 16;  ///< features remembered for seeding (feature_memory_s)

 private:
  // predict / manage (mhkf.cpp)
  void addProcessNoise(Hypothesis& h, double dt_s, double xy_sigma, double theta_sigma_rad);
  bool advanceTime(std::int64_t stamp_us, double& dt_s);
  Status condition();  // repair/drop, merge, prune, normalise
  bool repair(Hypothesis& h);
  void mergeClose();
  void pruneAndCap();
  void normalise();
  void clearTests();
  // sequential tests, the mirrored twin, recent features (mhkf_symmetry.cpp)
  [[nodiscard]] double evidenceWeight(std::int64_t& last_us) const;
  [[nodiscard]] int twinIndex(int of) const;
  void testHeading(int inc, double m_inc, double m_twin, double k, Status& st);
  void testFeatures(double batch_llr);
  void addTwin(int inc, int existing, double llr, Status& st);
  void requestReseed(Origin why, double nats, Status& st);
  void weighContradiction(Origin channel, double llr, double threshold);
  bool seedFromRecent(Status& st);
  void rememberFeatures(std::span<const FieldFeature> features);
  int recentFeatures(std::int64_t since_us, std::array<FieldFeature, kRecentFeatures>& out) const;
  // challengers: incumbent protection, verification (mhkf_verify.cpp)
  [[nodiscard]] int incumbentIndex() const;
  [[nodiscard]] bool haveChallengers() const;
  void protectIncumbent();
  void verifyChallengers(Status& st);
  void scoreChallengers(const std::array<double, kCapacity>& ll);
  void testChallengers(double max_frame_llr);
  // features (mhkf_features.cpp)
  int updateOne(int i, const FieldFeature& f, Status& st, std::array<double, kCapacity>& ll);
  // seeding (mhkf_seed.cpp)
  bool seedFrom(std::span<const FieldFeature> features, bool challenge);
  double seedScore(const Eigen::Vector3d& s, std::span<const FieldFeature> features) const;

  MhkfParams params_;
  std::array<Hypothesis, kCapacity> hyps_{};
  int n_ = 0;
  std::uint32_t next_id_ = 1;
  std::int64_t now_us_ = 0;
  bool have_time_ = false;
  bool needs_seed_ = true;
  bool keep_on_seed_ = false;  // an automatic re-seed keeps the hypotheses and adds challengers
  Origin seed_origin_ = Origin::kSeed;  // what the next seed's hypotheses are called
  double seed_nats_ = 0.0;
  std::int64_t seed_since_us_ = 0;  // recent features from this time on may seed
  // The sequential tests (CUSUM): accumulated log-likelihood ratios against the output, nats.
  double twin_llr_ = 0.0, heading_off_llr_ = 0.0, feature_off_llr_ = 0.0;
  std::int64_t heading_off_since_us_ = 0, feature_off_since_us_ = 0;  // their change points
  std::int64_t last_heading_us_ = -1, last_feature_us_ = -1;          // for the evidence weight
  std::uint32_t tested_id_ = 0;                                       // the output the tests refer to
  // The contradiction that made the current challengers (kReseedHeading, kReseedFeatures; kStart:
  // none) and its evidence since (a plain sum: at -threshold it is withdrawn with its challengers).
  Origin contradiction_ = Origin::kStart;
  double contradiction_llr_ = 0.0;
  // The share of features the output does not explain, estimated while nothing contradicts it (at
  // least features.outlier_prob): a cluttered detector's non-fits are weaker evidence.
  double outlier_share_ = 0.0;
  // Recent features with the odometry pose they were seen from (a ring, newest at recent_head_ - 1).
  struct RecentFeature {
    FieldFeature f;
    std::int64_t t_us = 0;
    Eigen::Vector3d odom = Eigen::Vector3d::Zero();
  };
  std::array<RecentFeature, kRecentFeatures> recent_{};
  int n_recent_ = 0, recent_head_ = 0;
  Eigen::Vector3d odom_pose_ = Eigen::Vector3d::Zero();  // integrated odometry (x_m, y_m, theta_rad)
  // Last fresh heading likelihood's modes, for seeding.
  std::array<HeadingMode, HeadingLikelihood::kMaxModes> seed_modes_{};
  int n_seed_modes_ = 0;
  std::int64_t seed_modes_stamp_us_ = 0;
  double seed_camera_yaw_deg_ = 0.0;  // the camera's yaw when those modes were seen
  Diagnostics diag_;
};

}  // namespace natlm::mhkf
