#pragma once
/// @file
/// The STARTs a host launcher has handled (started or refused), so that each
/// is handled once. A request writer is reliable and transient-local: when
/// its participant is dropped by its lease and discovered again, it delivers
/// its history (the last 4 requests of every key) a second time, and a
/// launcher that knew only its running processes started again the ones
/// that had ended, or that it had refused for the quota once a slot was
/// free. A replay of a START (a rogue resending one it saw) is the same
/// case. The requester's START for the same key with a new run or
/// incarnation is a new request: that is how a supervisor replaces one.
///
/// Bounded: the oldest entries are forgotten past `capacity`; a START so
/// old is also gone from any writer's history of its key.

#include <cstddef>
#include <cstdint>
#include <deque>
#include <set>
#include <string>
#include <tuple>

namespace atc {

class StartLedger {
 public:
  explicit StartLedger(std::size_t capacity = 16384) : capacity_(capacity) {}

  /// True the first time this (requester, key, run, incarnation) comes
  /// (and it is remembered from then on), false for a repeat.
  bool first(const std::string& requester, std::uint32_t process_key, std::uint64_t run_id, std::uint32_t incarnation);

  std::size_t size() const { return seen_.size(); }
  /// Repeats turned away so far.
  long repeats() const { return repeats_; }

 private:
  // The requester is kept whole (its GUID prefix): a hash of it could be
  // made to collide with another requester's, whose STARTs would be lost.
  using Entry = std::tuple<std::string, std::uint32_t, std::uint64_t, std::uint32_t>;
  std::size_t capacity_;
  std::set<Entry> seen_;
  std::deque<std::set<Entry>::const_iterator> order_;  // oldest first
  long repeats_ = 0;
};

}  // namespace atc
