// ViewServer (view_server.hpp): Boost.Beast HTTP and WebSocket connections on one io_context thread.
#include "natlm/view/view_server.hpp"

#include <algorithm>
#include <atomic>
#include <optional>
#include <utility>
// (the standard headers Boost.Asio 1.74 assumes, first)
#include <boost/asio.hpp>
#include <boost/beast.hpp>
#include <boost/beast/websocket.hpp>
#include <deque>
#include <fstream>
#include <map>
#include <mutex>
#include <sstream>
#include <string_view>
#include <thread>
#include <vector>

namespace natlm::view {

namespace beast = boost::beast;
namespace http = beast::http;
namespace websocket = beast::websocket;
namespace net = boost::asio;
using tcp = net::ip::tcp;
namespace fs = std::filesystem;

namespace {

int hexValue(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  return -1;
}

std::string contentType(const fs::path& p) {
  const std::string e = p.extension().string();
  if (e == ".html") return "text/html; charset=utf-8";
  if (e == ".js") return "text/javascript; charset=utf-8";
  if (e == ".css") return "text/css; charset=utf-8";
  if (e == ".json") return "application/json";
  if (e == ".png") return "image/png";
  if (e == ".svg") return "image/svg+xml";
  return "application/octet-stream";
}

}  // namespace

fs::path resolveTarget(const fs::path& root, const std::string& target) {
  std::string t = target.substr(0, target.find('?'));
  if (t.empty() || t[0] != '/') return {};
  std::string decoded;
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (t[i] == '%') {
      if (i + 2 >= t.size() || hexValue(t[i + 1]) < 0 || hexValue(t[i + 2]) < 0) return {};
      decoded += static_cast<char>(hexValue(t[i + 1]) * 16 + hexValue(t[i + 2]));
      i += 2;
    } else {
      decoded += t[i];
    }
  }
  if (decoded.find('\0') != std::string::npos || decoded.find('\\') != std::string::npos) return {};
  fs::path rel;
  std::size_t start = 1;
  while (start <= decoded.size()) {
    const std::size_t end = std::min(decoded.find('/', start), decoded.size());
    const std::string seg = decoded.substr(start, end - start);
    if (seg == "..") return {};
    if (!seg.empty() && seg != ".") rel /= seg;
    start = end + 1;
  }
  std::error_code ec;
  const fs::path base = fs::canonical(root, ec);
  if (ec) return {};
  fs::path full = base / rel;
  if (fs::is_directory(full, ec)) full /= "index.html";
  const fs::path real = fs::weakly_canonical(full, ec);
  if (ec) return {};
  // Inside the folder after symbolic links are followed.
  const auto [a, b] = std::mismatch(base.begin(), base.end(), real.begin(), real.end());
  if (a != base.end()) return {};
  return real;
}

struct WsConnection;

struct ViewServer::Impl : std::enable_shared_from_this<ViewServer::Impl> {
  ServerOptions options;
  ClientMessage on_message;
  net::io_context ioc{1};
  tcp::acceptor acceptor{ioc};
  std::thread thread;
  std::vector<std::weak_ptr<WsConnection>> clients;  // I/O thread only
  std::atomic<std::uint64_t> http_requests{0}, refused_path{0}, refused_size{0}, ws_clients{0}, ws_sent{0},
      ws_dropped{0};
  std::mutex published_mutex;  // publishFile() from any thread, read on the I/O thread
  std::map<std::string, std::shared_ptr<const std::pair<std::string, std::string>>, std::less<>> published;

  /// The body and content type publishFile() put at `target` (without its query), or nullptr.
  std::shared_ptr<const std::pair<std::string, std::string>> publishedAt(std::string_view target) {
    target = target.substr(0, target.find('?'));
    std::lock_guard<std::mutex> lock(published_mutex);
    const auto it = published.find(target);
    return it == published.end() ? nullptr : it->second;
  }

  void accept();
};

struct WsConnection : std::enable_shared_from_this<WsConnection> {
  WsConnection(tcp::socket s, std::shared_ptr<ViewServer::Impl> owner)
      : ws(std::move(s)), server(std::move(owner)) {}
  websocket::stream<beast::tcp_stream> ws;
  std::shared_ptr<ViewServer::Impl> server;
  std::deque<std::shared_ptr<const std::string>> queue;
  beast::flat_buffer in;
  http::request<http::string_body> upgrade;
  bool open = false;

  void run(http::request<http::string_body> req) {
    upgrade = std::move(req);  // (async_accept reads it until it completes)
    beast::get_lowest_layer(ws).expires_never();
    ws.set_option(websocket::stream_base::timeout::suggested(beast::role_type::server));
    ws.read_message_max(4096);
    ws.async_accept(upgrade, [self = shared_from_this()](beast::error_code ec) {
      if (ec) return;
      self->open = true;
      self->server->clients.push_back(self);
      ++self->server->ws_clients;
      self->read();
    });
  }
  void read() {
    ws.async_read(in, [self = shared_from_this()](beast::error_code ec, std::size_t) {
      if (ec) return self->close();
      if (self->server->on_message) self->server->on_message(beast::buffers_to_string(self->in.data()));
      self->in.consume(self->in.size());
      self->read();
    });
  }
  void send(const std::shared_ptr<const std::string>& m) {
    if (!open) return;
    if (queue.size() >= server->options.max_queued) {
      ++server->ws_dropped;
      return;
    }
    queue.push_back(m);
    if (queue.size() == 1) write();
  }
  void write() {
    ws.text(true);
    ws.async_write(net::buffer(*queue.front()),
                   [self = shared_from_this()](beast::error_code ec, std::size_t) {
                     if (ec) return self->close();
                     ++self->server->ws_sent;
                     self->queue.pop_front();
                     if (!self->queue.empty()) self->write();
                   });
  }
  void close() {
    if (!open) return;
    open = false;
    --server->ws_clients;
    queue.clear();
  }
};

struct HttpConnection : std::enable_shared_from_this<HttpConnection> {
  HttpConnection(tcp::socket s, std::shared_ptr<ViewServer::Impl> owner)
      : stream(std::move(s)), server(std::move(owner)), buffer(server->options.max_request_bytes) {}
  beast::tcp_stream stream;
  std::shared_ptr<ViewServer::Impl> server;
  beast::flat_buffer buffer;
  std::optional<http::request_parser<http::string_body>> parser;

  void run() {
    parser.emplace();
    parser->header_limit(static_cast<std::uint32_t>(server->options.max_request_bytes));
    parser->body_limit(server->options.max_request_bytes);
    stream.expires_after(std::chrono::seconds(10));
    http::async_read(stream, buffer, *parser,
                     [self = shared_from_this()](beast::error_code ec, std::size_t) { self->onRead(ec); });
  }

  void respond(http::status status, const std::string& body, const std::string& type, bool keep_alive,
               bool head = false) {
    auto res = std::make_shared<http::response<http::string_body>>(status, 11);
    res->set(http::field::server, "natlm view");
    res->set(http::field::content_type, type);
    res->set(http::field::cache_control, "no-store");
    res->keep_alive(keep_alive);
    res->body() = body;
    res->prepare_payload();
    if (head) res->body().clear();
    http::async_write(stream, *res,
                      [self = shared_from_this(), res, keep_alive](beast::error_code ec, std::size_t) {
                        if (ec || !keep_alive) {
                          beast::error_code ignored;
                          self->stream.socket().shutdown(tcp::socket::shutdown_send, ignored);
                          return;
                        }
                        self->run();
                      });
  }

  void onRead(beast::error_code ec) {
    if (ec == http::error::body_limit || ec == http::error::header_limit ||
        ec == http::error::buffer_overflow) {
      ++server->refused_size;
      return respond(http::status::payload_too_large, "request too large\n", "text/plain", false);
    }
    if (ec) return;
    ++server->http_requests;
    http::request<http::string_body> req = parser->release();
    if (websocket::is_upgrade(req)) {
      if (req.target() != "/ws")
        return respond(http::status::not_found, "no WebSocket here\n", "text/plain", false);
      std::make_shared<WsConnection>(stream.release_socket(), server)->run(std::move(req));
      return;
    }
    if (req.method() != http::verb::get && req.method() != http::verb::head)
      return respond(http::status::method_not_allowed, "GET or HEAD only\n", "text/plain", false);
    if (const auto g = server->options.generated.find(std::string(req.target()));
        g != server->options.generated.end())
      return respond(http::status::ok, g->second.first, g->second.second, req.keep_alive(),
                     req.method() == http::verb::head);
    if (const auto p = server->publishedAt(std::string_view(req.target().data(), req.target().size())))
      return respond(http::status::ok, p->first, p->second, req.keep_alive(),
                     req.method() == http::verb::head);
    const fs::path file = resolveTarget(server->options.root, std::string(req.target()));
    if (file.empty()) {
      ++server->refused_path;
      return respond(http::status::forbidden, "outside natlm view's files\n", "text/plain", false);
    }
    std::ifstream in(file, std::ios::binary);
    std::error_code fec;
    if (!in || !fs::is_regular_file(file, fec))
      return respond(http::status::not_found, "not found\n", "text/plain", req.keep_alive());
    std::ostringstream body;
    body << in.rdbuf();
    respond(http::status::ok, body.str(), contentType(file), req.keep_alive(),
            req.method() == http::verb::head);
  }
};

void ViewServer::Impl::accept() {
  acceptor.async_accept([self = shared_from_this()](beast::error_code ec, tcp::socket s) {
    if (!self->acceptor.is_open()) return;
    if (!ec) std::make_shared<HttpConnection>(std::move(s), self)->run();
    self->accept();
  });
}

ViewServer::ViewServer(const ServerOptions& options, ClientMessage on_message)
    : impl_(std::make_shared<Impl>()) {
  impl_->options = options;
  impl_->on_message = std::move(on_message);
  std::error_code fec;
  if (!fs::is_directory(options.root, fec))
    throw std::runtime_error("natlm view: the page's folder " + options.root.string() + " does not exist");
  beast::error_code ec;
  const auto address = net::ip::make_address(options.bind, ec);
  if (ec) throw std::runtime_error("natlm view: --bind " + options.bind + ": not an IP address");
  const tcp::endpoint ep(address, options.port);
  impl_->acceptor.open(ep.protocol(), ec);
  if (!ec) impl_->acceptor.set_option(net::socket_base::reuse_address(true), ec);
  if (!ec) impl_->acceptor.bind(ep, ec);
  if (!ec) impl_->acceptor.listen(net::socket_base::max_listen_connections, ec);
  if (ec)
    throw std::runtime_error("natlm view: cannot listen on " + options.bind + ":" +
                             std::to_string(options.port) + ": " + ec.message());
  impl_->accept();
  impl_->thread = std::thread([impl = impl_] { impl->ioc.run(); });
}

ViewServer::~ViewServer() {
  net::post(impl_->ioc, [impl = impl_] {
    beast::error_code ec;
    impl->acceptor.close(ec);
    for (auto& w : impl->clients)  // (their pending reads end, and with them their hold on the server)
      if (auto c = w.lock()) beast::get_lowest_layer(c->ws).socket().close(ec);
    impl->ioc.stop();
  });
  if (impl_->thread.joinable()) impl_->thread.join();
  // The aborted operations' handlers hold the server's state (shared_from_this): run them once so
  // they let go, else the state, its io_context and those handlers keep each other alive.
  impl_->ioc.restart();
  impl_->ioc.poll();
}

unsigned short ViewServer::port() const { return impl_->acceptor.local_endpoint().port(); }

void ViewServer::publishFile(const std::string& target, std::string body, std::string content_type) {
  auto file =
      std::make_shared<const std::pair<std::string, std::string>>(std::move(body), std::move(content_type));
  std::lock_guard<std::mutex> lock(impl_->published_mutex);
  impl_->published[target] = std::move(file);
}

void ViewServer::broadcast(std::string text) {
  auto m = std::make_shared<const std::string>(std::move(text));
  net::post(impl_->ioc, [impl = impl_, m] {
    auto& c = impl->clients;
    c.erase(std::remove_if(c.begin(), c.end(),
                           [](const auto& w) {
                             auto s = w.lock();
                             return !s || !s->open;
                           }),
            c.end());
    for (auto& w : c)
      if (auto s = w.lock()) s->send(m);
  });
}

ServerStats ViewServer::stats() const {
  ServerStats s;
  s.http_requests = impl_->http_requests.load();
  s.refused_path = impl_->refused_path.load();
  s.refused_size = impl_->refused_size.load();
  s.ws_clients = impl_->ws_clients.load();
  s.ws_sent = impl_->ws_sent.load();
  s.ws_dropped = impl_->ws_dropped.load();
  return s;
}

}  // namespace natlm::view
