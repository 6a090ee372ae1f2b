#pragma once
/// @file
/// What a WebSocket client of atc_view is connected to: the live feed
/// (live_channel.h) or a replay (replay_channel.h). The server hands every
/// client to the channel, which sends it the hello and then frames, and
/// passes the client's validated controls on. Everything runs on the
/// viewer's one event loop thread.

#include <string>

#include "tools/view/client_queue.h"
#include "tools/view/protocol.h"

namespace atc::view {

/// One connected page, as a channel sees it.
class Client {
 public:
  virtual ~Client() = default;
  /// Queues a message for this page (bounded: may drop older ones).
  virtual void send(Message m, bool droppable = true) = 0;
};

class Channel {
 public:
  virtual ~Channel() = default;
  /// A page connected: send it the hello and what it should see now.
  virtual void attach(Client& c) = 0;
  /// The page is gone (the client object is about to be destroyed).
  virtual void detach(Client& c) = 0;
  /// A validated control; returns "" or why it is refused (the connection is then closed).
  virtual std::string control(Client& c, const Control& m) = 0;
};

}  // namespace atc::view
