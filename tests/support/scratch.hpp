#pragma once
// A scratch folder per test: <temp dir>/natlm-test/<binary>.<suite>.<test>.<pid>[.<tag>], where the
// temp dir is $TMPDIR or /tmp (std::filesystem::temp_directory_path). Created fresh (anything left
// there is removed first) and removed when it goes out of scope, unless a failure has been recorded
// by then: a failing test keeps its files and prints where they are.
//
// The name carries the test binary, the running test (or test suite, in SetUpTestSuite) and the
// process id, so that tests run as separate processes (gtest_discover_tests under ctest -j), two
// suites run side by side on one machine, and a repeated run never share a folder.
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <string>
#include <system_error>

#include <gtest/gtest.h>

namespace natlm::testsupport {

namespace detail {

inline std::string scratchSafe(std::string s) {
  for (char& c : s) {
    const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' || c == '-';
    if (!ok) c = '_';
  }
  return s;
}

inline std::string scratchBinaryName() {
  std::error_code ec;
  const auto exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  return ec ? std::string("test") : exe.filename().string();
}

/// "<suite>.<test>" of the running test, "<suite>" inside SetUpTestSuite, "global" outside both.
inline std::string scratchTestName() {
  const auto* unit = ::testing::UnitTest::GetInstance();
  if (const auto* info = unit->current_test_info())
    return scratchSafe(info->test_suite_name()) + "." + scratchSafe(info->name());
  if (const auto* suite = unit->current_test_suite()) return scratchSafe(suite->name());
  return "global";
}

/// Whether the running test (or, outside a test, the whole run so far) has recorded a failure.
inline bool scratchFailed() {
  const auto* unit = ::testing::UnitTest::GetInstance();
  if (unit->current_test_info() != nullptr) return ::testing::Test::HasFailure();
  return unit->Failed();
}

}  // namespace detail

class ScratchDir {
 public:
  /// `tag` tells apart several folders of one test (letters, digits, '_' and '-'; others become '_').
  explicit ScratchDir(const std::string& tag = "") {
    std::string name = detail::scratchSafe(detail::scratchBinaryName()) + "." +
                       detail::scratchTestName() + "." + std::to_string(::getpid());
    if (!tag.empty()) name += "." + detail::scratchSafe(tag);
    path_ = std::filesystem::temp_directory_path() / "natlm-test" / name;
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
    std::filesystem::create_directories(path_, ec);
    if (ec) ADD_FAILURE() << "cannot create scratch folder " << path_ << ": " << ec.message();
  }
  ~ScratchDir() {
    if (keep_ || detail::scratchFailed()) {
      std::fprintf(stderr, "scratch folder kept: %s\n", path_.c_str());
      return;
    }
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  ScratchDir(const ScratchDir&) = delete;
  ScratchDir& operator=(const ScratchDir&) = delete;

  [[nodiscard]] const std::filesystem::path& path() const { return path_; }
  [[nodiscard]] std::string str() const { return path_.string(); }
  /// The path of `name` inside the folder (nothing is created).
  [[nodiscard]] std::string file(const std::string& name) const { return (path_ / name).string(); }
  /// Writes `text` to `name` inside the folder (parent folders created), returns its path.
  std::string write(const std::string& name, const std::string& text) const {
    const auto p = path_ / name;
    std::filesystem::create_directories(p.parent_path());
    std::ofstream(p, std::ios::binary) << text;
    return p.string();
  }
  /// Keeps the folder after the test (for looking at its files by hand).
  void keep() { keep_ = true; }

 private:
  std::filesystem::path path_;
  bool keep_ = false;
};

namespace detail {

/// Owns the folders testScratch() made for the running test; drops them when the test ends.
class ScratchRegistry : public ::testing::EmptyTestEventListener {
 public:
  static ScratchRegistry& get() {
    static ScratchRegistry* r = [] {
      auto* reg = new ScratchRegistry;  // (owned by gtest's listener list from here on)
      ::testing::UnitTest::GetInstance()->listeners().Append(reg);
      return reg;
    }();
    return *r;
  }
  const ScratchDir& dir(const std::string& tag) {
    auto& d = dirs_[tag];
    if (!d) d = std::make_unique<ScratchDir>(tag);
    return *d;
  }
  void OnTestEnd(const ::testing::TestInfo& /*info*/) override { dirs_.clear(); }
  void OnTestSuiteEnd(const ::testing::TestSuite& /*suite*/) override { dirs_.clear(); }

 private:
  std::map<std::string, std::unique_ptr<ScratchDir>> dirs_;
};

}  // namespace detail

/// The running test's scratch folder for `tag` (one per tag), made on first use and removed when the
/// test ends (kept when it failed). For fixtures written as free functions.
inline const ScratchDir& testScratch(const std::string& tag = "") { return detail::ScratchRegistry::get().dir(tag); }

}  // namespace natlm::testsupport
