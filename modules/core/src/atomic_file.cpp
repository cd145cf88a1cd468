#include "natlm/core/atomic_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>

#include "natlm/core/error.hpp"

namespace fs = std::filesystem;

namespace natlm {
namespace {

std::string errnoText(int e) { return e != 0 ? std::string(": ") + std::strerror(e) : std::string(); }

/// ".<name before its first dot>.tmp-<pid>-<n><the rest of the name>" beside `target`.
std::string temporaryFor(const fs::path& target) {
  static std::atomic<unsigned> counter{0};
  const std::string name = target.filename().string();
  const auto dot = name.find('.', 1);
  const std::string head = dot == std::string::npos ? name : name.substr(0, dot);
  const std::string tail = dot == std::string::npos ? std::string() : name.substr(dot);
  const std::string temp =
      "." + head + ".tmp-" + std::to_string(::getpid()) + "-" + std::to_string(counter.fetch_add(1)) + tail;
  return (target.parent_path() / temp).string();
}

void syncPath(const std::string& path, int flags) {
  const int fd = ::open(path.c_str(), flags | O_CLOEXEC);
  if (fd < 0) return;
  (void)::fsync(fd);  // (a folder's fsync may be refused by some filesystems: not an error)
  ::close(fd);
}

}  // namespace

namespace detail {

FdBuf::FdBuf() { setp(buf_, buf_ + sizeof buf_); }

bool FdBuf::writeAll(const char* p, std::size_t n) {
  while (n > 0 && error_ == 0) {
    const ssize_t w = ::write(fd_, p, n);
    if (w < 0 && errno == EINTR) continue;
    if (w <= 0) {
      error_ = w < 0 ? errno : EIO;
      break;
    }
    p += w;
    n -= static_cast<std::size_t>(w);
  }
  return error_ == 0;
}

bool FdBuf::drain() {
  const auto n = static_cast<std::size_t>(pptr() - pbase());
  setp(buf_, buf_ + sizeof buf_);
  return writeAll(buf_, n);
}

FdBuf::int_type FdBuf::overflow(int_type ch) {
  if (!drain()) return traits_type::eof();
  if (!traits_type::eq_int_type(ch, traits_type::eof())) {
    *pptr() = traits_type::to_char_type(ch);
    pbump(1);
  }
  return traits_type::not_eof(ch);
}

int FdBuf::sync() { return drain() ? 0 : -1; }

std::streamsize FdBuf::xsputn(const char* s, std::streamsize n) {
  const auto room = epptr() - pptr();
  if (n <= room) {
    std::memcpy(pptr(), s, static_cast<std::size_t>(n));
    pbump(static_cast<int>(n));
    return n;
  }
  if (!drain() || !writeAll(s, static_cast<std::size_t>(n))) return 0;
  return n;
}

}  // namespace detail

AtomicFile::AtomicFile(std::string path) : path_(std::move(path)), out_(&buf_) {
  if (path_.empty()) throw WriteError(path_, "empty output path");
  std::error_code ec;
  fs::path target(path_);
  if (fs::is_symlink(fs::symlink_status(target, ec))) {
    const fs::path resolved = fs::canonical(target, ec);
    if (!ec) target = resolved;
  }
  final_ = target.string();
  const fs::file_status st = fs::status(target, ec);
  if (fs::is_directory(st)) throw WriteError(path_, "is a folder, not a file");
  const bool in_place = !ec && fs::exists(st) && !fs::is_regular_file(st);
  int mode = 0666;  // (a new file: narrowed by the umask)
  bool keep_mode = false;
  if (!in_place) {
    temp_ = temporaryFor(target);
    struct stat old {};
    keep_mode = ::stat(final_.c_str(), &old) == 0;
    if (keep_mode) mode = static_cast<int>(old.st_mode & 07777);
  }
  const int fd = in_place ? ::open(final_.c_str(), O_WRONLY | O_CLOEXEC | O_NOCTTY)
                          : ::open(temp_.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, mode);
  if (fd < 0) {
    const int e = errno;
    temp_.clear();  // (nothing was created)
    throw WriteError(path_, "cannot write (does the folder exist and is it writable?)" + errnoText(e));
  }
  if (keep_mode) (void)::fchmod(fd, static_cast<mode_t>(mode));  // (an old file's mode, umask or not)
  buf_.attach(fd);
}

AtomicFile::~AtomicFile() {
  if (!done_) closeAndDrop();
}

void AtomicFile::closeAndDrop() {
  if (buf_.fd() >= 0) ::close(buf_.fd());
  buf_.attach(-1);
  if (!temp_.empty()) std::remove(temp_.c_str());
  done_ = true;
}

void AtomicFile::fail(const std::string& what, int error) {
  closeAndDrop();
  throw WriteError(path_, what + errnoText(error));
}

void AtomicFile::check() {
  if (done_) throw WriteError(path_, "already written");
  if (failed()) fail("write failed", buf_.error());
}

void AtomicFile::commit() {
  if (done_) throw WriteError(path_, "written twice");
  if (!buf_.drain() || !out_) fail("write failed", buf_.error());
  const int fd = buf_.fd();
  const bool regular = !temp_.empty();
  if (regular && ::fsync(fd) != 0) fail("fsync failed", errno);
  buf_.attach(-1);
  if (::close(fd) != 0 && errno != EINTR) {
    const int e = errno;
    buf_.attach(-1);
    if (!temp_.empty()) std::remove(temp_.c_str());
    done_ = true;
    throw WriteError(path_, "write failed on close" + errnoText(e));
  }
  if (!regular) {
    done_ = true;
    return;
  }
  if (std::rename(temp_.c_str(), final_.c_str()) != 0) fail("cannot rename " + temp_ + " over it", errno);
  done_ = true;
  const fs::path parent = fs::path(final_).parent_path();
  syncPath(parent.empty() ? std::string(".") : parent.string(), O_RDONLY | O_DIRECTORY);
}

void writeFileAtomic(const std::string& path, std::string_view content) {
  AtomicFile f(path);
  f.stream().write(content.data(), static_cast<std::streamsize>(content.size()));
  f.commit();
}

void writeFileAtomic(const std::string& path, const std::vector<std::uint8_t>& content) {
  writeFileAtomic(path, std::string_view(reinterpret_cast<const char*>(content.data()), content.size()));
}

AppendFile::AppendFile(std::string path, bool truncate) : path_(std::move(path)) {
  errno = 0;
  fd_ = ::open(path_.c_str(), O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC | (truncate ? O_TRUNC : 0), 0666);
  if (fd_ < 0) throw WriteError(path_, "cannot open for writing" + errnoText(errno));
}

AppendFile::~AppendFile() {
  if (fd_ >= 0) ::close(fd_);
}

void AppendFile::write(std::string_view text) {
  std::size_t done = 0;
  while (done < text.size()) {
    const ssize_t n = ::write(fd_, text.data() + done, text.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) throw WriteError(path_, "write failed (disk full?)" + errnoText(n < 0 ? errno : 0));
    done += static_cast<std::size_t>(n);
  }
}

void AppendFile::sync() {
  if (::fsync(fd_) != 0 && errno != EINVAL && errno != EROFS)  // (a device or pipe cannot be synced)
    throw WriteError(path_, "fsync failed" + errnoText(errno));
}

void refuseOutputOverInput(const std::string& output, const std::vector<std::string>& inputs,
                           const std::string& option) {
  std::error_code ec;
  const fs::file_status ost = fs::status(output, ec);
  if (!ec && fs::exists(ost) && !fs::is_regular_file(ost) && !fs::is_directory(ost))
    return;  // (a device or a pipe: writing it replaces no input)
  const fs::path out_norm = fs::weakly_canonical(fs::absolute(output, ec), ec);
  for (const auto& in : inputs) {
    if (in.empty()) continue;
    std::error_code e1;
    bool same = fs::exists(output, e1) && fs::exists(in, e1) && fs::equivalent(output, in, e1) && !e1;
    if (!same) {
      std::error_code e2;
      const fs::path in_norm = fs::weakly_canonical(fs::absolute(in, e2), e2);
      same = !e2 && !ec && in_norm == out_norm;
    }
    if (same)
      throw InputError(output, 0, option,
                       "is an input of this command (" + in + "): refusing to overwrite it");
  }
}

}  // namespace natlm
