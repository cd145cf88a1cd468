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

}  // namespace natlm
