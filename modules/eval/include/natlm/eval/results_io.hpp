#pragma once
// Readers for the JSON Lines files the scorer consumes (dataset-format.md "Results" and
// "Sequences"): heading likelihoods from `natlm locate` and pose estimates from the filter.
// A bad line is reported (file:line: field: why) and skipped; every other line is still used.
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace natlm::eval {

/// One line of a results file.
struct ResultRecord {
  std::string image;               ///< as in frames.csv (the join key)
  std::string method;
  std::vector<double> likelihood;  ///< N bins, renormalised to sum 1; bin k is centred on k*360/N deg
  double elapsed_us = 0.0;         ///< estimator time for the frame, microseconds
  std::optional<double> confidence;  ///< the optional "confidence" key, 0..1
  long line = 0;                   ///< 1-based line in the file
};

struct ResultsFile {
  std::string path;
  std::vector<ResultRecord> records;
  std::vector<std::string> errors;    ///< skipped lines, one message each: "file:line: field: why"
  std::vector<std::string> warnings;  ///< used but suspicious (renormalised, duplicate, ...)
  std::size_t lines = 0;              ///< non-blank lines seen
};

/// Tolerance on the likelihood's sum before a warning and renormalisation.
inline constexpr double kSumTolerance = 1e-3;
/// Bin counts accepted (one bin per degree is the default; anything from 4 bins up to 0.01 deg).
inline constexpr std::size_t kMinBins = 4, kMaxBins = 36000;

/// Parses one line into `out`. Throws InputError(origin, line, field, why) for a line that cannot be
/// used; appends to `warnings` for one that was fixed up (renormalised).
void parseResultLine(const std::string& text, const std::string& origin, long line, ResultRecord& out,
                     std::vector<std::string>& warnings);

/// Reads a whole results file. Throws InputError only when the file cannot be opened; bad lines go to
/// `errors`. Also checks that every line of one method has the same N (others are skipped).
ResultsFile readResults(const std::string& path);
/// Same, from text already in memory (tests, fuzzing). `origin` names it in messages.
ResultsFile parseResults(const std::string& text, const std::string& origin);

/// One pose estimate: {"t_s", "robot", "x", "y", "heading_deg", "hypotheses", "weight"}.
struct PoseRecord {
  double t_s = 0.0;        ///< seconds from the start of the sequence
  int robot = 0;           ///< player number 1..7
  double x_m = 0.0, y_m = 0.0;
  double heading_deg = 0.0;  ///< robot heading, degrees CCW from +x
  int hypotheses = 0;      ///< optional; 0 when absent
  double weight = 1.0;     ///< optional weight of the top hypothesis, 0..1; 1 when absent
  long line = 0;
};

struct PosesFile {
  std::string path;
  std::vector<PoseRecord> poses;
  std::vector<std::string> errors;
  std::size_t lines = 0;
};

void parsePoseLine(const std::string& text, const std::string& origin, long line, PoseRecord& out);
PosesFile readPoses(const std::string& path);
PosesFile parsePoses(const std::string& text, const std::string& origin);

}  // namespace natlm::eval

/// libFuzzer-style entry point: parses one results line from arbitrary bytes; never throws, returns 0.
/// Build a fuzzer with clang: `clang++ -fsanitize=fuzzer` plus a LLVMFuzzerTestOneInput that calls it.
extern "C" int natlmFuzzResultsLine(const std::uint8_t* data, std::size_t size);
