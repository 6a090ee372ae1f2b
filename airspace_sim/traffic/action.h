#pragma once
/// @file
/// The three speed advisories of the action space.

#include <array>
#include <cstdint>
#include <optional>
#include <string_view>

namespace atc {

enum class Action : std::uint8_t {
  kSlowDown = 0,  // select the minimum CAS
  kHold = 1,      // keep the current speed
  kSpeedUp = 2,   // select the maximum CAS
};

inline constexpr int kActionCount = 3;

constexpr int index_of(Action a) { return static_cast<int>(a); }
constexpr Action action_at(int index) { return static_cast<Action>(index); }

constexpr std::string_view action_name(Action a) {
  constexpr std::array<std::string_view, kActionCount> names{"slow_down", "hold", "speed_up"};
  return names[static_cast<std::size_t>(a)];
}

/// Decodes a wire or file value; nullopt unless 0, 1 or 2.
constexpr std::optional<Action> action_from_index(long long value) {
  if (value < 0 || value >= kActionCount) return std::nullopt;
  return static_cast<Action>(value);
}

}  // namespace atc
