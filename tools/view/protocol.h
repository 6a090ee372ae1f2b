#pragma once
/// @file
/// The WebSocket messages between atc_view and the page, schema version 1
/// (tools/view/README.md lists every field). Every message is one JSON text
/// frame with "v" (the schema version) and "type".
///
///   server -> page  hello         once, first: mode, sector, run, replay index, limits
///                   frame         one radar sweep (SceneFrame)
///                   replay_state  replay only: playing, speed, sim, step
///   page -> server  control       replay only: play | pause | speed VALUE | seek SIM STEP
///
/// The page can send nothing else: a message that is not valid JSON, of
/// another version or type, with unknown or missing fields or out-of-range
/// values, or over kMaxClientMessageBytes, closes the connection (1008 policy
/// violation, 1009 too big) with the reason.

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "airspace_sim/sector/sector.h"
#include "tools/view/scene.h"

namespace atc::view {

inline constexpr int kSchemaVersion = 1;
/// Client messages are small controls: anything longer is refused unread.
inline constexpr std::size_t kMaxClientMessageBytes = 512;
/// Replay speed: simulated seconds per wall second.
inline constexpr double kMinReplaySpeed = 0.5;
inline constexpr double kMaxReplaySpeed = 2000.0;

/// What the page shows about the run besides the traffic.
struct RunLabel {
  std::string mode;    // "live" or "replay"
  std::string policy;  // "" if unknown (a viewer attached to a run by domain)
  std::string qos;     // profile file
  std::string time_mode;  // "lockstep", "real time x20", "" if unknown
  std::string source;  // replay: the run directory
};

/// One simulation of a replay: its steps and losses of separation (the timeline's marks).
struct ReplayIndex {
  int sim = 0;
  std::int64_t first_step = 0;
  std::int64_t last_step = 0;
  std::vector<std::int64_t> loss_steps;
};

std::string hello_message(const Sector& sector, const RunLabel& run, const std::vector<ReplayIndex>& replay);
std::string frame_message(const SceneFrame& frame);
std::string replay_state_message(bool playing, double speed, int sim, std::int64_t step);

/// A client's control message, validated.
struct Control {
  enum class Action { kPlay, kPause, kSpeed, kSeek };
  Action action = Action::kPause;
  double speed = 0.0;       // kSpeed
  int sim = 0;              // kSeek
  std::int64_t step = 0;    // kSeek
};

/// Parses a client message; nullopt with `error` saying what is wrong.
std::optional<Control> parse_control(std::string_view text, std::string& error);

const char* advisory_name(Advisory a);

}  // namespace atc::view
