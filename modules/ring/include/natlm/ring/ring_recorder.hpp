#pragma once
// Calibrating a ring on the robot (source report, 4.1): the firmware's calibration behaviour stands
// the robot on the centre spot, turns it, and hands over the band of each frame with the heading of
// its optical axis. The recorder keeps the bands, says which arcs of the circle no frame has seen yet
// (where to turn next), and finally registers the frames by their overlaps and stitches them: what
// `natlm ring build` does with the frames of a dataset (it uses this class).
#include <string>
#include <vector>

#include "natlm/interfaces/horizon_scan.hpp"
#include "natlm/ring/ring.hpp"
#include "natlm/ring/view_alignment.hpp"

namespace natlm {
class Config;
}

namespace natlm::ring {

struct RecorderParams {
  double resolution_deg = 0.25;   ///< ring bin, degrees; must divide 360 (ring.yml resolution_deg)
  AlignParams align;              ///< registration by the overlaps (ring.yml align:)
  int max_frames = 72;            ///< frames kept at most (a frame past it is refused)
  double min_valid_share = 0.25;  ///< a band with less of its samples usable (inside the image, outside
                                  ///< the detector's boxes) is refused, [0, 1]
};

/// resolution_deg and align: from ring.yml (ConfigError names a bad key); the rest at its defaults.
/// `ring_config` is the whole file: its floor section is checked too, and any key no ring loader
/// reads is refused (Config::rejectUnknownKeys).
RecorderParams loadRecorderParams(const Config& ring_config);

/// An arc of the circle that no kept frame has seen: [from_deg, from_deg + width_deg), degrees
/// counter-clockwise from +x.
struct MissingArc {
  double from_deg = 0.0;
  double width_deg = 0.0;
};

struct Coverage {
  int frames = 0;
  double covered_deg = 0.0;         ///< of 360
  std::vector<MissingArc> missing;  ///< the arcs still to record, widest first
  /// The heading whose frame centres the optical axis on the widest missing arc, degrees [0, 360);
  /// NaN when nothing is missing or no frame is kept.
  double next_heading_deg = 0.0;
};

class RingRecorder {
 public:
  explicit RingRecorder(RecorderParams params = {});

  /// Keeps a copy of `scan` (a frame's band, from horizon::HorizonSampler) taken on the centre spot
  /// with its optical axis at `heading_deg` (degrees counter-clockwise from +x). Returns an empty
  /// string when the frame is kept; otherwise why it is not (non-finite heading or values, an empty
  /// or inconsistent scan, a band other than the first frame's, too little of the band usable, the
  /// recorder full), and the recorder is unchanged.
  std::string add(const HorizonScan& scan, double heading_deg);

  [[nodiscard]] int frames() const { return static_cast<int>(headings_.size()); }
  [[nodiscard]] const RecorderParams& params() const { return p_; }

  /// What the kept frames cover at their recorded headings (before registration), at the ring's
  /// resolution: the bins the stitched ring would have to interpolate are the missing arcs. Costs a
  /// stitch of the kept frames (milliseconds): call it per kept frame, not per camera frame.
  [[nodiscard]] Coverage coverage() const;

  /// coverage().next_heading_deg: the heading to record next.
  [[nodiscard]] double nextHeadingDeg() const { return coverage().next_heading_deg; }

  /// Registers the kept frames by their overlaps (when params().align.enabled and two or more
  /// frames are kept; `alignment` then receives the corrections, else it is left empty) and
  /// stitches them into a ring.
  /// Throws std::logic_error when no frame is kept.
  [[nodiscard]] Ring build(RingBuildReport* report = nullptr, AlignReport* alignment = nullptr) const;

  /// Forgets every frame (to start a calibration again).
  void clear();

 private:
  [[nodiscard]] std::vector<CalibrationView> views() const;
  RecorderParams p_;
  std::vector<HorizonScan> scans_;
  std::vector<double> headings_;
};

}  // namespace natlm::ring
