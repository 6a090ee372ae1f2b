#pragma once
/// @file
/// The live view: every page sees the same newest sweep. A frame is
/// serialized once and queued to every client (a slow one drops older
/// frames, client_queue.h); a page that connects gets the hello and the
/// newest frame. The live view takes no commands.

#include <set>
#include <string>

#include "tools/view/channel.h"

namespace atc::view {

class LiveChannel final : public Channel {
 public:
  explicit LiveChannel(const std::string& hello) : hello_(std::make_shared<const std::string>(hello)) {}

  void publish(const SceneFrame& frame) {
    last_ = std::make_shared<const std::string>(frame_message(frame));
    ++frames_;
    for (Client* c : clients_) c->send(last_);
  }
  long frames() const { return frames_; }

  void attach(Client& c) override {
    clients_.insert(&c);
    c.send(hello_, /*droppable=*/false);
    if (last_) c.send(last_);
  }
  void detach(Client& c) override { clients_.erase(&c); }
  std::string control(Client&, const Control&) override {
    return "the live view takes no commands (replay controls are for atc_view --replay)";
  }

 private:
  Message hello_;
  Message last_;
  std::set<Client*> clients_;
  long frames_ = 0;
};

}  // namespace atc::view
