#include "tools/view/replay_channel.h"

#include <algorithm>
#include <chrono>

namespace atc::view {

ReplayChannel::ReplayChannel(boost::asio::io_context& io, const std::string& hello, const ReplayRun& run)
    : io_(io), hello_(std::make_shared<const std::string>(hello)), decision_interval_s_(run.sector->decision_interval_s()) {
  for (const ReplaySimulation& s : run.simulations) {
    Sim sim{s.sim, s.first_step, {}};
    for (const SceneFrame& f : s.frames) sim.frames.push_back(std::make_shared<const std::string>(frame_message(f)));
    sims_.push_back(std::move(sim));
  }
}

ReplayChannel::~ReplayChannel() {
  for (auto& [c, p] : players_) {
    p->alive = false;
    p->timer.cancel();
  }
}

void ReplayChannel::attach(Client& c) {
  auto p = std::make_shared<Player>(&c, io_);
  p->step = sims_.front().first_step;
  players_[&c] = p;
  c.send(hello_, /*droppable=*/false);
  show(*p);
  schedule(p);
}

void ReplayChannel::detach(Client& c) {
  const auto it = players_.find(&c);
  if (it == players_.end()) return;
  it->second->alive = false;  // its timer's handler may still be queued
  it->second->timer.cancel();
  players_.erase(it);
}

std::string ReplayChannel::control(Client& c, const Control& m) {
  const auto it = players_.find(&c);
  if (it == players_.end()) return "not attached";
  const std::shared_ptr<Player>& p = it->second;
  switch (m.action) {
    case Control::Action::kPlay:
      // Play at the end of the last simulation starts it again.
      if (p->sim + 1 == sims_.size() &&
          p->step == sims_[p->sim].first_step + static_cast<std::int64_t>(sims_[p->sim].frames.size()) - 1) {
        p->step = sims_[p->sim].first_step;
      }
      p->playing = true;
      break;
    case Control::Action::kPause: p->playing = false; break;
    case Control::Action::kSpeed: p->speed = m.speed; break;
    case Control::Action::kSeek: {
      const auto s = std::find_if(sims_.begin(), sims_.end(), [&](const Sim& x) { return x.index == m.sim; });
      if (s == sims_.end()) return "seek: the run has no simulation " + std::to_string(m.sim);
      p->sim = static_cast<std::size_t>(s - sims_.begin());
      // A step outside the simulation goes to its nearest end, as a slider would.
      p->step = std::clamp(m.step, s->first_step, s->first_step + static_cast<std::int64_t>(s->frames.size()) - 1);
      break;
    }
  }
  show(*p);
  schedule(p);
  return {};
}

void ReplayChannel::show(Player& p) {
  const Sim& s = sims_[p.sim];
  p.client->send(s.frames[static_cast<std::size_t>(p.step - s.first_step)]);
  p.client->send(std::make_shared<const std::string>(replay_state_message(p.playing, p.speed, s.index, p.step)));
}

void ReplayChannel::schedule(const std::shared_ptr<Player>& p) {
  p->timer.cancel();
  if (!p->playing) return;
  const auto interval = std::chrono::duration<double>(decision_interval_s_ / p->speed);
  p->timer.expires_after(std::chrono::duration_cast<std::chrono::steady_clock::duration>(interval));
  p->timer.async_wait([this, p](const boost::system::error_code& ec) {
    if (ec || !p->alive || !p->playing) return;
    const Sim& s = sims_[p->sim];
    if (p->step < s.first_step + static_cast<std::int64_t>(s.frames.size()) - 1) {
      ++p->step;
    } else if (p->sim + 1 < sims_.size()) {
      ++p->sim;
      p->step = sims_[p->sim].first_step;
    } else {
      p->playing = false;  // the end of the run
    }
    show(*p);
    schedule(p);
  });
}

}  // namespace atc::view
