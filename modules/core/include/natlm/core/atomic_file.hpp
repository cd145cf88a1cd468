#pragma once
// Files written whole or not at all. Every file natlm writes goes through here: the content goes to a
// temporary file in the target's folder (".<name>.tmp-<pid>-<n><extensions>", so that the extension
// that picks a format stays last), is flushed, checked and fsync'ed, then renamed over the target. On
// any error a WriteError names the target, the temporary is removed and an old file of that name is
// left as it was.
//
// A target that exists and is not a regular file (a character device such as /dev/null or /dev/full,
// a FIFO, /dev/stdout) is written in place, since it cannot be replaced; its write errors are
// reported the same way. A symbolic link is followed: the file it points to is replaced.
#include <cstdint>
#include <ostream>
#include <streambuf>
#include <string>
#include <string_view>
#include <vector>

#include "natlm/core/error.hpp"

namespace natlm {

/// A file that could not be written; what() names it ("<path>: <what went wrong>"). An InputError:
/// the output path is one of a command's arguments.
class WriteError : public InputError {
 public:
  WriteError(const std::string& path, const std::string& message) : InputError(path, 0, "", message) {}
  [[nodiscard]] const std::string& path() const { return file(); }
};

namespace detail {
/// A stream buffer over a file descriptor that keeps the first write error (errno) it met.
class FdBuf : public std::streambuf {
 public:
  FdBuf();
  FdBuf(const FdBuf&) = delete;
  FdBuf& operator=(const FdBuf&) = delete;
  void attach(int fd) { fd_ = fd; }
  [[nodiscard]] int fd() const { return fd_; }
  /// The errno of the first failed write (0: none).
  [[nodiscard]] int error() const { return error_; }
  /// Writes what is buffered; false (error() set) on failure.
  bool drain();

 protected:
  int_type overflow(int_type ch) override;
  int sync() override;
  std::streamsize xsputn(const char* s, std::streamsize n) override;

 private:
  bool writeAll(const char* p, std::size_t n);
  char buf_[1 << 16];
  int fd_ = -1;
  int error_ = 0;
};
}  // namespace detail

/// One file being written: write to stream(), then commit(). Destroyed without commit() (an exception
/// on the way), it removes its temporary and leaves the target alone.
class AtomicFile {
 public:
  /// Opens the temporary. Throws WriteError naming `path` when it cannot be created.
  explicit AtomicFile(std::string path);
  ~AtomicFile();
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  [[nodiscard]] std::ostream& stream() { return out_; }
  /// The target as given.
  [[nodiscard]] const std::string& path() const { return path_; }
  /// The temporary beside the target, for a library that writes by file name (then checked by the
  /// caller before commit()); empty when the target is written in place (a device, a FIFO).
  [[nodiscard]] const std::string& temporary() const { return temp_; }
  /// Whether a write has failed so far (the stream's state; commit() checks it again after flushing).
  [[nodiscard]] bool failed() const { return !out_ || buf_.error() != 0; }
  /// Throws WriteError naming the target (and drops the temporary) when a write has failed so far:
  /// a long run stops at the first failure rather than at commit().
  void check();
  /// Flushes, checks, syncs and renames over the target. Throws WriteError naming the target.
  void commit();

 private:
  [[noreturn]] void fail(const std::string& what, int error);
  void closeAndDrop();
  std::string path_;   // the target as given (named in errors)
  std::string final_;  // the target, symbolic links followed
  std::string temp_;   // the temporary ("" when writing in place)
  detail::FdBuf buf_;
  std::ostream out_;
  bool done_ = false;
};

/// Writes `content` to `path` atomically (AtomicFile). Throws WriteError naming `path`.
void writeFileAtomic(const std::string& path, std::string_view content);
void writeFileAtomic(const std::string& path, const std::vector<std::uint8_t>& content);

/// A file open for appending (a log that grows during a run): every write is checked, and the first
/// failure throws WriteError naming the file (a log cannot be renamed into place while it grows).
class AppendFile {
 public:
  /// Opens (creating when missing; `truncate` empties it first). Throws WriteError naming `path`.
  explicit AppendFile(std::string path, bool truncate = false);
  ~AppendFile();
  AppendFile(const AppendFile&) = delete;
  AppendFile& operator=(const AppendFile&) = delete;
  /// Appends `text` whole (retrying short writes). Throws WriteError naming the file.
  void write(std::string_view text);
  /// fsync. Throws WriteError naming the file.
  void sync();
  [[nodiscard]] const std::string& path() const { return path_; }

 private:
  std::string path_;
  int fd_ = -1;
};

/// Refuses (InputError naming `option` and the path) an output that is the same file as one of the
/// inputs, compared by device and inode (hard links, symbolic links, "./x" and "x" alike) and, for
/// paths that do not exist yet, by their normal form.
void refuseOutputOverInput(const std::string& output, const std::vector<std::string>& inputs,
                           const std::string& option);

}  // namespace natlm
