// Ring files: OpenCV FileStorage (YAML, or JSON / gzip by extension), versioned and validated on load.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <optional>

#include <zlib.h>

#include <opencv2/core.hpp>

#include "natlm/core/atomic_file.hpp"
#include "natlm/core/error.hpp"
#include "natlm/core/input_file.hpp"
#include "natlm/ring/ring.hpp"

namespace natlm::ring {
namespace {

constexpr int kFormatVersion = 1;

cv::Mat asMat(const std::vector<float>& v, int rows, int cols) {
  return cv::Mat(rows, cols, CV_32F, const_cast<float*>(v.data())).clone();
}

/// A whole number of the node in [lo, hi], checked before any conversion to int; nullopt otherwise.
std::optional<int> intIn(const cv::FileNode& n, int lo, int hi) {
  if (n.empty() || (!n.isInt() && !n.isReal())) return std::nullopt;
  const double v = n.real();
  if (!(v >= lo && v <= hi) || v != std::floor(v)) return std::nullopt;
  return static_cast<int>(v);
}

/// A node's number as written ("?" for anything else), for messages.
std::string numberText(const cv::FileNode& n) {
  if (n.empty() || (!n.isInt() && !n.isReal())) return "?";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.15g", n.real());
  return buf;
}

std::vector<float> readMat(const cv::FileNode& n, const std::string& path, const char* key, int rows,
                           int cols) {
  // The matrix header (rows, cols, dt) and the data's length are checked against the ring's size
  // before OpenCV reads the matrix: a corrupt header would have it allocate what the header claims.
  const cv::FileNode node = n[key];
  if (node.empty()) throw InputError(path, 0, key, "missing");
  if (!node.isMap()) throw InputError(path, 0, key, "not a matrix (rows, cols, dt, data)");
  const auto r = intIn(node["rows"], 0, 1 << 20), c = intIn(node["cols"], 0, 1 << 20);
  const cv::FileNode dt = node["dt"], data = node["data"];
  if (!r || !c || *r != rows || *c != cols)
    throw InputError(path, 0, key,
                     "matrix header says " + numberText(node["rows"]) + "x" + numberText(node["cols"]) +
                         ", expected " + std::to_string(rows) + "x" + std::to_string(cols));
  if (!dt.isString() || static_cast<std::string>(dt) != "f")
    throw InputError(path, 0, key, "matrix element type must be \"f\" (32-bit float)");
  if (!data.isSeq() || data.size() != static_cast<std::size_t>(rows) * static_cast<std::size_t>(cols))
    throw InputError(path, 0, key,
                     "matrix data holds " + std::to_string(data.isSeq() ? data.size() : 0) +
                         " values, expected " + std::to_string(static_cast<long long>(rows) * cols));
  cv::Mat m;
  try {
    node >> m;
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

// A gzip'ed file's text, at most `limit` bytes (zlib; OpenCV's own reader would parse it unchecked).
std::string gunzipFile(const std::string& path, std::size_t limit) {
  gzFile f = gzopen(path.c_str(), "rb");
  if (f == nullptr) throw InputError(path, 0, "", "cannot open ring file");
  std::string text;
  char buf[1 << 16];
  for (;;) {  // (bounded: at most limit / sizeof buf + 1 reads)
    const int n = gzread(f, buf, sizeof buf);
    if (n < 0) {
      int code = 0;
      const std::string why = gzerror(f, &code);
      gzclose(f);
      throw InputError(path, 0, "", "corrupt ring file: " + why);
    }
    if (n == 0) break;
    text.append(buf, static_cast<std::size_t>(n));
    if (text.size() > limit) {
      gzclose(f);
      throw InputError(path, 0, "", "ring file larger than " + std::to_string(limit) + " bytes uncompressed");
    }
  }
  gzclose(f);
  return text;
}
}  // namespace

Ring loadRing(const std::string& path) {
  if (!std::filesystem::exists(path)) throw InputError(path, 0, "", "ring file not found");
  requireRegularFile(path, "ring file");  // (a FIFO would block the reader)
  const bool gz = path.size() > 3 && path.compare(path.size() - 3, 3, ".gz") == 0;
  if (!gz) return parseRing(readRegularFile(path, "ring file", std::size_t{1} << 30), path);
  return parseRing(gunzipFile(path, std::size_t{1} << 30), path);  // (the same checks as a plain file)
}

Ring parseRing(const std::string& text, const std::string& origin) {
  requireSafeYamlText(text, origin);  // (JSON and XML too: a ring file is ASCII)
  cv::FileStorage fs;
  try {
    fs.open(text, cv::FileStorage::READ | cv::FileStorage::MEMORY);
  } catch (const std::exception& e) {
    throw InputError(origin, 0, "", std::string("corrupt ring file: ") + e.what());
  }
  if (!fs.isOpened()) throw InputError(origin, 0, "", "cannot read ring file");
  if (!fs.root().isMap())
    throw InputError(origin, 0, "", "corrupt ring file: the top level is not a map of keys");
  try {
    return readRing(fs.root(), origin);
  } catch (const InputError&) {
    throw;
  } catch (const std::exception& e) {
    throw InputError(origin, 0, "", std::string("corrupt ring file: ") + e.what());
  }
}

namespace {
Ring readRing(const cv::FileNode& root, const std::string& path) {
  if (root["natlm_ring_version"].empty())
    throw InputError(path, 0, "natlm_ring_version", "missing: not a natlm ring file");
  const auto version = intIn(root["natlm_ring_version"], 0, 1 << 20);
  if (version != kFormatVersion)
    throw InputError(path, 0, "natlm_ring_version",
                     (version ? "version " + std::to_string(*version) : std::string("this version")) +
                         " is not supported (expected " + std::to_string(kFormatVersion) + ")");
  Ring ring;
  if (root["resolution_deg"].empty() || root["bins"].empty() || root["rows"].empty())
    throw InputError(path, 0, "resolution_deg/bins/rows", "missing");
  ring.resolution_deg = root["resolution_deg"].real();
  const auto bins = intIn(root["bins"], 8, 36000), rows = intIn(root["rows"], 1, 63);
  if (!bins || !rows || !std::isfinite(ring.resolution_deg))
    throw InputError(path, 0, "bins", "bins must be a whole number in [8, 36000] and rows in [1, 63]");
  ring.bins = *bins;
  ring.rows = *rows;
  if (std::fabs(ring.bins * ring.resolution_deg - 360.0) > 1e-6)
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
