#pragma once
/// @file
/// The viewer's HTTP and WebSocket server (Boost.Beast on the viewer's one
/// Boost.Asio loop). It serves the page's files from memory, /stats.json,
/// and one WebSocket path, /ws, whose clients it hands to the Channel.
///
/// Bounded by construction: at most `max_clients` connections; a request
/// header of at most `max_header_bytes` and no body (GET and HEAD only);
/// client WebSocket messages of at most kMaxClientMessageBytes; per client
/// at most `queue_capacity` messages waiting (older frames are dropped and
/// counted, client_queue.h) and a bounded socket send buffer, so a stuck
/// browser costs a fixed amount of memory and never delays the others or
/// the DDS side. A malformed request gets 400 and the connection closed; a
/// malformed frame or message closes that WebSocket with a close code and
/// reason; nothing a client sends can end the process. A WebSocket upgrade
/// whose Origin is not the page's own host is refused (403), so another
/// site open in the browser cannot drive the replay controls.

#include <boost/asio/io_context.hpp>
#include <boost/asio/ip/tcp.hpp>
#include <cstddef>
#include <memory>
#include <set>
#include <string>

#include "tools/view/channel.h"
#include "tools/view/static_files.h"

namespace atc::view {

struct ServerLimits {
  std::size_t max_clients = 64;         // connections, HTTP and WebSocket
  std::size_t queue_capacity = 16;      // messages waiting per WebSocket client
  std::size_t max_header_bytes = 8192;  // HTTP request line and headers
  int send_buffer_bytes = 256 * 1024;   // SO_SNDBUF of every connection
  int http_timeout_s = 30;              // to read a request
};

/// Counts over the server's life, for /stats.json and the log line at exit.
struct ServerStats {
  long connections = 0;         // open now (HTTP and WebSocket)
  long websocket_clients = 0;   // open WebSocket clients now
  long websocket_total = 0;     // accepted so far
  long messages_sent = 0;
  long messages_dropped = 0;    // for want of room in a slow client's queue (clients closed; see messages_dropped())
  long refused = 0;             // over max_clients, or a foreign Origin
  long bad_requests = 0;        // malformed HTTP, answered 400
  long bad_messages = 0;        // malformed WebSocket frames or messages: closed
};

class WebSocketSession;
class HttpSession;

class ViewServer final {
 public:
  /// Listens on `endpoint` (port 0: any free one); throws
  /// boost::system::system_error naming the address if it cannot.
  ViewServer(boost::asio::io_context& io, const boost::asio::ip::tcp::endpoint& endpoint, const StaticFiles& files,
             Channel& channel, ServerLimits limits = {});
  ~ViewServer();
  ViewServer(const ViewServer&) = delete;
  ViewServer& operator=(const ViewServer&) = delete;

  boost::asio::ip::tcp::endpoint local_endpoint() const;
  const ServerStats& stats() const { return stats_; }
  /// Messages dropped for slow clients, the open ones' included.
  long messages_dropped() const;
  /// The stats with this process's peak RSS and CPU time, as JSON.
  std::string stats_json() const;
  /// Stops accepting and closes every connection; returns when all are gone
  /// (runs the loop until their handlers have finished).
  void shutdown();

 private:
  friend class WebSocketSession;
  friend class HttpSession;
  void accept();

  boost::asio::io_context& io_;
  boost::asio::ip::tcp::acceptor acceptor_;
  const StaticFiles& files_;
  Channel& channel_;
  ServerLimits limits_;
  ServerStats stats_;
  std::set<HttpSession*> http_;
  std::set<WebSocketSession*> websockets_;
  bool closing_ = false;
};

}  // namespace atc::view
