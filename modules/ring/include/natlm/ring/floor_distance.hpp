#pragma once
// Distances of the surroundings from the ring's own calibration frames, by ground contact: the
// camera's height and the horizon line fix the ray through every pixel, so the row where the
// floor ends below the horizon gives the distance of what stands there (a wall, a box, a barrier).
// No second robot, no triangulation (compare the landmarks module's ring distances).
//
// In each column the floor is followed up from the image's bottom edge: the carpet (the colour of
// the bottom rows), then the floor beyond the carpet (the colour found most often just above the
// carpet's edge over all frames), stepping over thin gaps (field lines). Where it ends is the
// contact; the ray through it meets the ground at the object's base. Per ring bin the median over
// the columns of all frames is kept.
//
// Known limits: an object lower than the camera (0.5 m on a Nao) stands in front of what the
// horizon shows and gives its own, nearer distance; a surrounding floor the colour of the walls
// ends the floor too late (too far); robots or people standing in the calibration views give theirs.
#include <vector>

#include "natlm/interfaces/camera.hpp"

namespace natlm::ring {

struct FloorParams {
  int bottom_rows = 8;              ///< rows at the image's bottom that give the carpet colour, pixels
  double carpet_chroma_tol = 12.0;  ///< U, V within this of the carpet colour, 0..255
  double carpet_luma_tol = 40.0;    ///< Y within this of it, 0..255
  int carpet_gap_px = 6;            ///< non-carpet runs (field lines) stepped over, pixels
  double floor_chroma_tol = 10.0;   ///< U, V within this of the surrounding floor's colour, 0..255
  double floor_luma_tol = 25.0;     ///< Y within this of it, 0..255
  int floor_gap_px = 2;             ///< non-floor runs stepped over beyond the carpet, pixels
  int floor_probe_px = 2;  ///< the surrounding floor's colour is sampled this far above the carpet's edge
  double max_distance_m = 50.0;  ///< contacts farther than this (near the horizon) are dropped, metres
  /// Contacts inside the field's lines (half length along x, half width along y, from the centre)
  /// are markings or things on the field, not the surroundings: dropped. 0 = no check. metres.
  double field_half_length_m = 0.0, field_half_width_m = 0.0;
};

/// One calibration frame: a BGR8 image, its horizon line, the heading of its optical axis and where
/// it was taken (the centre spot, normally).
struct FloorView {
  ImageView image;
  HorizonLine horizon;
  double heading_deg = 0.0;
  double x_m = 0.0, y_m = 0.0;
};

struct FloorReport {
  int columns = 0;       ///< columns that gave a contact
  int inside_field = 0;  ///< contacts dropped because they lay inside the field's lines
  int known_bins = 0;    ///< ring bins with a distance
  double floor_y = 0.0, floor_u = 0.0, floor_v = 0.0;  ///< the surrounding floor's colour found
};

/// Per ring bin (bins = 360 / resolution_deg, bin k at bearing k * resolution_deg from the centre):
/// distance of the surroundings from the field centre, metres; 0 where no column gave one.
/// Throws std::invalid_argument for non-BGR8 images, a camera without focal length or height, or a
/// degenerate horizon line.
std::vector<float> floorDistances(const std::vector<FloorView>& views, const CameraIntrinsics& camera,
                                  double resolution_deg, const FloorParams& params,
                                  FloorReport* report = nullptr);

}  // namespace natlm::ring
