#pragma once
/// @file
/// The replay view: every page plays the run on its own (play, pause,
/// speed, seek to any step of any simulation), from frames serialized once
/// at start. A playing page advances one step every decision interval /
/// speed on an Asio timer of the viewer's loop; at the end of a simulation
/// it goes on with the next one, and stops after the last.

#include <boost/asio/io_context.hpp>
#include <boost/asio/steady_timer.hpp>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "tools/view/channel.h"
#include "tools/view/replay_run.h"

namespace atc::view {

class ReplayChannel final : public Channel {
 public:
  /// The speed a page starts at: simulated seconds per wall second.
  static constexpr double kDefaultSpeed = 20.0;

  ReplayChannel(boost::asio::io_context& io, const std::string& hello, const ReplayRun& run);
  ~ReplayChannel() override;

  void attach(Client& c) override;
  void detach(Client& c) override;
  std::string control(Client& c, const Control& m) override;

 private:
  struct Player {
    Client* client;
    boost::asio::steady_timer timer;
    bool playing = true;
    double speed = kDefaultSpeed;
    std::size_t sim = 0;  // index into sims_
    std::int64_t step = 0;
    bool alive = true;
    Player(Client* c, boost::asio::io_context& io) : client(c), timer(io) {}
  };
  struct Sim {
    int index;
    std::int64_t first_step;
    std::vector<Message> frames;
  };

  void show(Player& p);
  void schedule(const std::shared_ptr<Player>& p);

  boost::asio::io_context& io_;
  Message hello_;
  double decision_interval_s_;
  std::vector<Sim> sims_;
  std::map<Client*, std::shared_ptr<Player>> players_;
};

}  // namespace atc::view
