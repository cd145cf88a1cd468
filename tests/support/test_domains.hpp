#pragma once
// DDS domain ids for tests. Each test process claims the domains it uses: an flock on
// <temp>/natlm-test-domains/<id>, held until the process exits, so that tests running at once (ctest
// -j, two suites on one machine) never share a domain and never see each other's samples. The
// domains tests use by number are never handed out: 42 and 43 (the shipped configs'), 77
// (tests/interop/default_participant_test.sh), 168..211 (tests/demo: the demo tests' robots).
#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <filesystem>
#include <functional>
#include <map>
#include <mutex>
#include <string>
#include <system_error>

namespace natlm::testsupport {

inline bool domainReservedByNumber(int d) { return d == 42 || d == 43 || d == 77 || (d >= 168 && d <= 211); }

/// A domain of this process's own for `salt` (the same salt gives the same domain in a process),
/// 0..232. When every domain is claimed (never in practice) it shares one, in the salt's order.
inline int domainFor(const std::string& salt) {
  static std::mutex mutex;
  static std::map<std::string, int> mine;
  std::lock_guard<std::mutex> lock(mutex);
  if (const auto it = mine.find(salt); it != mine.end()) return it->second;
  const auto dir = std::filesystem::temp_directory_path() / "natlm-test-domains";
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  std::filesystem::permissions(dir, std::filesystem::perms::all, ec);  // (any user's tests may claim)
  const auto start = static_cast<int>(std::hash<std::string>{}(salt) % 233);
  for (int i = 0; i < 233; ++i) {
    const int d = (start + i) % 233;
    bool taken = domainReservedByNumber(d);
    for (const auto& [s, m] : mine) taken = taken || m == d;
    if (taken) continue;
    const int fd = ::open((dir / std::to_string(d)).c_str(), O_RDONLY | O_CREAT | O_CLOEXEC, 0666);
    if (fd < 0) continue;
    if (::flock(fd, LOCK_EX | LOCK_NB) == 0) {  // (the descriptor stays open: the claim, until exit)
      mine[salt] = d;
      return d;
    }
    ::close(fd);
  }
  return start % 168;
}

}  // namespace natlm::testsupport
