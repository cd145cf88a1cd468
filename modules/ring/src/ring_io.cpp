// Ring files: written by OpenCV's FileStorage (YAML, or JSON / gzip by extension), read by libyaml
// (core/yaml_tree.hpp), versioned and validated on load.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <optional>

#include <zlib.h>

#include <opencv2/core.hpp>

#include "natlm/core/atomic_file.hpp"
#include "natlm/core/error.hpp"
#include "natlm/core/input_file.hpp"
#include "natlm/core/yaml_tree.hpp"
#include "natlm/ring/ring.hpp"

namespace natlm::ring {
namespace {

constexpr int kFormatVersion = 1;

cv::Mat asMat(const std::vector<float>& v, int rows, int cols) {
  return cv::Mat(rows, cols, CV_32F, const_cast<float*>(v.data())).clone();
}

/// A whole number of the node in [lo, hi], checked before any conversion to int; nullopt otherwise.
std::optional<int> intIn(const YamlNode* n, int lo, int hi) {
  const auto v = n != nullptr ? n->number() : std::nullopt;
  if (!v || !(*v >= lo && *v <= hi) || *v != std::floor(*v)) return std::nullopt;
  return static_cast<int>(*v);
}

/// A node's text as written ("?" for anything but a scalar), for messages.
std::string numberText(const YamlNode* n) {
  if (n == nullptr || !n->isScalar()) return "?";
  return n->scalar.size() <= 24 ? n->scalar : n->scalar.substr(0, 24) + "...";
}

std::vector<float> readMat(const YamlNode& root, const std::string& path, const char* key, int rows,
                           int cols) {
  // The matrix header (rows, cols, dt) and the data's length are checked against the ring's size
  // before any value is converted.
  const YamlNode* node = root.find(key);
  if (node == nullptr || node->kind == YamlNode::Kind::Null) throw InputError(path, 0, key, "missing");
  if (!node->isMap()) throw InputError(path, node->line, key, "not a matrix (rows, cols, dt, data)");
  const auto r = intIn(node->find("rows"), 0, 1 << 20), c = intIn(node->find("cols"), 0, 1 << 20);
  const YamlNode *dt = node->find("dt"), *data = node->find("data");
  if (!r || !c || *r != rows || *c != cols)
    throw InputError(path, node->line, key,
                     "matrix header says " + numberText(node->find("rows")) + "x" +
                         numberText(node->find("cols")) + ", expected " + std::to_string(rows) + "x" +
                         std::to_string(cols));
  if (dt == nullptr || !dt->isScalar() || dt->scalar != "f")
    throw InputError(path, node->line, key, "matrix element type must be \"f\" (32-bit float)");
  const std::size_t n = static_cast<std::size_t>(rows) * static_cast<std::size_t>(cols);
  if (data == nullptr || !data->isSequence() || data->items.size() != n)
    throw InputError(path, node->line, key,
                     "matrix data holds " +
                         std::to_string(data != nullptr && data->isSequence() ? data->items.size() : 0) +
                         " values, expected " + std::to_string(n));
  std::vector<float> out(n);
  for (std::size_t i = 0; i < n; ++i) {
    const auto v = data->items[i].number();
    if (!v)
      throw InputError(path, data->items[i].line, key,
                       "matrix value " + std::to_string(i) + " is not a number");
    // (a finite double beyond float's range becomes inf, which findRingProblem refuses by name)
    out[i] = std::fabs(*v) <= std::numeric_limits<float>::max() || !std::isfinite(*v)
                 ? static_cast<float>(*v)
                 : std::numeric_limits<float>::infinity();
  }
  return out;  // (values: findRingProblem, once the ring is read)
}

bool endsWith(const std::string& s, const char* tail) {
  const std::size_t n = std::char_traits<char>::length(tail);
  return s.size() >= n && s.compare(s.size() - n, n, tail) == 0;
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
  if (endsWith(path, ".xml") || endsWith(path, ".xml.gz"))
    throw WriteError(path, "rings are saved as YAML (.yml, .yml.gz) or JSON (.json), not XML");
  const bool gz = endsWith(path, ".gz");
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
Ring readRing(const YamlNode& root, const std::string& path);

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
  const bool gz = endsWith(path, ".gz");
  if (!gz) return parseRing(readRegularFile(path, "ring file", std::size_t{1} << 30), path);
  return parseRing(gunzipFile(path, std::size_t{1} << 30), path);  // (the same checks as a plain file)
}

Ring parseRing(const std::string& text, const std::string& origin) {
  const std::size_t first = text.find_first_not_of(" \t\r\n");
  if (first != std::string::npos && text[first] == '<')
    throw InputError(origin, 0, "",
                     "an XML ring file is not read: rings are YAML (.yml, .yml.gz) or JSON (.json)");
  const YamlNode root = parseYamlTree(text, origin);  // (JSON too: YAML's flow style)
  if (!root.isMap()) throw InputError(origin, 0, "", "corrupt ring file: the top level is not a map of keys");
  return readRing(root, origin);
}

namespace {
Ring readRing(const YamlNode& root, const std::string& path) {
  const YamlNode* version_node = root.find("natlm_ring_version");
  if (version_node == nullptr)
    throw InputError(path, 0, "natlm_ring_version", "missing: not a natlm ring file");
  const auto version = intIn(version_node, 0, 1 << 20);
  if (version != kFormatVersion)
    throw InputError(path, version_node->line, "natlm_ring_version",
                     (version ? "version " + std::to_string(*version) : std::string("this version")) +
                         " is not supported (expected " + std::to_string(kFormatVersion) + ")");
  Ring ring;
  const YamlNode* resolution = root.find("resolution_deg");
  if (resolution == nullptr || root.find("bins") == nullptr || root.find("rows") == nullptr)
    throw InputError(path, 0, "resolution_deg/bins/rows", "missing");
  const auto res = resolution->number();
  const auto bins = intIn(root.find("bins"), 8, 36000), rows = intIn(root.find("rows"), 1, 63);
  if (!bins || !rows || !res || !std::isfinite(*res))
    throw InputError(path, 0, "bins", "bins must be a whole number in [8, 36000] and rows in [1, 63]");
  ring.resolution_deg = *res;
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
  if (const YamlNode* d = root.find("distance_m"); d != nullptr && d->kind != YamlNode::Kind::Null)
    ring.distance_m = readMat(root, path, "distance_m", 1, ring.bins);
  // Non-finite values, negative weights or distances (0 means unknown): the checks every user of a
  // ring makes, so a loaded ring always passes them.
  if (const auto problem = findRingProblem(ring)) throw InputError(path, 0, problem->field, problem->message);
  return ring;
}
}  // namespace

}  // namespace natlm::ring
