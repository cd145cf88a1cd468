#include "natlm/dataset/dataset.hpp"

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <vector>

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include "natlm/core/angles.hpp"
#include "natlm/core/atomic_file.hpp"
#include "natlm/core/error.hpp"
#include "natlm/core/input_file.hpp"
#include "natlm/core/yaml_tree.hpp"
#include "natlm/dataset/csv.hpp"
#include "natlm/dataset/occluder_boxes.hpp"
#include "natlm/interfaces/camera.hpp"

namespace natlm::dataset {
namespace fs = std::filesystem;

std::string Dataset::pathOf(const std::string& image) const { return (fs::path(root) / image).string(); }

std::optional<std::pair<int, int>> imageSizeFromHeader(std::string_view b) {
  auto u8 = [&](std::size_t i) { return static_cast<unsigned>(static_cast<unsigned char>(b[i])); };
  auto be16 = [&](std::size_t i) { return static_cast<int>(u8(i) << 8 | u8(i + 1)); };
  auto be32 = [&](std::size_t i) { return static_cast<long long>(be16(i)) << 16 | be16(i + 2); };
  if (b.size() >= 24 && b.substr(0, 8) == "\x89PNG\r\n\x1a\n" && b.substr(12, 4) == "IHDR") {
    const long long w = be32(16), h = be32(20);
    if (w > 1 << 20 || h > 1 << 20)
      return std::pair<int, int>{1 << 20, 1 << 20};  // (absurd: never the camera)
    return std::pair<int, int>{static_cast<int>(w), static_cast<int>(h)};
  }
  if (b.size() >= 4 && u8(0) == 0xFF && u8(1) == 0xD8) {  // JPEG: the first start-of-frame segment
    std::size_t i = 2;
    while (i + 9 < b.size()) {
      if (u8(i) != 0xFF) return std::nullopt;
      const unsigned marker = u8(i + 1);
      if (marker == 0xFF) {  // fill byte
        ++i;
        continue;
      }
      if (marker == 0xD8 || marker == 0x01 || (marker >= 0xD0 && marker <= 0xD7)) {  // no length
        i += 2;
        continue;
      }
      const bool sof = marker >= 0xC0 && marker <= 0xCF && marker != 0xC4 && marker != 0xC8 && marker != 0xCC;
      if (sof) return std::pair<int, int>{be16(i + 7), be16(i + 5)};
      i += 2 + static_cast<std::size_t>(be16(i + 2));
    }
  }
  return std::nullopt;
}

std::vector<std::string> inputFiles(const Dataset& ds) {
  std::vector<std::string> out = ds.files;
  for (const auto& r : ds.ring_frames) out.push_back(ds.pathOf(r.image));
  for (const auto& r : ds.frames) out.push_back(ds.pathOf(r.image));
  for (const auto& r : ds.sequence)
    if (r.image) out.push_back(ds.pathOf(*r.image));
  return out;
}

namespace {

double requireReal(const YamlNode& parent, const char* key, const std::string& file, const std::string& ctx) {
  const YamlNode* n = parent.find(key);
  const auto v = n != nullptr ? n->number() : std::nullopt;
  if (!v) throw InputError(file, n != nullptr ? n->line : parent.line, ctx + key, "missing or not a number");
  return *v;
}

/// A number of `key` in [lo, hi]; InputError naming the key otherwise (NaN included).
double realIn(const YamlNode& parent, const char* key, const std::string& file, const std::string& ctx,
              double lo, double hi, const std::string& why) {
  const double v = requireReal(parent, key, file, ctx);
  if (!(v >= lo && v <= hi))
    throw InputError(file, parent.find(key)->line, ctx + key, std::to_string(v) + " is implausible: " + why);
  return v;
}

/// A whole number of `key` in [lo, hi], checked before any conversion to int.
int intIn(const YamlNode& parent, const char* key, const std::string& file, const std::string& ctx, int lo,
          int hi) {
  const double v =
      realIn(parent, key, file, ctx, lo, hi,
             "must be a whole number in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
  if (v != std::floor(v))
    throw InputError(file, parent.find(key)->line, ctx + key, std::to_string(v) + " is not a whole number");
  return static_cast<int>(v);
}

/// A section of dataset.yml that must be a map when present; nullptr when absent.
const YamlNode* sectionOf(const YamlNode& root, const char* key, const std::string& file) {
  const YamlNode* n = root.find(key);
  if (n == nullptr || n->kind == YamlNode::Kind::Null) return nullptr;
  if (!n->isMap()) throw InputError(file, n->line, key, "must be a section (a map of keys)");
  return n;
}

/// A robot number of a CSV row: a whole number in [0, 255], checked before the conversion to int.
int robotOf(const CsvTable& t, std::size_t r, const std::string& path) {
  const double v = t.number(r, "robot");
  if (!(v >= 0.0 && v <= 255.0) || v != std::floor(v))
    throw InputError(path, t.lineOf(r), "robot",
                     "'" + t.text(r, "robot") + "' is not a robot number (0..255)");
  return static_cast<int>(v);
}

HorizonLine readHorizon(const CsvTable& t, std::size_t r) {
  return {t.number(r, "u0"), t.number(r, "v0"), t.number(r, "u1"), t.number(r, "v1")};
}

// The optional occluders column (occluder_boxes.hpp); throws InputError naming the cell.
void readOccluders(const CsvTable& t, std::size_t r, const std::string& path, std::vector<ImageBox>& out) {
  if (!t.hasColumn("occluders")) return;
  if (std::string why; !parseOccluderBoxes(t.text(r, "occluders"), out, why))
    throw InputError(path, t.lineOf(r), "occluders", why);
}

void readRingFrames(Dataset& ds, const std::string& path) {
  const CsvTable t = CsvTable::read(path);
  ds.row_errors.insert(ds.row_errors.end(), t.skipped().begin(), t.skipped().end());
  t.requireColumns({"image", "u0", "v0", "u1", "v1", "x", "y", "heading_deg"});
  for (std::size_t r = 0; r < t.rows(); ++r) {
    try {
      RingFrameRecord rec;
      rec.image = t.text(r, "image");
      if (rec.image.empty()) throw InputError(path, t.lineOf(r), "image", "empty image path");
      rec.horizon = readHorizon(t, r);
      rec.x_m = t.number(r, "x");
      rec.y_m = t.number(r, "y");
      rec.heading_deg = t.number(r, "heading_deg");
      rec.line = t.lineOf(r);
      readOccluders(t, r, path, rec.occluders);
      ds.ring_frames.push_back(rec);
    } catch (const InputError& e) {
      ds.row_errors.emplace_back(e.what());
    }
  }
}

void readFrames(Dataset& ds, const std::string& path) {
  const CsvTable t = CsvTable::read(path);
  ds.row_errors.insert(ds.row_errors.end(), t.skipped().begin(), t.skipped().end());
  t.requireColumns({"image", "u0", "v0", "u1", "v1"});
  for (std::size_t r = 0; r < t.rows(); ++r) {
    try {
      FrameRecord rec;
      rec.image = t.text(r, "image");
      if (rec.image.empty()) throw InputError(path, t.lineOf(r), "image", "empty image path");
      rec.horizon = readHorizon(t, r);
      rec.line = t.lineOf(r);
      const auto x = t.optionalNumber(r, "x"), y = t.optionalNumber(r, "y");
      const auto h = t.optionalNumber(r, "heading_deg");
      if (x && y && h) {
        rec.truth = TruePose{*x, *y, *h, t.optionalNumber(r, "pitch_deg").value_or(0.0),
                             t.optionalNumber(r, "roll_deg").value_or(0.0)};
      }
      rec.centre_heading_deg = t.optionalNumber(r, "centre_heading_deg");
      readOccluders(t, r, path, rec.occluders);
      ds.frames.push_back(rec);
    } catch (const InputError& e) {
      ds.row_errors.emplace_back(e.what());
    }
  }
}

void readSequence(Dataset& ds, const std::string& path) {
  const CsvTable t = CsvTable::read(path);
  ds.row_errors.insert(ds.row_errors.end(), t.skipped().begin(), t.skipped().end());
  t.requireColumns({"t_s", "robot", "odom_dx_m", "odom_dy_m", "odom_dtheta_deg"});
  for (std::size_t r = 0; r < t.rows(); ++r) {
    try {
      SequenceRow row;
      row.t_s = t.number(r, "t_s");
      row.robot = robotOf(t, r, path);
      if (t.hasColumn("image") && !t.text(r, "image").empty()) {
        row.image = t.text(r, "image");
        row.horizon = readHorizon(t, r);
      }
      row.odom_dx_m = t.number(r, "odom_dx_m");
      row.odom_dy_m = t.number(r, "odom_dy_m");
      row.odom_dtheta_deg = t.number(r, "odom_dtheta_deg");
      row.x_m = t.optionalNumber(r, "x");
      row.y_m = t.optionalNumber(r, "y");
      row.heading_deg = t.optionalNumber(r, "heading_deg");
      row.centre_heading_deg = t.optionalNumber(r, "centre_heading_deg");
      if (const auto yaw = t.optionalNumber(r, "head_yaw_deg")) {
        if (!validHeadYaw(*yaw))
          throw InputError(path, t.lineOf(r), "head_yaw_deg", "outside -180..180: " + std::to_string(*yaw));
        row.head_yaw_deg = *yaw;
      }
      readOccluders(t, r, path, row.occluders);
      row.line = t.lineOf(r);
      ds.sequence.push_back(row);
    } catch (const InputError& e) {
      ds.row_errors.emplace_back(e.what());
    }
  }
}

void readObservations(Dataset& ds, const std::string& path) {
  const CsvTable t = CsvTable::read(path);
  ds.row_errors.insert(ds.row_errors.end(), t.skipped().begin(), t.skipped().end());
  t.requireColumns({"t_s", "robot", "kind", "range_m", "bearing_deg", "range_sigma_m", "bearing_sigma_deg"});
  for (std::size_t r = 0; r < t.rows(); ++r) {
    try {
      Observation o;
      o.t_s = t.number(r, "t_s");
      o.robot = robotOf(t, r, path);
      o.kind = t.text(r, "kind");
      o.range_m = t.number(r, "range_m");
      o.bearing_deg = t.number(r, "bearing_deg");
      o.range_sigma_m = t.number(r, "range_sigma_m");
      o.bearing_sigma_deg = t.number(r, "bearing_sigma_deg");
      ds.observations.push_back(o);
    } catch (const InputError& e) {
      ds.row_errors.emplace_back(e.what());
    }
  }
}

}  // namespace

namespace {
void readHeader(const YamlNode& f, const std::string& yml, const std::string& dir, Dataset& ds);
}  // namespace

Dataset loadDataset(const std::string& dir) {
  Dataset ds;
  ds.root = dir;
  const std::string yml = (fs::path(dir) / "dataset.yml").string();
  if (!fs::exists(yml)) throw InputError(yml, 0, "", "dataset.yml not found (is this a dataset folder?)");
  return parseDataset(readRegularFile(yml, "dataset.yml", std::size_t{1} << 20), dir);
}

Dataset parseDataset(const std::string& text, const std::string& dir) {
  Dataset ds;
  ds.root = dir;
  const std::string yml = (fs::path(dir) / "dataset.yml").string();
  const YamlNode root = parseYamlTree(text, yml);
  if (!root.isMap()) throw InputError(yml, 0, "", "malformed YAML: the top level must be a map of keys");
  readHeader(root, yml, dir, ds);
  return ds;
}

namespace {
void readHeader(const YamlNode& f, const std::string& yml, const std::string& dir, Dataset& ds) {
  const YamlNode* name = f.find("name");
  if (name != nullptr && !name->isScalar()) throw InputError(yml, name->line, "name", "must be a text");
  ds.name = name == nullptr ? fs::path(dir).filename().string() : name->scalar;
  const YamlNode* cam_node = sectionOf(f, "camera", yml);
  if (cam_node == nullptr) throw InputError(yml, 0, "camera", "missing camera section");
  const YamlNode& cam = *cam_node;
  // Plausible ranges, each failure naming its key: a focal length of 1e-300 or a width of 1e20 is a
  // corrupt file, not a camera (and never reaches a conversion to int).
  CameraIntrinsics& c = ds.camera;
  c.width = intIn(cam, "width", yml, "camera.", 2, 8192);
  c.height = intIn(cam, "height", yml, "camera.", 2, 8192);
  // fx: a horizontal field of view of 5..170 degrees; fy within a factor 2 of fx.
  const double fx_lo = c.width / (2.0 * std::tan(85.0 * kRadPerDeg)),
               fx_hi = c.width / (2.0 * std::tan(2.5 * kRadPerDeg));
  c.fx = realIn(cam, "fx", yml, "camera.", fx_lo, fx_hi,
                "a horizontal field of view of 5..170 degrees needs fx in [" + std::to_string(fx_lo) + ", " +
                    std::to_string(fx_hi) + "] pixels for a width of " + std::to_string(c.width));
  c.fy = cam.find("fy") == nullptr
             ? c.fx
             : realIn(cam, "fy", yml, "camera.", 0.5 * c.fx, 2.0 * c.fx, "must be within a factor 2 of fx");
  c.cx = realIn(cam, "cx", yml, "camera.", 0.0, c.width, "the principal point must lie in the image");
  c.cy = realIn(cam, "cy", yml, "camera.", 0.0, c.height, "the principal point must lie in the image");
  c.height_m = cam.find("height_m") == nullptr
                   ? 0.5
                   : realIn(cam, "height_m", yml, "camera.", 1e-3, 10.0, "metres, (0, 10]");
  if (const YamlNode* field = sectionOf(f, "field", yml)) {
    ds.field_length_m = realIn(*field, "length_m", yml, "field.", 0.5, 100.0, "metres, [0.5, 100]");
    ds.field_width_m = realIn(*field, "width_m", yml, "field.", 0.5, 100.0, "metres, [0.5, 100]");
  }
  auto table = [&](const char* key) -> std::string {
    const YamlNode* n = f.find(key);
    if (n == nullptr || n->kind == YamlNode::Kind::Null) return {};
    if (!n->isScalar() || n->scalar.empty()) throw InputError(yml, n->line, key, "must be a file name");
    return (fs::path(dir) / n->scalar).string();
  };
  ds.files.push_back(yml);
  for (const char* key : {"ring_frames", "frames", "sequence", "observations"})
    if (auto p = table(key); !p.empty()) ds.files.push_back(p);
  if (auto p = table("ring_frames"); !p.empty()) readRingFrames(ds, p);
  if (auto p = table("frames"); !p.empty()) readFrames(ds, p);
  if (auto p = table("sequence"); !p.empty()) readSequence(ds, p);
  if (auto p = table("observations"); !p.empty()) readObservations(ds, p);
}
}  // namespace

cv::Mat loadImage(const Dataset& ds, const std::string& image, long line, const std::string& csv) {
  const std::string path = ds.pathOf(image);
  const std::string where = csv.empty() ? path : csv;
  if (!fs::exists(path)) throw InputError(where, line, "image", "image file not found: " + path);
  // A regular file of at most 256 MiB, whose header (PNG, JPEG) gives the camera's size: checked
  // before OpenCV allocates what the header claims.
  std::string bytes;
  try {
    bytes = readRegularFile(path, "image", std::size_t{256} << 20);
  } catch (const InputError& e) {
    throw InputError(where, line, "image", e.what());
  }
  if (const auto size = imageSizeFromHeader(bytes);
      size && (size->first != ds.camera.width || size->second != ds.camera.height))
    throw InputError(where, line, "image",
                     path + " is " + std::to_string(size->first) + "x" + std::to_string(size->second) +
                         ", camera is " + std::to_string(ds.camera.width) + "x" +
                         std::to_string(ds.camera.height) + " (from the file's header, before decoding)");
  cv::Mat m;
  try {
    m = cv::imdecode(cv::Mat(1, static_cast<int>(bytes.size()), CV_8U, bytes.data()), cv::IMREAD_COLOR);
  } catch (const cv::Exception& e) {
    throw InputError(where, line, "image", "cannot decode " + path + ": " + e.what());
  }
  if (m.empty()) throw InputError(where, line, "image", "corrupt or unreadable image: " + path);
  if (m.cols != ds.camera.width || m.rows != ds.camera.height) {
    throw InputError(where, line, "image",
                     path + " is " + std::to_string(m.cols) + "x" + std::to_string(m.rows) + ", camera is " +
                         std::to_string(ds.camera.width) + "x" + std::to_string(ds.camera.height));
  }
  return m;
}

void writePng(const std::string& path, const cv::Mat& img) {
  // Encoded in memory, then written whole (core/atomic_file.hpp). (OpenCV's default PNG settings: a
  // stronger deflate level gains nothing on noisy frames.)
  std::vector<std::uint8_t> png;
  bool ok = false;
  try {
    ok = cv::imencode(".png", img, png);
  } catch (const cv::Exception& e) {
    throw WriteError(path, std::string("cannot encode PNG: ") + e.what());
  }
  if (!ok) throw WriteError(path, "cannot encode PNG");
  writeFileAtomic(path, png);
}

}  // namespace natlm::dataset
