#pragma once
// Reader for the heading dataset format v1 (shared doc "dataset-format.md", copied to docs/).
// Never uses ground-truth columns to localise; they are parsed only for scoring.
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <opencv2/core/mat.hpp>

#include "natlm/interfaces/camera.hpp"

namespace natlm::dataset {

struct TruePose {
  double x_m = 0.0, y_m = 0.0, heading_deg = 0.0, pitch_deg = 0.0, roll_deg = 0.0;
};

/// A row of frames.csv.
struct FrameRecord {
  std::string image;  ///< exactly as written in the CSV (the scorer's join key)
  HorizonLine horizon;
  std::optional<TruePose> truth;
  std::optional<double> centre_heading_deg;
  /// The optional `occluders` column (occluder_boxes.hpp): what the framework's detectors found in
  /// the frame, not ground truth; the estimators' input like the horizon line.
  std::vector<ImageBox> occluders;
  long line = 0;  ///< line in frames.csv
};

/// A row of ring_frames.csv: a calibration frame with a known pose.
struct RingFrameRecord {
  std::string image;
  HorizonLine horizon;
  double x_m = 0.0, y_m = 0.0, heading_deg = 0.0;
  std::vector<ImageBox> occluders;  ///< the optional `occluders` column, as in frames.csv
  long line = 0;
};

/// A row of sequence.csv (one robot, one time step).
struct SequenceRow {
  double t_s = 0.0;
  int robot = 0;
  std::optional<std::string> image;  ///< with `horizon`, present only on rows with a frame
  HorizonLine horizon;
  double odom_dx_m = 0.0, odom_dy_m = 0.0, odom_dtheta_deg = 0.0;
  std::optional<double> x_m, y_m, heading_deg, centre_heading_deg;  ///< ground truth
  /// The optional `head_yaw_deg` column (kinematics, not ground truth): the camera's yaw against the
  /// body, degrees, [-180, 180]; 0 without it. heading_deg is then the body's, centre_heading_deg the
  /// camera's.
  double head_yaw_deg = 0.0;
  std::vector<ImageBox> occluders;  ///< the optional `occluders` column, as in frames.csv
  long line = 0;
};

/// A row of observations.csv: a symmetric field feature as vision reports it.
struct Observation {
  double t_s = 0.0;
  int robot = 0;
  std::string kind;  ///< goalpost, centre_circle, penalty_spot, corner, t_junction
  double range_m = 0.0, bearing_deg = 0.0, range_sigma_m = 0.0, bearing_sigma_deg = 0.0;
};

struct Dataset {
  std::string root;  ///< the dataset folder
  std::string name;
  CameraIntrinsics camera;
  double field_length_m = 9.0, field_width_m = 6.0;
  std::vector<RingFrameRecord> ring_frames;
  std::vector<FrameRecord> frames;
  std::vector<SequenceRow> sequence;
  std::vector<Observation> observations;
  /// Rows that could not be read (bad number, NaN, ...): one message each, naming file and line.
  /// Those rows are skipped; everything else is still usable.
  std::vector<std::string> row_errors;
  /// dataset.yml and the tables it names (those that exist or not), as paths under `root`.
  std::vector<std::string> files;

  /// Absolute path of an image named relative to the dataset folder.
  [[nodiscard]] std::string pathOf(const std::string& image) const;
};

/// Every file a dataset is read from: `files` and the images its rows name (for refusing an output
/// that would overwrite one of them, core/atomic_file.hpp refuseOutputOverInput).
std::vector<std::string> inputFiles(const Dataset& ds);

/// Loads `dir`/dataset.yml and the tables it names. Throws InputError for a missing or malformed
/// dataset.yml or header; bad data rows go to `row_errors`.
Dataset loadDataset(const std::string& dir);
/// loadDataset with dataset.yml's `text` given (the tables it names are read from `dir`).
Dataset parseDataset(const std::string& text, const std::string& dir);

/// Loads an image of the dataset as BGR8 and checks its size against the camera. Throws InputError
/// naming the image (and `line` of the CSV that named it) for a missing, corrupt or wrong-size file,
/// one that is not a regular file (a FIFO would block) or larger than 256 MiB; a PNG's or JPEG's
/// size is checked from its header before it is decoded.
cv::Mat loadImage(const Dataset& ds, const std::string& image, long line, const std::string& csv);

/// (width, height) from a PNG's IHDR or a JPEG's first start-of-frame segment; nullopt for another
/// format or a header too short to tell.
std::optional<std::pair<int, int>> imageSizeFromHeader(std::string_view bytes);

/// Writes `img` as PNG (the image files, plots and pictures every tool writes). Throws InputError
/// naming `path` when it cannot be written (a folder that does not exist, a full disk).
void writePng(const std::string& path, const cv::Mat& img);

}  // namespace natlm::dataset
