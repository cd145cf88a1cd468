#include "natlm/dataset/csv.hpp"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "natlm/core/error.hpp"
#include "natlm/core/input_file.hpp"

namespace natlm::dataset {
namespace {

std::vector<std::string> splitLine(const std::string& line) {
  std::vector<std::string> out;
  std::string cur;
  bool quoted = false;
  for (char ch : line) {
    if (ch == '"') {
      quoted = !quoted;
    } else if (ch == ',' && !quoted) {
      out.push_back(cur);
      cur.clear();
    } else if (ch != '\r') {
      cur.push_back(ch);
    }
  }
  out.push_back(cur);
  for (auto& s : out) {  // trim spaces
    const auto b = s.find_first_not_of(" \t");
    const auto e = s.find_last_not_of(" \t");
    s = b == std::string::npos ? std::string() : s.substr(b, e - b + 1);
  }
  return out;
}

}  // namespace

CsvTable CsvTable::read(const std::string& path) {
  return parse(readRegularFile(path, "CSV file", std::size_t{1} << 30), path);
}

CsvTable CsvTable::parse(const std::string& text, const std::string& origin) {
  CsvTable t;
  t.origin_ = origin;
  std::istringstream in(text);
  std::string line;
  long lineNo = 0;
  std::vector<std::string> header;
  while (std::getline(in, line)) {
    ++lineNo;
    if (line.empty() || line == "\r") continue;
    if (line.find('\0') != std::string::npos) {
      if (header.empty()) throw InputError(origin, lineNo, "", "binary data in CSV");
      t.skipped_.push_back(InputError(origin, lineNo, "", "binary data").what());
      continue;
    }
    if (header.empty()) {
      header = splitLine(line);
      for (std::size_t i = 0; i < header.size(); ++i) t.index_[header[i]] = i;
      continue;
    }
    auto fields = splitLine(line);
    if (fields.size() != header.size()) {
      t.skipped_.push_back(InputError(origin, lineNo, "",
                                      "row has " + std::to_string(fields.size()) + " fields, header has " +
                                          std::to_string(header.size()))
                               .what());
      continue;
    }
    t.rows_.push_back(std::move(fields));
    t.lines_.push_back(lineNo);
  }
  if (header.empty()) throw InputError(origin, 0, "", "empty CSV file (no header row)");
  return t;
}

void CsvTable::requireColumns(const std::vector<std::string>& names) const {
  for (const auto& n : names)
    if (!hasColumn(n)) throw InputError(origin_, 1, n, "required column is missing from the header");
}

const std::string& CsvTable::text(std::size_t row, const std::string& col) const {
  auto it = index_.find(col);
  if (it == index_.end()) throw InputError(origin_, 1, col, "column is missing from the header");
  return rows_.at(row).at(it->second);
}

std::optional<double> CsvTable::optionalNumber(std::size_t row, const std::string& col) const {
  if (!hasColumn(col)) return std::nullopt;
  const std::string& s = text(row, col);
  if (s.empty()) return std::nullopt;
  errno = 0;
  char* end = nullptr;
  const double v = std::strtod(s.c_str(), &end);
  if (end == s.c_str() || *end != '\0' || errno == ERANGE)
    throw InputError(origin_, lineOf(row), col, "'" + s + "' is not a number");
  if (!std::isfinite(v)) throw InputError(origin_, lineOf(row), col, "'" + s + "' is not a finite number");
  return v;
}

double CsvTable::number(std::size_t row, const std::string& col) const {
  auto v = optionalNumber(row, col);
  if (!v) throw InputError(origin_, lineOf(row), col, "value is required but empty");
  return *v;
}

}  // namespace natlm::dataset
