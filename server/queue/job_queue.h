// JobQueue: the run queue in SQLite and the leases workers hold on runs.
//
// Acquiring is one write transaction (UPDATE ... RETURNING) picking the
// QUEUED run with the highest priority, FIFO within a priority, among the
// runs whose backend, model and ranks the worker offers; two workers never
// get the same run. A lease
// expires lease_ms after acquisition or the last heartbeat; reap_expired()
// (called by LeaseReaper) re-queues expired runs for another attempt, up to
// max_attempts, then ends them FAILED with the reason. Cancellation of a
// RUNNING run is a flag the worker sees on heartbeat.
//
// A run's samples and checkpoint come from one physics version
// (engine/common/version.h): when a worker of another physics version
// acquires a run that already has samples or a checkpoint, the same
// transaction drops them, the attempt starts from step 0, and a "restarted"
// event says why.
//
// Every state change is also reported to the event sink (for watchers)
// after its transaction committed. Thread-safe.
#pragma once

#include <condition_variable>
#include <functional>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "server/storage/database.h"
#include "server/storage/records.h"

namespace seaprop::server {

struct QueueOptions {
  int lease_ms = 15000;
  int heartbeat_interval_ms = 3000;
};

// One backend a worker can run: runs of `name` with one of `models` and
// asking for at most `max_ranks` ranks.
struct BackendOffering {
  std::string name;
  std::vector<std::string> models;
  int max_ranks = 1;
};

// What a worker offers when it asks for a job.
struct WorkerOffer {
  std::string worker_id;
  std::vector<std::string> models;  // without `backends`: builtin runs of these models, 1 rank
  std::string engine_version;       // recorded on the run
  int physics_version = 0;          // >= 1; decides whether earlier attempts' output is kept
  std::vector<BackendOffering> backends;  // empty: {"builtin", models, 1}

  // `backends`, or the builtin offering of `models` when it is empty.
  std::vector<BackendOffering> offerings() const;
  // Whether this worker can take a run needing `backend` with `model`.
  bool can_run(const RunBackend& backend, const std::string& model) const;
};

struct LeaseGrant {
  RunRecord run;               // RUNNING, with the new attempt and lease
  std::string resolved_spec;   // serialized CaseSpec
  std::optional<CheckpointRecord> checkpoint;
  int64_t queued_since_ms = 0; // when the run last entered QUEUED (submission or requeue)
  int64_t leased_ms = 0;       // when this lease was granted
};

struct HeartbeatResult {
  bool cancel_requested = false;
  int64_t expires_ms = 0;
  std::string lease_owner;  // the worker holding the lease
};

class JobQueue {
 public:
  using Clock = std::function<int64_t()>;  // Unix ms
  using EventSink = std::function<void(const EventRecord&, RunState state_after)>;

  JobQueue(Database& db, QueueOptions options, Clock clock = now_ms);

  void set_event_sink(EventSink sink) { sink_ = std::move(sink); }
  const QueueOptions& options() const { return options_; }

  // Leases the next runnable run, or nullopt when there is none.
  Result<std::optional<LeaseGrant>> try_acquire(const WorkerOffer& offer);
  // Like try_acquire, waiting up to wait_ms for a run to become available.
  Result<std::optional<LeaseGrant>> acquire(const WorkerOffer& offer, int wait_ms);
  // Wakes waiting acquirers (a run was queued).
  void notify_queued();
  // Server shutdown: every waiting acquire() returns at once without a run,
  // and later ones do not wait. (gRPC's Shutdown waits for the handlers, so
  // an idle worker's long-poll would otherwise hold the exit for its whole
  // wait, up to limits.acquire_wait_ms.)
  void stop_waiting();

  Result<HeartbeatResult> heartbeat(int64_t run_id, const std::string& lease_id);
  // SUCCEEDED with the summary. final_steps, when set, must equal stored_steps.
  Result<RunRecord> complete(int64_t run_id, const std::string& lease_id, const std::string& summary_json,
                             std::optional<int64_t> final_steps);
  // CANCELLED when cancel was requested; else QUEUED again (retryable, attempts
  // left) or FAILED with the reason.
  Result<RunRecord> fail(int64_t run_id, const std::string& lease_id, const std::string& reason, bool retryable);
  // QUEUED -> CANCELLED at once; RUNNING -> cancel_requested; final -> FAILED_PRECONDITION.
  Result<RunRecord> cancel(int64_t run_id);
  // Re-queues (or fails / cancels) every RUNNING run whose lease expired.
  // Returns the ids handled.
  Result<std::vector<int64_t>> reap_expired();

 private:
  // In try_acquire's transaction, with `run` and its `checkpoint` as they
  // were before this attempt: when the run has samples or a checkpoint from
  // another physics version than the offer's, drops them and records a
  // "restarted" event (returned). Records the offer's engine and physics
  // versions on the run either way.
  Result<std::optional<EventRecord>> restart_if_other_physics(Connection& c, const RunRecord& run,
                                                               const std::optional<CheckpointRecord>& checkpoint,
                                                               const WorkerOffer& offer, int64_t now);
  // Ends the current attempt of `run` in the caller's transaction: CANCELLED
  // if requested, QUEUED if retry allowed, else FAILED. Returns the event.
  Result<EventRecord> end_attempt(Connection& c, const RunRecord& run, const std::string& reason, bool retry,
                                  RunState* state_after);
  void emit(const EventRecord& e, RunState s);

  Database& db_;
  QueueOptions options_;
  Clock clock_;
  EventSink sink_;
  std::mutex wait_mu_;
  std::condition_variable wait_cv_;
  uint64_t queued_generation_ = 0;
  bool stop_waiting_ = false;  // under wait_mu_
};

// 128 random bits as hex (OpenSSL RAND_bytes).
std::string random_hex_id();

}  // namespace seaprop::server
