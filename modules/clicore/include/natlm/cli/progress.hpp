#pragma once
// A progress bar on stderr when it is a terminal; silent otherwise (logs, CI).
#include <chrono>
#include <cstddef>
#include <string>

namespace natlm::cli {

class Progress {
 public:
  Progress(std::string label, std::size_t total);
  ~Progress();
  Progress(const Progress&) = delete;
  Progress& operator=(const Progress&) = delete;
  void step(std::size_t n = 1);
  void finish();

 private:
  void draw(bool force);
  std::string label_;
  std::size_t total_, done_ = 0;
  bool tty_, finished_ = false;
  std::chrono::steady_clock::time_point start_, last_;
};

/// True when stderr is a terminal.
bool stderrIsTerminal();

}  // namespace natlm::cli
