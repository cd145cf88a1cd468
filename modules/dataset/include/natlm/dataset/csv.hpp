#pragma once
// A small CSV table reader: header row, named columns, errors that name file, line and column.
#include <optional>
#include <string>
#include <unordered_map>
#include <vector>

namespace natlm::dataset {

class CsvTable {
 public:
  /// Reads the whole file (a regular file of at most 1 GiB). Throws InputError for a missing file, one
  /// that is not a regular file, or an empty file. A data row whose field count differs from the
  /// header's, or that holds binary data, is skipped and named in skipped().
  static CsvTable read(const std::string& path);
  static CsvTable parse(const std::string& text, const std::string& origin);

  [[nodiscard]] std::size_t rows() const { return rows_.size(); }
  [[nodiscard]] bool hasColumn(const std::string& name) const { return index_.count(name) != 0; }
  /// Throws InputError naming the file if the column is absent.
  void requireColumns(const std::vector<std::string>& names) const;

  [[nodiscard]] const std::string& text(std::size_t row, const std::string& col) const;
  /// A finite number; throws InputError naming file, line and column if empty, NaN or malformed.
  [[nodiscard]] double number(std::size_t row, const std::string& col) const;
  /// Empty cell (or absent column) -> nullopt; NaN or malformed -> InputError.
  [[nodiscard]] std::optional<double> optionalNumber(std::size_t row, const std::string& col) const;
  /// 1-based line number of a data row in the file (for messages).
  [[nodiscard]] long lineOf(std::size_t row) const { return lines_.at(row); }
  [[nodiscard]] const std::string& origin() const { return origin_; }
  /// The rows that were skipped while reading, one message each naming file and line.
  [[nodiscard]] const std::vector<std::string>& skipped() const { return skipped_; }

 private:
  std::string origin_;
  std::unordered_map<std::string, std::size_t> index_;
  std::vector<std::vector<std::string>> rows_;
  std::vector<long> lines_;
  std::vector<std::string> skipped_;
};

}  // namespace natlm::dataset
