#pragma once
// The bad inputs the tests try, each with the error natlm gave for it. Every test that catches a
// refusal notes its message: with NATLM_REFUSALS=FILE in the environment each note is appended to
// FILE as one line "<suite>.<test><TAB><message>" (`scripts/figures.sh --only refusals` runs the
// suite so and counts them). Without the variable a note does nothing.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <string>
#include <string_view>

namespace natlm::testsupport {

inline void noteRefusal(std::string_view message) {
  const char* file = std::getenv("NATLM_REFUSALS");
  if (file == nullptr || *file == '\0') return;
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  std::string line = info != nullptr ? std::string(info->test_suite_name()) + "." + info->name() : "?";
  line += '\t';
  for (const char c : message) line += c == '\n' || c == '\t' ? ' ' : c;
  line += '\n';
  const int fd = ::open(file, O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC, 0644);
  if (fd < 0) return;
  // One write of an O_APPEND file: the lines of tests running in parallel never interleave.
  [[maybe_unused]] const auto written = ::write(fd, line.data(), line.size());
  ::close(fd);
}

}  // namespace natlm::testsupport
