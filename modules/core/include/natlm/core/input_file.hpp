#pragma once
// Input files natlm reads: regular files only (a FIFO would block the reader for good, a device or a
// folder would mislead it), of a size the reader expects.
#include <cstddef>
#include <string>

namespace natlm {

/// Throws InputError naming `path` when it does not exist or is not a regular file (symbolic links
/// followed). `what` says what the file is for in the message ("image", "ring file").
void requireRegularFile(const std::string& path, const std::string& what);

/// The whole content of a regular file of at most `max_bytes`. Throws InputError naming `path`
/// otherwise (requireRegularFile, a larger file, a read error).
std::string readRegularFile(const std::string& path, const std::string& what, std::size_t max_bytes);

}  // namespace natlm
