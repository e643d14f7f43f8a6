// Exponential backoff with a cap: initial, 2×, 4×, ... up to max. Used by the
// client's retries, the watch resume and the worker's reconnect loops.
#pragma once

#include <algorithm>
#include <chrono>

namespace seaprop::client {

class Backoff {
 public:
  Backoff(std::chrono::milliseconds initial, std::chrono::milliseconds max) : initial_(initial), max_(max), next_(initial) {}
  // The delay to wait before the next attempt; doubles each call up to max.
  std::chrono::milliseconds next() {
    const auto delay = next_;
    next_ = std::min(max_, next_ * 2);
    return delay;
  }
  void reset() { next_ = initial_; }

 private:
  std::chrono::milliseconds initial_, max_, next_;
};

}  // namespace seaprop::client
