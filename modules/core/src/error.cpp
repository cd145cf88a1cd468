#include "natlm/core/error.hpp"

namespace natlm {
namespace {
std::string describe(const std::string& file, long line, const std::string& field,
                     const std::string& message) {
  std::string s = file;
  if (line > 0) s += ":" + std::to_string(line);
  if (!field.empty()) s += ": field '" + field + "'";
  return s + ": " + message;
}
}  // namespace

InputError::InputError(const std::string& file, long line, const std::string& field,
                       const std::string& message)
    : std::runtime_error(describe(file, line, field, message)), file_(file), line_(line), field_(field) {}

}  // namespace natlm
