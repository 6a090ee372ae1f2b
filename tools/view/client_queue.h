#pragma once
/// @file
/// The messages waiting to be written to one browser, bounded: a slow or
/// stuck client loses its oldest waiting messages (counted), never makes
/// the viewer grow or wait. Every message is a whole picture (a frame, the
/// replay state), so the newest is worth more than an old one; the hello
/// is queued before anything else and is never dropped.

#include <cstddef>
#include <deque>
#include <memory>
#include <string>

namespace atc::view {

using Message = std::shared_ptr<const std::string>;

class ClientQueue final {
 public:
  explicit ClientQueue(std::size_t capacity) : capacity_(capacity < 2 ? 2 : capacity) {}

  /// Queues `m`; when full, drops the oldest droppable message first.
  void push(Message m, bool droppable = true) {
    if (queue_.size() >= capacity_) {
      for (auto it = queue_.begin(); it != queue_.end(); ++it) {
        if (it->droppable) {
          queue_.erase(it);
          ++dropped_;
          break;
        }
      }
    }
    queue_.push_back({std::move(m), droppable});
  }
  bool empty() const { return queue_.empty(); }
  std::size_t size() const { return queue_.size(); }
  const Message& front() const { return queue_.front().message; }
  void pop() { queue_.pop_front(); }
  /// Messages dropped so far for want of room.
  long dropped() const { return dropped_; }
  std::size_t capacity() const { return capacity_; }

 private:
  struct Entry {
    Message message;
    bool droppable;
  };
  std::size_t capacity_;
  std::deque<Entry> queue_;
  long dropped_ = 0;
};

}  // namespace atc::view
