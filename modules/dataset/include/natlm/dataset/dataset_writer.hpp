#pragma once
// Writing the heading dataset format (dataset-format.md) from camera frames as a firmware holds
// them: a robot records its calibration frames on the centre spot at the venue (and, if wanted,
// frames to localise), and `natlm ring build`, `natlm locate` and `natlm evaluate` read the folder
// afterwards. The simulator writes dataset.yml with the same function.
#include <memory>
#include <string>

#include <opencv2/core/mat.hpp>

#include "natlm/core/atomic_file.hpp"
#include "natlm/interfaces/camera.hpp"

namespace natlm::dataset {

/// dataset.yml in the layout of dataset-format.md, naming ring_frames.csv (and frames.csv when
/// `with_frames`); `extra` lines (already formatted, e.g. `sequence: "sequence.csv"`) follow the
/// table names. Throws InputError naming the file when it cannot be written, std::invalid_argument
/// for a name with a quote, backslash or line break.
void writeDatasetYml(const std::string& path, const std::string& name, const CameraIntrinsics& camera,
                     double field_length_m, double field_width_m, const std::string& extra = "",
                     bool with_frames = true);

/// The frame's image as 8-bit BGR (a copy; a YUYV frame converted). Throws std::invalid_argument for
/// an empty view, a stride shorter than a row or a YUYV width that is odd.
cv::Mat toBgr(const ImageView& image);

/// Writes camera frames into a new dataset folder: each frame's image as images/<kind>_NNNN.png and
/// a row in ring_frames.csv (calibration frames, with the heading of the optical axis) or frames.csv
/// (frames to localise; ground truth empty, the horizon and detector boxes as the frame holds them).
/// Each image is written whole (core/atomic_file.hpp) before its row, and each row is appended to its
/// table as it comes (a recording cut short keeps every frame before the cut); a write that fails
/// throws InputError naming the file.
class DatasetRecorder {
 public:
  /// Creates `dir` (and images/) and writes dataset.yml and the two tables' headers. Throws
  /// InputError naming the file when the folder already holds a dataset.yml, ring_frames.csv or
  /// frames.csv (a recording is never overwritten), or naming the folder when it cannot be written.
  DatasetRecorder(const std::string& dir, const std::string& name, const CameraIntrinsics& camera,
                  double field_length_m = 9.0, double field_width_m = 6.0);

  /// A calibration frame taken on the centre spot (x = y = 0) with its optical axis at
  /// `heading_deg` (degrees counter-clockwise from +x). Returns the image's name as the CSV holds it.
  /// Throws std::invalid_argument (a frame of another size than the camera, a non-finite heading or
  /// horizon, bad boxes) or InputError (a file that cannot be written); nothing is written then.
  std::string addRingFrame(const CameraFrame& frame, double heading_deg);
  /// A frame to localise (frames.csv), as addRingFrame.
  std::string addFrame(const CameraFrame& frame);

  [[nodiscard]] int ringFrames() const { return ring_count_; }
  [[nodiscard]] int frames() const { return frame_count_; }
  [[nodiscard]] const std::string& dir() const { return dir_; }

 private:
  std::string writeImage(const CameraFrame& frame, const char* kind, int index);
  std::string dir_;
  CameraIntrinsics camera_;
  std::unique_ptr<AppendFile> ring_csv_, frames_csv_;
  int ring_count_ = 0, frame_count_ = 0;
};

}  // namespace natlm::dataset
