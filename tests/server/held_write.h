// A write transaction held open on a database by another thread, for tests
// that must make commits queue behind it (GroupCommit, PushSamples' read
// ahead) with certainty instead of by timing.
#pragma once

#include <atomic>
#include <chrono>
#include <functional>
#include <thread>

#include "server/storage/database.h"

namespace seaprop::server::testing {

// Polls `condition` every millisecond until it holds (ctest's timeout bounds
// a condition that never does).
inline void wait_until(const std::function<bool()>& condition) {
  while (!condition()) std::this_thread::sleep_for(std::chrono::milliseconds(1));
}

class HeldWrite {
 public:
  // Returns once the write is held: every other write waits behind it.
  explicit HeldWrite(Database& db)
      : holder_([this, &db] {
          (void)db.write([this](Connection&) {
            held_ = true;
            wait_until([this] { return released_.load(); });
            return Status::ok();
          });
        }) {
    wait_until([this] { return held_.load(); });
  }
  ~HeldWrite() { release(); }
  HeldWrite(const HeldWrite&) = delete;
  HeldWrite& operator=(const HeldWrite&) = delete;

  // Commits the (empty) held write and waits for its thread.
  void release() {
    released_ = true;
    if (holder_.joinable()) holder_.join();
  }

 private:
  std::atomic<bool> held_{false}, released_{false};
  std::thread holder_;  // last: started once the flags exist
};

}  // namespace seaprop::server::testing
