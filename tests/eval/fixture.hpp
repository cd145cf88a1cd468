#pragma once
// Tiny datasets written to a fresh temp folder, so tests need nothing outside the repository.
#include <filesystem>
#include <fstream>
#include <string>

#include "scratch.hpp"

namespace natlm::eval::test {

class TempDir {
 public:
  TempDir() : scratch_("d" + std::to_string(count_++)), path_(scratch_.path()) {}
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  [[nodiscard]] std::string str() const { return path_.string(); }
  [[nodiscard]] std::string file(const std::string& name) const { return (path_ / name).string(); }
  void write(const std::string& name, const std::string& text) const {
    std::filesystem::create_directories((path_ / name).parent_path());
    std::ofstream(path_ / name, std::ios::binary) << text;
  }

 private:
  static inline int count_ = 0;  // (several in one test)
  natlm::testsupport::ScratchDir scratch_;
  std::filesystem::path path_;
};

/// dataset.yml naming frames.csv (and sequence.csv when `withSequence`).
inline std::string datasetYml(bool withFrames, bool withSequence) {
  std::string s =
      "%YAML:1.0\n---\nname: \"tiny\"\ncamera:\n   width: 32\n   height: 24\n   fx: 30.0\n   fy: 30.0\n"
      "   cx: 15.5\n   cy: 11.5\n   height_m: 0.5\n";
  if (withFrames) s += "frames: \"frames.csv\"\n";
  if (withSequence) s += "sequence: \"sequence.csv\"\n";
  s += "field:\n   length_m: 9.0\n   width_m: 6.0\n";
  return s;
}

}  // namespace natlm::eval::test
