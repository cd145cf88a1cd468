#pragma once
// ViewServer: natlm view's web server (Boost.Beast, one I/O thread): static files from one folder
// over HTTP GET/HEAD and a WebSocket at /ws that every message broadcast() is sent to. Bound to
// 127.0.0.1 unless the options say otherwise.
//
// Refused: a path that leaves the folder (a ".." segment, an encoded one, a symbolic link pointing
// out, a backslash or NUL) with 403; a request whose header or body is larger than
// max_request_bytes with 413 (and the connection closed); a method other than GET or HEAD with 405.
// A WebSocket client that does not keep up has its oldest-first queue capped at max_queued and
// further messages dropped and counted (the viewer is best effort: it never slows its sources).
#include <cstdint>
#include <filesystem>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <utility>

namespace natlm::view {

struct ServerOptions {
  std::string bind = "127.0.0.1";
  unsigned short port = 0;               ///< 0: a free port (port() tells which)
  std::filesystem::path root;            ///< the static files
  std::size_t max_request_bytes = 8192;  ///< header (and body) limit of one request
  std::size_t max_queued = 64;           ///< messages waiting per WebSocket client before drops
  /// Files the command made (request target -> body, content type), served before the folder's:
  /// natlm view --ring puts the ring's panorama at /ring.png.
  std::map<std::string, std::pair<std::string, std::string>> generated;
};

struct ServerStats {
  std::uint64_t http_requests = 0;
  std::uint64_t refused_path = 0;  ///< 403: outside the folder
  std::uint64_t refused_size = 0;  ///< 413: header or body too large
  std::uint64_t ws_clients = 0;    ///< connected now
  std::uint64_t ws_sent = 0;
  std::uint64_t ws_dropped = 0;  ///< messages a slow client did not get
};

class ViewServer {
 public:
  /// Runs on the I/O thread with each text message a client sends (at most 4 KiB).
  using ClientMessage = std::function<void(const std::string&)>;
  /// Binds and starts serving; throws std::runtime_error naming the address or folder that failed.
  explicit ViewServer(const ServerOptions& options, ClientMessage on_message = {});
  ~ViewServer();
  ViewServer(const ViewServer&) = delete;
  ViewServer& operator=(const ViewServer&) = delete;

  [[nodiscard]] unsigned short port() const;
  /// From any thread: `text` to every connected WebSocket client.
  void broadcast(std::string text);
  /// From any thread: serves `body` at `target` (e.g. "/camera/41_1.jpg"; a query string in a request
  /// is ignored) from now on, before the folder's files, replacing what was there.
  void publishFile(const std::string& target, std::string body, std::string content_type);
  [[nodiscard]] ServerStats stats() const;

  struct Impl;

 private:
  std::shared_ptr<Impl> impl_;
};

/// The file `target` (an HTTP request target) names inside `root`, or an empty path when it leaves
/// `root` or is malformed. "/" and folder targets name their index.html. Exposed for tests.
std::filesystem::path resolveTarget(const std::filesystem::path& root, const std::string& target);

}  // namespace natlm::view
