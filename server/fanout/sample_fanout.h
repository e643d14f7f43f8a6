// SampleFanout: live delivery of a run's samples to its watchers.
//
// A watcher subscribes from any step. It is first served from storage
// (replay), then switches to the live batches that ingestion publishes after
// each commit, with no gap and no duplicate: the watcher is registered for
// live batches *before* it reads storage, live batches are buffered, and when
// storage has nothing beyond the watcher's next step the buffer is trimmed to
// that step and drained. Each watcher tracks the next step it must send.
//
// Memory per watcher is bounded: its live buffer holds at most
// buffer_rows rows (the batches themselves are shared between watchers).
// When publish() would exceed that, the buffer is dropped and the watcher is
// marked lagging; it then reads from storage again from its next step and
// rejoins live when it has caught up. publish() never blocks on a watcher
// (it takes one short mutex per watcher to append a pointer).
//
// The final state of a run is published with publish_final(); a watcher
// returns it after it has delivered every stored sample. Events (state
// changes) are best-effort: a lagging watcher may skip some.
//
// shutdown() (the server got SIGTERM) wakes every watcher, whose next()
// returns kShutdown at once, and refuses new subscriptions: a watch must not
// hold the server's exit until the gRPC shutdown deadline.
//
// watcher_stats() is what the metrics endpoint shows (server/metrics/): the
// open watchers and how far the slowest is behind its run's newest step.
// Each watcher keeps both steps as relaxed atomics, so reading them costs
// publish() and the reading thread nothing beyond a store.
#pragma once

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <deque>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <vector>

#include "engine/common/status.h"
#include "server/fanout/replay_budget.h"
#include "server/storage/records.h"

namespace seaprop::server {

// Where watchers catch up from (the database in the server, a fake in tests).
class SampleSource {
 public:
  virtual ~SampleSource() = default;
  // Up to max_rows stored rows of run_id from from_step on (empty at the end).
  virtual Result<SampleRows> read(int64_t run_id, int64_t from_step, int64_t max_rows) = 0;
  // Whether the run is in a final state now (all its samples are stored).
  virtual Result<bool> is_final(int64_t run_id) = 0;
};

struct FanoutOptions {
  int64_t buffer_rows = 8192;      // live rows buffered per watcher
  // Rows per storage read while catching up: each reading watcher holds
  // one read (0.34 MB at 20 channels). 4096 for every watcher took 100
  // watchers to ~250 MB of server RSS, 1024 made a late watcher's
  // 1e6-sample catch-up ~2x slower (bench/worker_service_bench.cc
  // memory100, catchup).
  int64_t replay_rows = 2048;
  int max_watchers_per_run = 64;
  // Rows of a watcher's read when the server-wide replay budget has room
  // for it (ReplayBudget; 2.75 MB at 20 channels); a watcher's first read
  // is always replay_rows (it tells the row size). 2048-row reads made a
  // late watcher's 1e6-sample catch-up 360-650 ms, 16384-row reads
  // 120-310 ms on a loaded 2-core machine (worker_service_bench catchup).
  // replay_burst_rows <= replay_rows turns burst reads off.
  int64_t replay_burst_rows = 16384;
  // Bytes of burst reads held at once over all watchers: the memory that
  // large reads may add beyond the replay_rows reads (about 5 burst reads
  // at 20 channels).
  int64_t replay_budget_bytes = 16 << 20;
};

struct WatchItem {
  enum class Kind { kSamples, kEvent, kFinal, kTimeout, kCancelled, kShutdown };
  Kind kind = Kind::kTimeout;
  std::shared_ptr<const SampleRows> rows;  // kSamples
  EventRecord event;                       // kEvent
};

// The fan-out's watchers at one moment (SampleFanout::watcher_stats).
struct WatcherStats {
  int watchers = 0;
  // The largest (newest step of a watcher's run) - (the next step it sends),
  // over all watchers; 0 when none is behind. The newest step is the run's
  // stored steps when the watcher subscribed, then the end of each batch
  // published since.
  int64_t max_lag_steps = 0;
  // Times a watcher's live buffer overflowed and it fell back to storage,
  // since the fan-out was made.
  int64_t buffer_overflows = 0;
};

class SampleFanout;

class Watcher {
 public:
  ~Watcher();  // unsubscribes
  Watcher(const Watcher&) = delete;
  Watcher& operator=(const Watcher&) = delete;

  // The next item, waiting up to max_wait for one (kTimeout then). Samples
  // come in step order, each step once; kFinal is the last item.
  Result<WatchItem> next(std::chrono::milliseconds max_wait);
  // Wakes a blocked next(), which returns kCancelled (client went away).
  void cancel();
  int64_t run_id() const { return run_id_; }
  int64_t next_step() const { return next_step_; }
  // Times this watcher overflowed its live buffer and fell back to storage.
  int lag_count() const;
  // Steps between the run's newest known step and next_step() (>= 0); any
  // thread may ask.
  int64_t lag_steps() const;

 private:
  friend class SampleFanout;
  Watcher(SampleFanout& fanout, int64_t run_id, int64_t from_step, int64_t newest_step)
      : fanout_(fanout), run_id_(run_id), next_step_(from_step), sent_step_(from_step), newest_step_(newest_step) {}
  // next_step_ = step, mirrored for lag_steps().
  void advance_to(int64_t step);
  // Called by SampleFanout under no lock of its own.
  void push(std::shared_ptr<const SampleRows> rows);
  void push_event(const EventRecord& e);
  void push_final();
  void push_shutdown();
  Result<std::optional<WatchItem>> catch_up();
  std::optional<WatchItem> take_live();

  SampleFanout& fanout_;
  const int64_t run_id_;
  int64_t next_step_;       // only touched by the reading thread
  std::atomic<int64_t> sent_step_;    // next_step_ for other threads
  std::atomic<int64_t> newest_step_;  // end of the newest batch published (or stored at subscribe)
  bool catching_up_ = true; // only touched by the reading thread
  int row_doubles_ = 0;     // 1 + channels of the last storage read (reading thread)
  bool final_delivered_ = false;

  mutable std::mutex mu_;
  std::condition_variable cv_;
  std::deque<std::shared_ptr<const SampleRows>> live_;
  std::deque<EventRecord> events_;
  int64_t live_rows_ = 0;
  bool lagging_ = false;
  bool final_seen_ = false;
  bool cancelled_ = false;
  std::atomic<bool> shutdown_{false};  // read without mu_ at each next() step
  int lag_count_ = 0;
};

class SampleFanout {
 public:
  SampleFanout(SampleSource& source, FanoutOptions options)
      : source_(source),
        options_(options),
        replay_budget_(std::make_shared<ReplayBudget>(options.replay_budget_bytes)) {}

  // RESOURCE_EXHAUSTED when the run already has max_watchers_per_run;
  // UNAVAILABLE after shutdown(). stored_steps (the run's, as the caller
  // read them) is where the watcher's lag is counted from until the next
  // publish.
  Result<std::unique_ptr<Watcher>> subscribe(int64_t run_id, int64_t from_step, int64_t stored_steps = 0);
  // Every watcher's next() returns kShutdown from now on; no new watchers.
  void shutdown();
  // After a batch of run_id was committed. Never blocks on a watcher.
  void publish(int64_t run_id, std::shared_ptr<const SampleRows> rows);
  void publish_event(const EventRecord& event);
  void publish_final(int64_t run_id);

  int watcher_count(int64_t run_id) const;
  // Every run's watchers together, for the metrics endpoint.
  WatcherStats watcher_stats() const;
  const FanoutOptions& options() const { return options_; }
  SampleSource& source() { return source_; }
  // Bytes of burst reads held now (released when the last copy of the
  // read's rows is dropped).
  int64_t replay_budget_in_use_bytes() const { return replay_budget_->in_use_bytes(); }

 private:
  friend class Watcher;
  void unsubscribe(int64_t run_id, Watcher* w);
  template <typename F>
  void for_each_watcher(int64_t run_id, F&& f);

  SampleSource& source_;
  FanoutOptions options_;
  // Shared with the burst reads' rows, which give their bytes back when
  // they are dropped (possibly after the fan-out's watcher is gone).
  std::shared_ptr<ReplayBudget> replay_budget_;
  mutable std::mutex mu_;
  std::map<int64_t, std::vector<Watcher*>> watchers_;
  bool shutting_down_ = false;
  std::atomic<int64_t> buffer_overflows_{0};
};

}  // namespace seaprop::server
