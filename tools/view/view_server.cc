#include "tools/view/view_server.h"

#include <sys/resource.h>
#include <unistd.h>

#include <boost/asio/socket_base.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/http.hpp>
#include <boost/beast/websocket.hpp>
#include <chrono>
#include <fstream>
#include <nlohmann/json.hpp>
#include <optional>

namespace atc::view {

namespace asio = boost::asio;
namespace beast = boost::beast;
namespace http = beast::http;
namespace websocket = beast::websocket;
using tcp = asio::ip::tcp;

namespace {

constexpr const char* kServerName = "atc_view";
// The page loads nothing from elsewhere and talks only to its own host.
constexpr const char* kContentSecurityPolicy =
    "default-src 'self'; connect-src 'self'; img-src 'self' data:; style-src 'self'; script-src 'self'; "
    "frame-ancestors 'none'";

}  // namespace

/// One WebSocket client: reads its controls, writes its queue.
class WebSocketSession final : public Client, public std::enable_shared_from_this<WebSocketSession> {
 public:
  WebSocketSession(tcp::socket socket, ViewServer& server)
      : ws_(std::move(socket)), server_(server), queue_(server.limits_.queue_capacity) {
    server_.websockets_.insert(this);
    ++server_.stats_.connections;
  }
  ~WebSocketSession() override {
    if (attached_) server_.channel_.detach(*this);
    if (counted_) --server_.stats_.websocket_clients;
    server_.stats_.messages_dropped += queue_.dropped();
    --server_.stats_.connections;
    server_.websockets_.erase(this);
  }

  void start(http::request<http::empty_body> request) {
    ws_.set_option(websocket::stream_base::timeout::suggested(beast::role_type::server));
    ws_.set_option(websocket::stream_base::decorator(
        [](websocket::response_type& r) { r.set(http::field::server, kServerName); }));
    ws_.read_message_max(kMaxClientMessageBytes);
    ws_.async_accept(request, [self = shared_from_this()](beast::error_code ec) { self->on_accept(ec); });
  }

  void send(Message m, bool droppable) override {
    if (closing_) return;
    queue_.push(std::move(m), droppable);
    if (!writing_) write_next();
  }

  long dropped() const { return queue_.dropped(); }

  /// Ends the connection at once (server shutdown).
  void abort() {
    closing_ = true;
    beast::error_code ignored;
    beast::get_lowest_layer(ws_).socket().close(ignored);
  }

 private:
  void on_accept(beast::error_code ec) {
    if (ec) return;  // a failed handshake: nothing to say to it
    ++server_.stats_.websocket_clients;
    ++server_.stats_.websocket_total;
    counted_ = true;
    attached_ = true;
    server_.channel_.attach(*this);
    read();
  }

  void read() {
    ws_.async_read(buffer_, [self = shared_from_this()](beast::error_code ec, std::size_t) { self->on_read(ec); });
  }

  void on_read(beast::error_code ec) {
    if (ec) {
      // Beast has already answered a protocol error or an oversized message
      // with its close code; a closed or timed-out peer needs nothing.
      if (ec == websocket::condition::protocol_violation || ec == websocket::error::message_too_big) {
        ++server_.stats_.bad_messages;
      }
      leave();
      return;
    }
    if (!ws_.got_text()) {
      refuse(websocket::close_code::unknown_data, "binary messages are not accepted");
      return;
    }
    const std::string text = beast::buffers_to_string(buffer_.data());
    buffer_.consume(buffer_.size());
    std::string error;
    const std::optional<Control> c = parse_control(text, error);
    if (!c) {
      refuse(websocket::close_code::policy_error, error);
      return;
    }
    if (std::string why = server_.channel_.control(*this, *c); !why.empty()) {
      refuse(websocket::close_code::policy_error, why);
      return;
    }
    read();
  }

  void refuse(websocket::close_code code, std::string reason) {
    ++server_.stats_.bad_messages;
    leave();
    closing_ = true;
    // A close reason is at most 123 bytes (RFC 6455 5.5).
    if (reason.size() > 123) reason.resize(123);
    ws_.async_close(websocket::close_reason(code, reason), [self = shared_from_this()](beast::error_code) {});
  }

  /// Stops the channel's messages to this client.
  void leave() {
    if (attached_) server_.channel_.detach(*this);
    attached_ = false;
  }

  void write_next() {
    // The message in flight is held here, out of the queue, so that a drop
    // never frees a buffer being written.
    writing_ = queue_.front();
    queue_.pop();
    ws_.text(true);
    ws_.async_write(asio::buffer(*writing_),
                    [self = shared_from_this()](beast::error_code ec, std::size_t) { self->on_write(ec); });
  }

  void on_write(beast::error_code ec) {
    writing_.reset();
    if (ec) {
      leave();
      closing_ = true;
      return;
    }
    ++server_.stats_.messages_sent;
    if (!closing_ && !queue_.empty()) write_next();
  }

  websocket::stream<beast::tcp_stream> ws_;
  ViewServer& server_;
  beast::flat_buffer buffer_;
  ClientQueue queue_;
  Message writing_;
  bool attached_ = false;
  bool counted_ = false;
  bool closing_ = false;
};

/// One HTTP connection: the page's files, /stats.json, or the upgrade to /ws.
class HttpSession final : public std::enable_shared_from_this<HttpSession> {
 public:
  HttpSession(tcp::socket socket, ViewServer& server) : stream_(std::move(socket)), server_(server) {
    server_.http_.insert(this);
    ++server_.stats_.connections;
  }
  ~HttpSession() {
    --server_.stats_.connections;
    server_.http_.erase(this);
  }

  void start() { read(); }
  void abort() {
    beast::error_code ignored;
    stream_.socket().close(ignored);
  }

 private:
  void read() {
    parser_.emplace();
    parser_->header_limit(static_cast<std::uint32_t>(server_.limits_.max_header_bytes));
    parser_->body_limit(0);
    stream_.expires_after(std::chrono::seconds(server_.limits_.http_timeout_s));
    http::async_read(stream_, buffer_, *parser_,
                     [self = shared_from_this()](beast::error_code ec, std::size_t) { self->on_read(ec); });
  }

  void on_read(beast::error_code ec) {
    if (ec == http::error::end_of_stream || ec == asio::error::operation_aborted || ec == beast::error::timeout ||
        ec == asio::error::connection_reset || ec == asio::error::eof) {
      close();
      return;
    }
    if (ec) {
      ++server_.stats_.bad_requests;
      respond(http::status::bad_request, "text/plain", "bad request: " + ec.message() + "\n", false);
      return;
    }
    http::request<http::empty_body> req = parser_->release();
    if (websocket::is_upgrade(req)) {
      upgrade(std::move(req));
      return;
    }
    const bool keep = req.keep_alive();
    if (req.method() != http::verb::get && req.method() != http::verb::head) {
      respond(http::status::method_not_allowed, "text/plain", "only GET and HEAD\n", false);
      return;
    }
    const std::string target(req.target());
    head_only_ = req.method() == http::verb::head;
    if (target == "/stats.json") {
      respond(http::status::ok, "application/json", server_.stats_json() + "\n", keep);
    } else if (const StaticFile* f = server_.files_.find(target)) {
      respond(http::status::ok, f->content_type, f->body, keep);
    } else {
      respond(http::status::not_found, "text/plain", "not found\n", keep);
    }
  }

  void upgrade(http::request<http::empty_body> req) {
    const std::string target(req.target());
    if (target.substr(0, target.find('?')) != "/ws") {
      respond(http::status::not_found, "text/plain", "WebSocket only at /ws\n", false);
      return;
    }
    const auto origin = req.find(http::field::origin);
    const auto host = req.find(http::field::host);
    if (origin != req.end() && (host == req.end() || origin->value() != "http://" + std::string(host->value()))) {
      ++server_.stats_.refused;
      respond(http::status::forbidden, "text/plain", "WebSocket from another origin refused\n", false);
      return;
    }
    if (server_.websockets_.size() >= server_.limits_.max_clients) {
      ++server_.stats_.refused;
      respond(http::status::service_unavailable, "text/plain", "too many clients\n", false);
      return;
    }
    stream_.expires_never();  // the WebSocket's own timeouts take over
    auto ws = std::make_shared<WebSocketSession>(stream_.release_socket(), server_);
    ws->start(std::move(req));
  }

  void respond(http::status status, const std::string& type, std::string body, bool keep_alive) {
    auto res = std::make_shared<http::response<http::string_body>>(status, 11);
    res->set(http::field::server, kServerName);
    res->set(http::field::content_type, type);
    res->set(http::field::cache_control, "no-store");
    res->set("X-Content-Type-Options", "nosniff");
    res->set("Content-Security-Policy", kContentSecurityPolicy);
    res->keep_alive(keep_alive);
    res->body() = std::move(body);
    res->prepare_payload();
    if (head_only_) res->body().clear();  // Content-Length stays that of the GET
    head_only_ = false;
    http::async_write(stream_, *res, [self = shared_from_this(), res, keep_alive](beast::error_code ec, std::size_t) {
      if (ec || !keep_alive) {
        self->close();
        return;
      }
      self->read();
    });
  }

  void close() {
    beast::error_code ignored;
    stream_.socket().shutdown(tcp::socket::shutdown_send, ignored);
    stream_.socket().close(ignored);
  }

  beast::tcp_stream stream_;
  ViewServer& server_;
  beast::flat_buffer buffer_{8192};
  std::optional<http::request_parser<http::empty_body>> parser_;
  bool head_only_ = false;
};

ViewServer::ViewServer(asio::io_context& io, const tcp::endpoint& endpoint, const StaticFiles& files, Channel& channel,
                       ServerLimits limits)
    : io_(io), acceptor_(io), files_(files), channel_(channel), limits_(limits) {
  acceptor_.open(endpoint.protocol());
  acceptor_.set_option(asio::socket_base::reuse_address(true));
  acceptor_.bind(endpoint);
  acceptor_.listen(asio::socket_base::max_listen_connections);
  accept();
}

ViewServer::~ViewServer() { shutdown(); }

tcp::endpoint ViewServer::local_endpoint() const { return acceptor_.local_endpoint(); }

void ViewServer::accept() {
  acceptor_.async_accept([this](beast::error_code ec, tcp::socket socket) {
    if (ec) {
      if (!closing_ && ec != asio::error::operation_aborted) accept();  // EMFILE and the like: keep serving
      return;
    }
    if (static_cast<std::size_t>(stats_.connections) >= limits_.max_clients) {
      ++stats_.refused;
      beast::error_code ignored;
      socket.close(ignored);
    } else {
      beast::error_code ignored;
      socket.set_option(asio::socket_base::send_buffer_size(limits_.send_buffer_bytes), ignored);
      socket.set_option(tcp::no_delay(true), ignored);
      std::make_shared<HttpSession>(std::move(socket), *this)->start();
    }
    accept();
  });
}

std::string ViewServer::stats_json() const {
  rusage u{};
  ::getrusage(RUSAGE_SELF, &u);
  long rss_pages = 0;
  {
    std::ifstream statm("/proc/self/statm");
    long size = 0;
    statm >> size >> rss_pages;
  }
  const double cpu_s = static_cast<double>(u.ru_utime.tv_sec + u.ru_stime.tv_sec) +
                       static_cast<double>(u.ru_utime.tv_usec + u.ru_stime.tv_usec) * 1e-6;
  const nlohmann::json j = {{"pid", ::getpid()},
                            {"connections", stats_.connections},
                            {"websocket_clients", stats_.websocket_clients},
                            {"websocket_total", stats_.websocket_total},
                            {"messages_sent", stats_.messages_sent},
                            {"messages_dropped", messages_dropped()},
                            {"refused", stats_.refused},
                            {"bad_requests", stats_.bad_requests},
                            {"bad_messages", stats_.bad_messages},
                            {"rss_kb", rss_pages * (::sysconf(_SC_PAGESIZE) / 1024)},
                            {"max_rss_kb", u.ru_maxrss},
                            {"cpu_s", cpu_s}};
  return j.dump();
}

long ViewServer::messages_dropped() const {
  long n = stats_.messages_dropped;
  for (const WebSocketSession* s : websockets_) n += s->dropped();
  return n;
}

void ViewServer::shutdown() {
  if (!closing_) {
    closing_ = true;
    beast::error_code ignored;
    acceptor_.close(ignored);
  }
  for (HttpSession* s : http_) s->abort();
  for (WebSocketSession* s : websockets_) s->abort();
  // Their handlers end with operation_aborted and release the sessions.
  while (stats_.connections > 0) {
    if (io_.run_one_for(std::chrono::milliseconds(200)) == 0) {
      if (io_.stopped()) io_.restart();
      else break;
    }
  }
}

}  // namespace atc::view
