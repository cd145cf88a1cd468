#include "track_dataset.hpp"

#include "natlm/mhkf/field_model.hpp"

namespace natlm::mhkf {

DatasetTrack trackInputFrom(const dataset::Dataset& ds) {
  DatasetTrack t;
  t.input.rows.reserve(ds.sequence.size());
  for (const dataset::SequenceRow& r : ds.sequence)
    t.input.rows.push_back({r.t_s, r.robot, r.odom_dx_m, r.odom_dy_m, r.odom_dtheta_deg, r.head_yaw_deg,
                            r.x_m, r.y_m, r.heading_deg, r.centre_heading_deg});
  t.input.observations.reserve(ds.observations.size());
  for (const dataset::Observation& o : ds.observations) {
    const auto kind = parseFeatureKind(o.kind);
    if (!kind) {
      ++t.unknown_feature_kinds;
      continue;
    }
    t.input.observations.push_back(
        {o.t_s, o.robot, {*kind, o.range_m, o.bearing_deg, o.range_sigma_m, o.bearing_sigma_deg}});
  }
  return t;
}

}  // namespace natlm::mhkf
