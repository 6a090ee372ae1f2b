#pragma once
/// @file
/// What the page draws at one radar sweep: the aircraft in the air, the
/// predicted conflicts, the losses of separation of the simulation so far
/// and its running counts. Live feed and replay both produce it; protocol.h
/// turns it into the WebSocket message. Positions in nm in the sector's
/// local frame (east, north), speeds in kt.

#include <cstdint>
#include <string>
#include <vector>

namespace atc::view {

/// The advisory an aircraft flies, as its speed shows it: the radar
/// report's acceleration (live), the speed change since the previous step
/// (replay, where tracks.csv has no acceleration).
enum class Advisory { kUnknown, kSlowDown, kHold, kSpeedUp };

struct ShownAircraft {
  std::uint32_t id = 0;
  double x_nm = 0.0;
  double y_nm = 0.0;
  double heading_deg = 0.0;
  double cas_kts = 0.0;
  Advisory advisory = Advisory::kUnknown;
  int route = 0;
};

/// A loss of separation, where it happened.
struct ShownLoss {
  std::int64_t step = 0;
  std::uint32_t a = 0;
  std::uint32_t b = 0;
  double x_a_nm = 0.0, y_a_nm = 0.0, x_b_nm = 0.0, y_b_nm = 0.0;
  double dist_nm = 0.0;
};

struct SceneFrame {
  int sim = 0;                 // index of the simulation in the run
  std::int64_t step = 0;
  double t_s = 0.0;
  std::string phase = "step";  // "step", "finished", "aborted"
  std::vector<ShownAircraft> aircraft;                       // ascending by id
  std::vector<std::pair<std::uint32_t, std::uint32_t>> conflicts;  // predicted within the look-ahead
  std::vector<ShownLoss> losses;  // of this simulation up to this step
  int exits = 0;                  // aircraft exited so far (the score so far)
};

}  // namespace atc::view
