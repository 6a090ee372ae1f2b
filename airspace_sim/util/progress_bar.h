#pragma once
/// @file
/// A one-line progress bar with ETA on stderr, drawn only when stderr is a
/// terminal (logs stay clean). Thread-safe.

#include <chrono>
#include <mutex>
#include <string>

namespace atc {

class ProgressBar final {
 public:
  ProgressBar(std::string label, long total, bool enabled = true);
  ~ProgressBar();
  ProgressBar(const ProgressBar&) = delete;
  ProgressBar& operator=(const ProgressBar&) = delete;

  /// Marks `n` more units done; `note` is shown after the counts.
  void advance(long n = 1, const std::string& note = {});
  void finish();

 private:
  void draw();

  std::mutex mutex_;
  std::string label_;
  long total_;
  long done_ = 0;
  std::string note_;
  bool enabled_;
  bool finished_ = false;
  std::chrono::steady_clock::time_point start_;
  std::chrono::steady_clock::time_point last_draw_{};
};

}  // namespace atc
