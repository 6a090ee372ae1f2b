#pragma once
/// @file
/// How long an agent's newest radar sweep has stood, and what that means.
/// In lockstep the simulator waits for every answer before the next sweep,
/// at most its step timeout (60 s by default), so a sweep that stands much
/// longer says something is lost:
///  - kStall, once a step, when a sweep this agent answered is followed by
///    none for `stall_after` (an answer, this one or another's, or the next
///    sweep is lost; the agent logs where it may be stuck);
///  - kCutOff when, after a first sweep, none newer came for
///    `cut_off_after`, answered or not: the sweeps stopped reaching this
///    process, and it leaves for a replacement (exit 4). Before any sweep,
///    the first-sweep timeout decides instead.
/// Times are passed in, so the rule is tested without waiting.

#include <chrono>
#include <cstdint>

namespace atc {

class SweepGap {
 public:
  using Clock = std::chrono::steady_clock;
  enum Verdict { kFine, kStall, kCutOff };

  SweepGap(Clock::time_point start, Clock::duration stall_after, Clock::duration cut_off_after)
      : since_(start), stall_after_(stall_after), cut_off_after_(cut_off_after) {}

  /// `latest`: the newest sweep's step (-1: none yet); `answering`: whether
  /// this agent has answered a sweep.
  Verdict check(std::int64_t latest, bool answering, Clock::time_point now) {
    if (latest != step_) {
      step_ = latest;
      since_ = now;
      said_ = false;
      return kFine;
    }
    if (latest >= 0 && now - since_ >= cut_off_after_) return kCutOff;
    if (!answering || said_ || now - since_ < stall_after_) return kFine;
    said_ = true;
    return kStall;
  }

 private:
  Clock::time_point since_;
  Clock::duration stall_after_;
  Clock::duration cut_off_after_;
  std::int64_t step_ = -1;
  bool said_ = false;
};

}  // namespace atc
