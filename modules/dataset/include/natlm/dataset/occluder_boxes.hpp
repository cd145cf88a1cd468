#pragma once
// The optional `occluders` column of frames.csv: what the framework's detectors found in the frame
// that the ring did not record (robots, people), as image boxes "u0 v0 u1 v1" (pixels, corners
// inclusive) separated by ';' (one may end the cell), at most CameraFrame::kMaxOccluders of them;
// empty: none.
#include <string>
#include <vector>

#include "natlm/interfaces/camera.hpp"

namespace natlm::dataset {

/// Parses a cell; on failure returns false with `error` saying what is wrong (and `boxes` empty).
bool parseOccluderBoxes(const std::string& cell, std::vector<ImageBox>& boxes, std::string& error);
/// The cell for `boxes` (one decimal), as parseOccluderBoxes reads it back.
std::string formatOccluderBoxes(const std::vector<ImageBox>& boxes);
/// Copies `boxes` into the frame (CameraFrame::occluders). Precondition: at most kMaxOccluders.
void setOccluders(const std::vector<ImageBox>& boxes, CameraFrame& frame);

}  // namespace natlm::dataset
