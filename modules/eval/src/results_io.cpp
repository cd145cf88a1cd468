// JSON Lines readers for heading results and pose estimates (dataset-format.md "Results", "Sequences").
#include "natlm/eval/results_io.hpp"

#include <cmath>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <utility>

#include "natlm/core/error.hpp"
#include "natlm/core/input_file.hpp"
#include "natlm/eval/json.hpp"

namespace natlm::eval {
namespace {

// Results lines hold one array of N numbers; 4 levels of nesting is plenty, keep the bound tight.
JsonLimits lineLimits() {
  JsonLimits l;
  l.max_depth = 16;
  l.max_bytes = 8u << 20;
  l.max_items = 1u << 17;
  return l;
}

JsonValue parseObjectLine(const std::string& text, const std::string& origin, long line) {
  JsonValue v = JsonValue::makeNull();
  try {
    v = parseJson(text, lineLimits());
  } catch (const JsonError& e) {
    throw InputError(origin, line, "", e.what());
  }
  if (!v.isObject()) throw InputError(origin, line, "", "a line must be a JSON object");
  return v;
}

const JsonValue& require(const JsonValue& obj, const char* key, const std::string& origin, long line) {
  const JsonValue* v = obj.find(key);
  if (!v) throw InputError(origin, line, key, "missing key");
  return *v;
}

double requireNumber(const JsonValue& obj, const char* key, const std::string& origin, long line) {
  const JsonValue& v = require(obj, key, origin, line);
  if (!v.isNumber()) throw InputError(origin, line, key, "must be a number");
  return v.number();
}

std::string requireString(const JsonValue& obj, const char* key, const std::string& origin, long line) {
  const JsonValue& v = require(obj, key, origin, line);
  if (!v.isString()) throw InputError(origin, line, key, "must be a string");
  if (v.string().empty()) throw InputError(origin, line, key, "must not be empty");
  return v.string();
}

std::string where(const std::string& origin, long line) { return origin + ":" + std::to_string(line); }

// Calls `onLine(text, lineNumber)` for every non-blank line (a trailing '\r' is dropped).
template <typename F>
std::size_t forEachLine(std::istream& in, F&& onLine) {
  std::string text;
  long line = 0;
  std::size_t seen = 0;
  while (std::getline(in, text)) {
    ++line;
    if (!text.empty() && text.back() == '\r') text.pop_back();
    if (text.find_first_not_of(" \t") == std::string::npos) continue;
    ++seen;
    onLine(text, line);
  }
  return seen;
}

}  // namespace

void parseResultLine(const std::string& text, const std::string& origin, long line, ResultRecord& out,
                     std::vector<std::string>& warnings) {
  const JsonValue obj = parseObjectLine(text, origin, line);
  ResultRecord r;
  r.line = line;
  r.image = requireString(obj, "image", origin, line);
  r.method = requireString(obj, "method", origin, line);
  const JsonValue& lk = require(obj, "likelihood", origin, line);
  if (!lk.isArray()) throw InputError(origin, line, "likelihood", "must be an array of numbers");
  const std::size_t n = lk.arraySize();
  if (n == 0) throw InputError(origin, line, "likelihood", "is empty");
  if (n < kMinBins || n > kMaxBins)
    throw InputError(origin, line, "likelihood",
                     "has " + std::to_string(n) + " bins; expected " + std::to_string(kMinBins) + ".." +
                         std::to_string(kMaxBins));
  if (!lk.isNumberArray()) {  // name the first item that is not a number
    const auto& items = lk.array();
    for (std::size_t k = 0; k < items.size(); ++k)
      if (!items[k].isNumber())
        throw InputError(origin, line, "likelihood[" + std::to_string(k) + "]", "must be a number");
  }
  r.likelihood = lk.numbers();
  double sum = 0.0;
  for (std::size_t k = 0; k < n; ++k) {
    const double p = r.likelihood[k];
    if (!std::isfinite(p)) throw InputError(origin, line, "likelihood[" + std::to_string(k) + "]", "is not finite");
    if (p < 0.0) throw InputError(origin, line, "likelihood[" + std::to_string(k) + "]", "is negative");
    sum += p;
  }
  // A sum below 1e-300 is 0 for our purposes (and dividing by a subnormal loses the shape).
  if (!(sum > 1e-300) || !std::isfinite(sum)) throw InputError(origin, line, "likelihood", "sums to 0 or overflows");
  if (std::fabs(sum - 1.0) > kSumTolerance) {
    std::ostringstream m;
    m << where(origin, line) << ": likelihood: sums to " << sum << ", renormalised";
    warnings.push_back(m.str());
  }
  for (double& p : r.likelihood) p /= sum;
  r.elapsed_us = requireNumber(obj, "elapsed_us", origin, line);
  if (r.elapsed_us < 0.0) throw InputError(origin, line, "elapsed_us", "is negative");
  if (const JsonValue* c = obj.find("confidence"); c && !c->isNull()) {
    if (!c->isNumber()) throw InputError(origin, line, "confidence", "must be a number");
    if (c->number() < 0.0 || c->number() > 1.0) throw InputError(origin, line, "confidence", "must be in [0, 1]");
    r.confidence = c->number();
  }
  out = std::move(r);
}

ResultsFile parseResultsStream(std::istream& in, const std::string& origin) {
  ResultsFile f;
  f.path = origin;
  std::map<std::string, std::size_t> binsOf;                  // method -> N of its first good line
  std::set<std::pair<std::string, std::string>> seen;         // (method, image)
  f.lines = forEachLine(in, [&](const std::string& text, long line) {
    try {
      ResultRecord r;
      parseResultLine(text, origin, line, r, f.warnings);
      const auto [it, inserted] = binsOf.emplace(r.method, r.likelihood.size());
      if (!inserted && it->second != r.likelihood.size())
        throw InputError(origin, line, "likelihood",
                         "has " + std::to_string(r.likelihood.size()) + " bins but method \"" + r.method +
                             "\" has " + std::to_string(it->second) + " elsewhere");
      if (!seen.emplace(r.method, r.image).second)
        throw InputError(origin, line, "image", "duplicate result for \"" + r.image + "\" / \"" + r.method +
                                                    "\" (the first one is kept)");
      f.records.push_back(std::move(r));
    } catch (const InputError& e) {
      f.errors.emplace_back(e.what());
    }
  });
  return f;
}

ResultsFile parseResults(const std::string& text, const std::string& origin) {
  std::istringstream in(text);
  return parseResultsStream(in, origin);
}

ResultsFile readResults(const std::string& path) {
  requireRegularFile(path, "results file");  // (a FIFO would block the reader)
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, 0, "", "cannot open results file");
  return parseResultsStream(in, path);
}

void parsePoseLine(const std::string& text, const std::string& origin, long line, PoseRecord& out) {
  const JsonValue obj = parseObjectLine(text, origin, line);
  PoseRecord p;
  p.line = line;
  p.t_s = requireNumber(obj, "t_s", origin, line);
  const double robot = requireNumber(obj, "robot", origin, line);
  if (robot != std::floor(robot) || robot < 0.0 || robot > 255.0)
    throw InputError(origin, line, "robot", "must be an integer player number");
  p.robot = static_cast<int>(robot);
  p.x_m = requireNumber(obj, "x", origin, line);
  p.y_m = requireNumber(obj, "y", origin, line);
  p.heading_deg = requireNumber(obj, "heading_deg", origin, line);
  if (const JsonValue* h = obj.find("hypotheses"); h && !h->isNull()) {
    if (!h->isNumber() || h->number() < 0.0 || h->number() > 1e6 || h->number() != std::floor(h->number()))
      throw InputError(origin, line, "hypotheses", "must be a non-negative integer");
    p.hypotheses = static_cast<int>(h->number());
  }
  if (const JsonValue* w = obj.find("weight"); w && !w->isNull()) {
    if (!w->isNumber() || w->number() < 0.0 || w->number() > 1.0)
      throw InputError(origin, line, "weight", "must be a number in [0, 1]");
    p.weight = w->number();
  }
  out = p;
}

namespace {
PosesFile parsePosesStream(std::istream& in, const std::string& origin) {
  PosesFile f;
  f.path = origin;
  f.lines = forEachLine(in, [&](const std::string& text, long line) {
    try {
      PoseRecord p;
      parsePoseLine(text, origin, line, p);
      f.poses.push_back(p);
    } catch (const InputError& e) {
      f.errors.emplace_back(e.what());
    }
  });
  return f;
}
}  // namespace

PosesFile parsePoses(const std::string& text, const std::string& origin) {
  std::istringstream in(text);
  return parsePosesStream(in, origin);
}

PosesFile readPoses(const std::string& path) {
  requireRegularFile(path, "poses file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, 0, "", "cannot open poses file");
  return parsePosesStream(in, path);
}

}  // namespace natlm::eval

extern "C" int natlmFuzzResultsLine(const std::uint8_t* data, std::size_t size) {
  try {
    const std::string text(reinterpret_cast<const char*>(data), size);
    natlm::eval::ResultRecord r;
    std::vector<std::string> warnings;
    natlm::eval::parseResultLine(text, "<fuzz>", 1, r, warnings);
    // Invariants a good line must satisfy; a violation is a bug, so make it a crash the fuzzer sees.
    double sum = 0.0;
    for (double p : r.likelihood) sum += p;
    if (r.likelihood.empty() || !(std::fabs(sum - 1.0) < 1e-9)) __builtin_trap();
  } catch (const natlm::InputError&) {
    // rejected input: the expected outcome for most fuzz bytes
  }
  return 0;
}
