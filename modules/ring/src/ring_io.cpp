// Ring files: OpenCV FileStorage (YAML, or JSON / gzip by extension), versioned and validated on load.
#include <cmath>
#include <filesystem>
#include <optional>

#include <opencv2/core.hpp>

#include "natlm/core/atomic_file.hpp"
#include "natlm/core/error.hpp"
#include "natlm/ring/ring.hpp"

namespace natlm::ring {
namespace {

constexpr int kFormatVersion = 1;

cv::Mat asMat(const std::vector<float>& v, int rows, int cols) {
  return cv::Mat(rows, cols, CV_32F, const_cast<float*>(v.data())).clone();
}

std::vector<float> readMat(const cv::FileNode& n, const std::string& path, const char* key, int rows,
                           int cols) {
  cv::Mat m;
  try {
    n[key] >> m;
  } catch (const cv::Exception& e) {
    throw InputError(path, 0, key, std::string("unreadable matrix: ") + e.what());
  }
  if (m.empty()) throw InputError(path, 0, key, "missing");
  if (m.rows != rows || m.cols != cols || m.type() != CV_32F)
    throw InputError(path, 0, key,
                     "has size " + std::to_string(m.rows) + "x" + std::to_string(m.cols) + ", expected " +
                         std::to_string(rows) + "x" + std::to_string(cols) + " floats");
  return {m.begin<float>(), m.end<float>()};  // (values: findRingProblem, once the ring is read)
}

}  // namespace

void saveRing(const Ring& ring, const std::string& path) {
  // A ring put together by a firmware's own code may be inconsistent: say what, before anything is
  // written (and never read past a short array).
  if (const auto problem = findRingProblem(ring))
    throw InputError(path, 0, problem->field, "cannot save: " + problem->message);
  // No stability measured (a ring made elsewhere): every bin counts as stable.
  const std::vector<float> stable(ring.stability.empty() ? static_cast<std::size_t>(ring.bins) : 0, 1.0f);
  const std::vector<float>& stability = ring.stability.empty() ? stable : ring.stability;
  // The file is made whole in memory (or, gzip'ed, in the temporary, then read back), then renamed
  // over `path` (core/atomic_file.hpp): a full disk or a failed write leaves an old ring as it was.
  const bool gz = path.size() > 3 && path.compare(path.size() - 3, 3, ".gz") == 0;
  std::optional<AtomicFile> file;
  if (gz) {
    file.emplace(path);
    if (file->temporary().empty()) throw WriteError(path, "a compressed ring must go to a regular file");
  }
  cv::FileStorage fs;
  try {
    fs.open(gz ? file->temporary() : path, cv::FileStorage::WRITE | (gz ? 0 : cv::FileStorage::MEMORY));
  } catch (const cv::Exception& e) {
    throw WriteError(path, std::string("cannot write ring file: ") + e.what());
  }
  if (!fs.isOpened()) throw WriteError(path, "cannot write ring file");
  fs << "natlm_ring_version" << kFormatVersion;
  fs << "resolution_deg" << ring.resolution_deg << "bins" << ring.bins << "rows" << ring.rows;
  fs << "row_offset_px" << asMat(ring.row_offset_px, 1, ring.rows);
  fs << "y" << asMat(ring.y, ring.rows, ring.bins) << "u" << asMat(ring.u, ring.rows, ring.bins) << "v"
     << asMat(ring.v, ring.rows, ring.bins);
  fs << "weight" << asMat(ring.weight, 1, ring.bins) << "stability" << asMat(stability, 1, ring.bins);
  if (!ring.distance_m.empty()) fs << "distance_m" << asMat(ring.distance_m, 1, ring.bins);
  if (!gz) {
    writeFileAtomic(path, fs.releaseAndGetString());
    return;
  }
  fs.release();
  try {
    const Ring back = loadRing(file->temporary());
    if (back.bins != ring.bins || back.rows != ring.rows) throw WriteError(path, "read back differs");
  } catch (const InputError& e) {
    throw WriteError(path, std::string("the written ring does not read back (disk full?): ") + e.what());
  }
  file->commit();
}

namespace {
Ring readRing(const cv::FileNode& root, const std::string& path);
}  // namespace

Ring loadRing(const std::string& path) {
  if (!std::filesystem::exists(path)) throw InputError(path, 0, "", "ring file not found");
  cv::FileStorage fs;
  try {
    fs.open(path, cv::FileStorage::READ);
  } catch (const std::exception& e) {  // cv::Exception, and std::length_error for some malformed keys
    throw InputError(path, 0, "", std::string("corrupt ring file: ") + e.what());
  }
  if (!fs.isOpened()) throw InputError(path, 0, "", "cannot open ring file");
  if (!fs.root().isMap())
    throw InputError(path, 0, "", "corrupt ring file: the top level is not a map of keys");
  try {
    return readRing(fs.root(), path);
  } catch (const InputError&) {
    throw;
  } catch (const std::exception& e) {  // a node of the wrong kind
    throw InputError(path, 0, "", std::string("corrupt ring file: ") + e.what());
  }
}

namespace {
Ring readRing(const cv::FileNode& root, const std::string& path) {
  if (root["natlm_ring_version"].empty())
    throw InputError(path, 0, "natlm_ring_version", "missing: not a natlm ring file");
  const int version = static_cast<int>(root["natlm_ring_version"]);
  if (version != kFormatVersion)
    throw InputError(path, 0, "natlm_ring_version",
                     "version " + std::to_string(version) + " is not supported (expected " +
                         std::to_string(kFormatVersion) + ")");
  Ring ring;
  if (root["resolution_deg"].empty() || root["bins"].empty() || root["rows"].empty())
    throw InputError(path, 0, "resolution_deg/bins/rows", "missing");
  ring.resolution_deg = root["resolution_deg"].real();
  ring.bins = static_cast<int>(root["bins"]);
  ring.rows = static_cast<int>(root["rows"]);
  if (ring.bins < 8 || ring.bins > 36000 || ring.rows < 1 || ring.rows > 63 ||
      std::fabs(ring.bins * ring.resolution_deg - 360.0) > 1e-6)
    throw InputError(path, 0, "bins", "bins, rows and resolution_deg are inconsistent");
  ring.row_offset_px = readMat(root, path, "row_offset_px", 1, ring.rows);
  ring.y = readMat(root, path, "y", ring.rows, ring.bins);
  ring.u = readMat(root, path, "u", ring.rows, ring.bins);
  ring.v = readMat(root, path, "v", ring.rows, ring.bins);
  ring.weight = readMat(root, path, "weight", 1, ring.bins);
  ring.stability = readMat(root, path, "stability", 1, ring.bins);
  if (!root["distance_m"].empty()) ring.distance_m = readMat(root, path, "distance_m", 1, ring.bins);
  // Non-finite values, negative weights or distances (0 means unknown): the checks every user of a
  // ring makes, so a loaded ring always passes them.
  if (const auto problem = findRingProblem(ring)) throw InputError(path, 0, problem->field, problem->message);
  return ring;
}
}  // namespace

}  // namespace natlm::ring
