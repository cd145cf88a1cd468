#include "natlm/core/input_file.hpp"

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "natlm/core/error.hpp"

namespace fs = std::filesystem;

namespace natlm {

void requireRegularFile(const std::string& path, const std::string& what) {
  std::error_code ec;
  const fs::file_status st = fs::status(path, ec);
  if (ec || !fs::exists(st)) throw InputError(path, 0, "", what + " not found");
  if (fs::is_directory(st)) throw InputError(path, 0, "", what + " is a folder, not a file");
  if (!fs::is_regular_file(st))
    throw InputError(path, 0, "", what + " is not a regular file (a FIFO, socket or device is refused)");
}

std::string readRegularFile(const std::string& path, const std::string& what, std::size_t max_bytes) {
  requireRegularFile(path, what);
  std::error_code ec;
  const auto size = fs::file_size(path, ec);
  if (ec) throw InputError(path, 0, "", "cannot read " + what + ": " + ec.message());
  if (size > max_bytes)
    throw InputError(path, 0, "",
                     what + " is " + std::to_string(size) + " bytes, more than the " +
                         std::to_string(max_bytes) + " accepted");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, 0, "", "cannot open " + what + ": " + std::strerror(errno));
  std::string text(static_cast<std::size_t>(size), '\0');
  in.read(text.data(), static_cast<std::streamsize>(text.size()));
  if (static_cast<std::size_t>(in.gcount()) != text.size())
    throw InputError(path, 0, "", "cannot read " + what + " (it changed while read?)");
  return text;
}

void requireSafeYamlText(const std::string& text, const std::string& origin) {
  long line = 1;
  bool quoted = false, comment = false;
  for (const char ch : text) {
    const auto c = static_cast<unsigned char>(ch);
    if (c == '\n') {
      ++line;
      quoted = comment = false;
      continue;
    }
    if (c < 0x20 && c != '\t' && c != '\r')
      throw InputError(origin, line, "", "a control character (" + std::to_string(c) + ") in YAML text");
    if (comment) continue;
    if (c == '"') quoted = !quoted;
    if (c == '#' && !quoted) comment = true;
    if (c >= 0x80 && !quoted && !comment)
      throw InputError(origin, line, "",
                       "a non-ASCII byte outside a quoted string or comment (quote the value: OpenCV's YAML "
                       "reader can hang on it)");
  }
}

}  // namespace natlm
