#pragma once
// Occluders standing on the field (robots, people, referees' legs) are not part of the static
// surroundings the ring recorded: their columns are masked out of the horizon band.
// Seen from inside the field, the field (green carpet) is a convex region of the image below its
// boundary; anything standing on the field in front of the surroundings cuts a notch into that region
// (its base is lower in the image than the field boundary behind it). So, for each column, the top of
// the green run that reaches the image's bottom is found, the lower convex hull of these points gives
// the field boundary, and columns whose green ends well below the hull are occluded. A view with too
// little field (indoors, looking up) masks nothing. Goal posts standing on the field are masked too:
// they are symmetric, so they never tell the halves apart.
#include <vector>

#include "natlm/interfaces/camera.hpp"
#include "natlm/interfaces/horizon_scan.hpp"

namespace natlm::horizon {

struct OccluderParams {
  bool enabled = false;
  double max_chroma = 120.0;      ///< field green: U and V both at most this (128 is grey), 0..255
  double min_luma = 20.0;         ///< field green: Y at least this, 0..255
  double chroma_tolerance = 9.0;  ///< ... and U, V within this of the frame's field colour, 0..255
  double luma_tolerance = 30.0;   ///< ... and Y within this of the frame's field colour, 0..255
  double min_depth_px = 8.0;      ///< the field never reaches nearer the horizon than this, pixels
  double max_masked_share = 0.4;  ///< a mask covering more of the view is not trusted: none is applied
  double gap_px = 12.0;           ///< non-green run (field lines) the field scan steps over, pixels
  double margin_px = 8.0;         ///< green ending this far below the boundary is an occluder, pixels
  double margin_share = 0.15;     ///< ... plus this share of the boundary's depth below the horizon
  double min_field_share = 0.3;   ///< share of columns that must show field for the mask to engage
  double column_step_px = 4.0;    ///< columns scanned for the field boundary, pixels apart
  double scan_step_px = 2.0;      ///< step of the scan down each column, pixels
  int dilate_px = 3;              ///< masked columns grow by this on each side, pixels
};

/// The line the band was sampled along: column c of the band is at image point
/// (pu + s(c) * du, pv + s(c) * dv), s(c) = s_min + c * step; (nu, nv) is the downward normal.
struct BandGeometry {
  double pu, pv, du, dv, nu, nv, s_min, step;
};

class OccluderMask {
 public:
  OccluderMask(const OccluderParams& p, int max_cols);
  /// Marks the occluded columns of `scan` invalid (every row). Returns the number of columns masked.
  /// Allocates nothing when scan.cols <= max_cols.
  int apply(const ImageView& image, const BandGeometry& g, HorizonScan& scan);
  [[nodiscard]] const OccluderParams& params() const { return p_; }

 private:
  OccluderParams p_;
  std::vector<double> x_, b_, hull_;  // scanned columns: band column, boundary depth (px below horizon)
  std::vector<int> idx_, occluded_;
  std::vector<float> fy_, fu_, fv_;  // field colour samples at the image's bottom
};

}  // namespace natlm::horizon
