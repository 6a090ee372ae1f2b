#pragma once
/// @file
/// The live side of atc_view: a DDS participant of the run that reads
/// atc/radar_sweep (every aircraft's report of a step in one sample, so a
/// frame is whole: no reassembly of atc/aircraft_state's per-aircraft
/// samples; a report's acceleration shows the advisory in effect: slowing,
/// holding, speeding up), atc/separation_event and atc/aircraft_lifecycle (losses and exits), and
/// turns each sweep into a SceneFrame.
///
/// The sweep reader keeps only the last few samples: a slow viewer loses
/// old sweeps, it never holds up the simulator's writers
/// (reliable keep-last writers do not wait for a keep-last reader). The
/// Fast DDS listener only wakes the event loop; drain() takes the samples
/// on the loop's thread.
///
/// A simulation is told apart by its run_id; `sim` in a frame counts the
/// simulations this viewer has seen (started with the run by supervisor
/// --view, that is the run's simulation index).

#include <cstdint>
#include <deque>
#include <functional>
#include <map>
#include <memory>

#include "airspace_sim/sector/sector.h"
#include "idl/wire/node.h"
#include "idl/wire/reader_events.h"
#include "tools/view/scene.h"

namespace atc::view {

class LiveFeed final {
 public:
  using FrameSink = std::function<void(const SceneFrame&)>;

  /// Creates the readers on `node` and has `events` watch them.
  LiveFeed(wire::Node& node, wire::ReaderEvents& events, std::shared_ptr<const Sector> sector, FrameSink on_frame);

  /// Takes what arrived; calls the sink once per new sweep, in order.
  void drain();

  long sweeps() const { return sweeps_; }
  long simulations() const { return next_index_; }
  /// Reports not drawn because they failed the wire checks (sample_checks.h).
  long rejected() const { return rejected_; }

 private:
  struct SimState {
    int index = 0;
    std::vector<ShownLoss> losses;
    int exits = 0;
    std::int64_t last_step = -1;
  };
  SimState& sim(std::uint64_t run_id);
  void on_loss(const msg::SeparationEvent& e);
  void on_lifecycle(const msg::AircraftLifecycle& e);
  void on_sweep(const msg::RadarSweep& s);

  std::shared_ptr<const Sector> sector_;
  FrameSink on_frame_;
  wire::Reader<msg::RadarSweep> sweeps_reader_;
  wire::Reader<msg::SeparationEvent> separation_;
  wire::Reader<msg::AircraftLifecycle> lifecycle_;
  std::map<std::uint64_t, SimState> sims_;  // the last few runs
  /// Events of a run whose first sweep has not come yet (bounded).
  std::deque<std::pair<std::uint64_t, std::function<void(SimState&)>>> pending_;
  int next_index_ = 0;
  long sweeps_ = 0;
  long rejected_ = 0;
};

}  // namespace atc::view
