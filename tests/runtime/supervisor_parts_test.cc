#include <gtest/gtest.h>

#include <signal.h>
#include <unistd.h>

#include <cstdio>
#include <string>

#include "airspace_sim/episode/episode.h"
#include "airspace_sim/policy/baseline_policies.h"
#include "idl/wire/mapping.h"
#include "supervisor/process/child_process.h"
#include "supervisor/lan/host_directory.h"
#include "supervisor/launch_plan.h"
#include "airspace_sim/traffic/spawn_schedule.h"
#include "supervisor/result_collector.h"
#include "../core/test_sectors.h"
#include "../idl/sweeps.h"

namespace atc {
namespace {

TEST(LaunchPlan, StartsTheFirstAircraftAtOnceAndOthersAheadOfTheirSpawn) {
  std::vector<SpawnEvent> schedule{{0, 0, 0}, {0, 1, 1}, {200, 0, 2}, {400, 1, 3}, {1000, 0, 4}};
  LaunchPlan plan(schedule, 12.0, 2.0, 2);
  EXPECT_EQ(plan.due(0.0, 0), (std::vector<AircraftId>{0, 1}));
  // Simulated time runs 10 s per wall second: 2 s ahead = 20 s of sim time.
  plan.observe_clock(0.0, 0.0);
  plan.observe_clock(12.0, 1.2);
  EXPECT_NEAR(plan.rate(), 10.0, 1e-9);
  EXPECT_TRUE(plan.due(12.0, 0).empty());
  EXPECT_EQ(plan.due(181.0, 0), std::vector<AircraftId>{2});
  // Fast lockstep: rate 1000 would reach everything, but only 2 may wait.
  plan.observe_clock(1212.0, 2.4);
  plan.observe_clock(2412.0, 3.6);
  EXPECT_EQ(plan.due(200.0, 1), std::vector<AircraftId>{3});
  EXPECT_TRUE(plan.due(200.0, 2).empty());
  EXPECT_EQ(plan.due(400.0, 0), std::vector<AircraftId>{4});
  EXPECT_TRUE(plan.all_launched());
}

// A world's lifecycle and separation events, turned into samples, give the
// collector exactly the in-process result.
// The clock sample that ends run `run_id` where `world` ended.
msg::SimClock final_clock_of(const World& world, std::uint64_t run_id) {
  msg::SimClock c;
  c.run_id(run_id);
  c.step(world.step());
  c.t_s(world.t_s());
  c.phase(msg::RunPhase::RUN_FINISHED);
  return c;
}

TEST(ResultCollector, EventsFromTheWireRebuildTheInProcessResult) {
  auto sector = testing::shipped("B");
  HoldPolicy hold;
  const SimulationResult direct = run_simulation(sector, 11, 0, hold, EpisodeConfig{});
  ASSERT_GT(direct.los_events, 0);

  ResultCollector collector(5);
  World world(sector, 11);
  for (const AircraftState& a : world.active()) {
    collector.on_lifecycle(wire::lifecycle_msg(a, msg::LifecycleEvent::SPAWNED, 0, 0.0, 5));
  }
  msg::AircraftLifecycle foreign = wire::lifecycle_msg(world.active().front(), msg::LifecycleEvent::EXITED, 0, 1.0, 6);
  EXPECT_FALSE(collector.on_lifecycle(foreign));  // another run: ignored
  while (!world.finished()) {
    const StepEvents e = world.advance();
    const auto find = [&](AircraftId id) -> const AircraftState& {
      if (const AircraftState* a = world.find_active(id)) return *a;
      for (const AircraftState& a : world.ended()) {
        if (a.id == id) return a;
      }
      throw std::logic_error("unknown");
    };
    for (AircraftId id : e.spawned) {
      collector.on_lifecycle(wire::lifecycle_msg(find(id), msg::LifecycleEvent::SPAWNED, 0, find(id).spawn_t_s, 5));
    }
    for (const SeparationEvent& s : e.separation_losses) collector.on_separation(wire::to_msg(s, *sector, 5));
    for (AircraftId id : e.lost) {
      collector.on_lifecycle(wire::lifecycle_msg(find(id), msg::LifecycleEvent::LOST_SEPARATION, 0, find(id).end_t_s, 5));
    }
    for (AircraftId id : e.exited) {
      collector.on_lifecycle(wire::lifecycle_msg(find(id), msg::LifecycleEvent::EXITED, 0, find(id).end_t_s, 5));
    }
  }
  EXPECT_FALSE(collector.finished());  // no final clock yet
  const msg::SimClock final_clock = final_clock_of(world, 5);
  collector.on_clock(final_clock);
  ASSERT_TRUE(collector.finished());
  const SimulationResult wire_result = collector.result(0, 11);
  EXPECT_EQ(wire_result.score, direct.score);
  EXPECT_EQ(wire_result.los_events, direct.los_events);
  EXPECT_EQ(wire_result.mean_flight_time_s, direct.mean_flight_time_s);  // bit-equal
  EXPECT_EQ(wire_result.steps, direct.steps);
  ASSERT_EQ(wire_result.outcomes.size(), direct.outcomes.size());
  for (std::size_t i = 0; i < direct.outcomes.size(); ++i) {
    EXPECT_EQ(wire_result.outcomes[i].id, direct.outcomes[i].id);
    EXPECT_EQ(wire_result.outcomes[i].status, direct.outcomes[i].status);
    EXPECT_EQ(wire_result.outcomes[i].end_t_s, direct.outcomes[i].end_t_s);
  }
  ASSERT_EQ(wire_result.violations.size(), direct.violations.size());
  EXPECT_EQ(wire_result.violations[0].loss.position_a_m, direct.violations[0].loss.position_a_m);
}

// The final clock may overtake the last lifecycle events (another topic):
// the result is not finished while a scheduled aircraft has no end.
TEST(ResultCollector, AFinalClockBeforeTheLastEndsDoesNotFinish) {
  auto sector = testing::shipped("B");
  World world(sector, 11);
  const std::size_t scheduled = make_spawn_schedule(sector->scenario(), 11).size();
  ResultCollector collector(5, scheduled);
  std::vector<AircraftState> ended;
  while (!world.finished()) world.advance();
  for (const AircraftState& a : world.ended()) ended.push_back(a);
  ASSERT_EQ(ended.size(), scheduled);
  for (const AircraftState& a : ended) {
    collector.on_lifecycle(wire::lifecycle_msg(a, msg::LifecycleEvent::SPAWNED, 0, a.spawn_t_s, 5));
  }
  for (std::size_t i = 0; i + 1 < ended.size(); ++i) {  // all ends but the last
    collector.on_lifecycle(wire::lifecycle_msg(ended[i], msg::LifecycleEvent::EXITED, 0, ended[i].end_t_s, 5));
  }
  const msg::SimClock final_clock = final_clock_of(world, 5);
  collector.on_clock(final_clock);
  EXPECT_FALSE(collector.finished());
  collector.on_lifecycle(wire::lifecycle_msg(ended.back(), msg::LifecycleEvent::EXITED, 0, ended.back().end_t_s, 5));
  EXPECT_TRUE(collector.finished());
  // Without a schedule (0), the final clock and no aircraft in flight suffice.
  ResultCollector unknown(5);
  unknown.on_clock(final_clock);
  EXPECT_TRUE(unknown.finished());
}

// The sweeps airspace_sim would publish for a world flown by the hold
// policy give the tracks the in-process runner records, point for point;
// sweeps of another run, the run's last sweep and a repeated sweep change
// nothing, and a step whose sweep never came is named.
TEST(ResultCollector, SweepsFromTheWireRebuildTheInProcessTracks) {
  auto sector = testing::shipped("B");
  HoldPolicy hold;
  EpisodeConfig config;
  config.record_tracks = true;
  const SimulationResult direct = run_simulation(sector, 11, 0, hold, config);
  ASSERT_GT(direct.tracks.size(), 100u);

  ResultCollector recorder(5);
  World world(sector, 11);
  while (!world.finished()) {
    const msg::RadarSweep sweep = wire::to_sweep(world.step(), world.truth_reports(), *sector, 5);
    EXPECT_TRUE(recorder.on_sweep(sweep));
    if (world.step() == 3) {
      EXPECT_TRUE(recorder.on_sweep(sweep));  // a repair delivers it again
    }
    EXPECT_FALSE(recorder.on_sweep(wire::to_sweep(world.step(), world.truth_reports(), *sector, 6)));  // another run
    world.advance();  // hold: no advisory to apply
  }
  msg::RadarSweep last = wire::to_sweep(world.step(), {}, *sector, 5);
  last.phase(msg::RunPhase::RUN_FINISHED);
  EXPECT_FALSE(recorder.on_sweep(last));
  msg::SimClock final_clock;
  final_clock.run_id(5);
  final_clock.step(world.step());
  final_clock.phase(msg::RunPhase::RUN_FINISHED);
  recorder.on_clock(final_clock);
  EXPECT_TRUE(recorder.missing_sweeps().empty());

  const std::vector<TrackPoint> wire_tracks = recorder.result(0, 11).tracks;
  ASSERT_EQ(wire_tracks.size(), direct.tracks.size());
  for (std::size_t i = 0; i < direct.tracks.size(); ++i) {
    EXPECT_EQ(wire_tracks[i].step, direct.tracks[i].step);
    EXPECT_EQ(wire_tracks[i].id, direct.tracks[i].id);
    EXPECT_EQ(wire_tracks[i].route, direct.tracks[i].route);
    EXPECT_EQ(wire_tracks[i].x_m, direct.tracks[i].x_m);  // bit-equal
    EXPECT_EQ(wire_tracks[i].y_m, direct.tracks[i].y_m);
    EXPECT_EQ(wire_tracks[i].tas_mps, direct.tracks[i].tas_mps);
  }

  ResultCollector gappy(5);
  for (std::int64_t k : {0, 1, 3, 4}) gappy.on_sweep(testing::sweep_of(2, 5, k));
  final_clock.step(6);
  gappy.on_clock(final_clock);
  EXPECT_EQ(gappy.missing_sweeps(), (std::vector<std::int64_t>{2, 5}));
  EXPECT_EQ(gappy.result(0, 11).tracks.size(), 8u);
}

TEST(ChildProcess, ReportsExitCodesAndSignalsAndStopsByPid) {
  // One file per test process, removed however the test ends.
  const std::string log = ::testing::TempDir() + "/child_" + std::to_string(::getpid()) + ".log";
  struct Remove {
    std::string path;
    ~Remove() { std::remove(path.c_str()); }
  } remove_log{log};
  ChildProcess ok({"/bin/sh", "-c", "echo hello"}, log);
  ChildProcess fails({"/bin/sh", "-c", "exit 3"}, log);
  ChildProcess sleeper({"/bin/sleep", "30"}, log);
  // A busy loop of the shell: its CPU time reaches the exit status.
  ChildProcess busy({"/bin/sh", "-c", "i=0; while [ $i -lt 200000 ]; do i=$((i+1)); done"}, log);
  while (!ok.poll() || !fails.poll() || !busy.poll()) {
  }
  EXPECT_TRUE(ok.status()->ok());
  EXPECT_EQ(fails.status()->code, 3);
  EXPECT_TRUE(busy.status()->ok());
  EXPECT_GT(busy.status()->cpu_ms, 20.0);
  EXPECT_LT(ok.status()->cpu_ms, busy.status()->cpu_ms);
  EXPECT_TRUE(sleeper.running());
  sleeper.stop(std::chrono::milliseconds(500));
  EXPECT_FALSE(sleeper.running());
  EXPECT_EQ(sleeper.status()->signal, SIGTERM);
  EXPECT_THROW(ChildProcess({"/bin/true"}, "/nonexistent/dir/log"), std::runtime_error);
}

TEST(HostDirectory, PlacesByShareOfCapacityTiesByNameAndLosesSilentHosts) {
  using namespace std::chrono_literals;
  HostDirectory d(3000ms);
  const auto t0 = HostDirectory::Clock::now();
  EXPECT_FALSE(d.place().has_value());  // no host yet
  EXPECT_FALSE(d.heard("h2", 10, 1, 4, 0, t0));
  EXPECT_FALSE(d.heard("h1", 11, 1, 2, 0, t0));
  EXPECT_EQ(d.place(), "h1");  // 0/2 and 0/4: tie, first name
  d.placed("h1", +1);
  EXPECT_EQ(d.place(), "h2");  // 1/2 > 0/4
  d.placed("h2", +1);
  d.placed("h2", +1);
  EXPECT_EQ(d.place(), "h1");  // 1/2 = 2/4: tie, first name
  d.placed("h1", +1);          // h1 full (2/2)
  EXPECT_EQ(d.place(), "h2");
  // A launcher restart within the timeout is reported and clears its count.
  EXPECT_TRUE(d.heard("h1", 12, 2, 2, 0, t0 + 1s));
  EXPECT_EQ(d.find("h1")->placed, 0);
  // h2 falls silent: lost after the timeout, and a new start does not revive it.
  EXPECT_EQ(d.expire(t0 + 3500ms), std::vector<std::string>{"h2"});
  EXPECT_EQ(d.alive(), std::vector<std::string>{"h1"});
  EXPECT_FALSE(d.heard("h2", 13, 2, 4, 0, t0 + 4s));
  EXPECT_TRUE(d.find("h2")->lost);
  d.placed("h1", +2);
  EXPECT_FALSE(d.place().has_value());  // the only live host is full
}

}  // namespace
}  // namespace atc
