// ReplayBudget: a server-wide cap on the bytes that watchers' large replay
// reads hold at once.
//
// A watcher catching up from storage reads FanoutOptions::replay_rows at a
// time (every reading watcher holds one such read), and larger reads of
// replay_burst_rows when this budget has room for one: a lone late watcher
// then replays in few large reads, while 100 watchers catching up together
// (or 20 that never read, each pinning its last read) hold at most the
// budget beyond their small reads. try_reserve() never blocks: without room
// the watcher takes a small read instead.
//
// Safe for concurrent use (one atomic counter).
#pragma once

#include <atomic>
#include <cstdint>

namespace seaprop::server {

class ReplayBudget {
 public:
  explicit ReplayBudget(int64_t capacity_bytes) : capacity_bytes_(capacity_bytes) {}
  ReplayBudget(const ReplayBudget&) = delete;
  ReplayBudget& operator=(const ReplayBudget&) = delete;

  // Reserves `bytes` when the reserved total stays within the capacity and
  // returns true; otherwise reserves nothing and returns false.
  bool try_reserve(int64_t bytes) {
    int64_t used = in_use_.load(std::memory_order_relaxed);
    do {
      if (bytes < 0 || used + bytes > capacity_bytes_) return false;
    } while (!in_use_.compare_exchange_weak(used, used + bytes, std::memory_order_relaxed));
    return true;
  }
  // Gives back what a successful try_reserve(bytes) took.
  void release(int64_t bytes) { in_use_.fetch_sub(bytes, std::memory_order_relaxed); }
  int64_t in_use_bytes() const { return in_use_.load(std::memory_order_relaxed); }
  int64_t capacity_bytes() const { return capacity_bytes_; }

 private:
  const int64_t capacity_bytes_;
  std::atomic<int64_t> in_use_{0};
};

}  // namespace seaprop::server
