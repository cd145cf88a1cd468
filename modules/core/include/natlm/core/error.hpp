#pragma once
// Errors that name where the problem is: a file, a line/row, a field.
#include <stdexcept>
#include <string>

namespace natlm {

/// Bad input: a file, row or field that cannot be used. what() names the place.
class InputError : public std::runtime_error {
 public:
  InputError(const std::string& file, long line, const std::string& field, const std::string& message);
  explicit InputError(const std::string& message) : std::runtime_error(message) {}
  [[nodiscard]] const std::string& file() const { return file_; }
  [[nodiscard]] long line() const { return line_; }
  [[nodiscard]] const std::string& field() const { return field_; }

 private:
  std::string file_;
  long line_ = 0;
  std::string field_;
};

/// A configuration key that is missing, of the wrong type or out of range.
class ConfigError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace natlm
