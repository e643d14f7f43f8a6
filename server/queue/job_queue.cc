#include "server/queue/job_queue.h"

#include <algorithm>

#include <chrono>

#include "server/auth/random_hex.h"
#include "server/storage/run_store.h"
#include "server/storage/sample_store.h"

namespace seaprop::server {

std::string random_hex_id() {
  auto id = random_hex(16);
  if (!id.is_ok()) std::abort();  // only when the OS entropy source is broken
  return *id;
}

JobQueue::JobQueue(Database& db, QueueOptions options, Clock clock)
    : db_(db), options_(options), clock_(std::move(clock)) {}

void JobQueue::emit(const EventRecord& e, RunState s) {
  if (sink_) sink_(e, s);
}

void JobQueue::notify_queued() {
  {
    std::lock_guard lock(wait_mu_);
    ++queued_generation_;
  }
  wait_cv_.notify_all();
}

void JobQueue::stop_waiting() {
  {
    std::lock_guard lock(wait_mu_);
    stop_waiting_ = true;
  }
  wait_cv_.notify_all();
}

std::vector<BackendOffering> WorkerOffer::offerings() const {
  if (!backends.empty()) return backends;
  return {{"builtin", models, 1}};
}

bool WorkerOffer::can_run(const RunBackend& backend, const std::string& model) const {
  for (const auto& o : offerings())
    if (o.name == backend.name && backend.ranks <= o.max_ranks &&
        std::find(o.models.begin(), o.models.end(), model) != o.models.end())
      return true;
  return false;
}

namespace {

// A bound parameter of offer_condition: text, or an integer (ranks <= '4'
// would compare as text).
struct SqlParam {
  std::string text;
  std::optional<int64_t> integer;
};

// The SQL condition "a run this worker can take": (backend = ? AND ranks <= ?
// AND model IN (?, ...)) OR ... per offering with models, its parameters in
// `params` in order; "" when it offers nothing.
std::string offer_condition(const WorkerOffer& offer, std::vector<SqlParam>& params) {
  std::string condition;
  for (const auto& o : offer.offerings()) {
    if (o.models.empty()) continue;
    std::string in = "?";
    for (size_t i = 1; i < o.models.size(); ++i) in += ", ?";
    condition += (condition.empty() ? "(" : " OR (") + std::string("backend = ? AND ranks <= ? AND model IN (") + in + "))";
    params.push_back({o.name, std::nullopt});
    params.push_back({"", int64_t{o.max_ranks}});
    for (const auto& m : o.models) params.push_back({m, std::nullopt});
  }
  return condition;
}

}  // namespace

Result<std::optional<LeaseGrant>> JobQueue::try_acquire(const WorkerOffer& offer) {
  std::vector<SqlParam> params;
  const std::string can_take = offer_condition(offer, params);
  if (can_take.empty()) return std::optional<LeaseGrant>();
  const std::string sql =
      "UPDATE runs SET state = " + state_sql(RunState::kRunning) +
      ", attempt = attempt + 1, lease_id = ?1, lease_owner = ?2, lease_expires_ms = ?3, "
      "started_ms = COALESCE(started_ms, ?4) "
      "WHERE id = (SELECT id FROM runs WHERE state = " + state_sql(RunState::kQueued) + " AND (" + can_take +
      ") ORDER BY priority DESC, id LIMIT 1) RETURNING id";
  std::optional<LeaseGrant> grant;
  std::optional<EventRecord> restarted;
  const int64_t now = clock_();
  const std::string lease_id = random_hex_id();
  Status s = db_.write([&](Connection& c) {
    ASSIGN_OR_RETURN(auto st, c.prepare(sql));
    Statement& q = *st;
    q.bind_text(1, lease_id).bind_text(2, offer.worker_id).bind(3, now + options_.lease_ms).bind(4, now);
    for (size_t i = 0; i < params.size(); ++i) {
      const int index = static_cast<int>(5 + i);
      if (params[i].integer) q.bind(index, *params[i].integer);
      else q.bind_text(index, params[i].text);
    }
    ASSIGN_OR_RETURN(auto row, q.step());
    if (!row) return Status::ok();
    const int64_t run_id = q.column_int(0);
    q.reset();
    auto run = load_run(c, run_id);  // engine and physics versions still the previous attempt's
    if (!run.is_ok()) return run.status();
    ASSIGN_OR_RETURN(auto cp, load_checkpoint(c, run_id));
    ASSIGN_OR_RETURN(auto restart, restart_if_other_physics(c, *run, cp, offer, now));
    restarted = restart;
    if (restarted) cp.reset();
    run = load_run(c, run_id);  // with this attempt's versions (and no samples when restarted)
    if (!run.is_ok()) return run.status();
    ASSIGN_OR_RETURN(auto spec, load_run_spec(c, run_id));
    // The first attempt waited since submission; no event query for it.
    int64_t queued_since = run->created_ms;
    if (run->attempt > 1) {
      ASSIGN_OR_RETURN(queued_since, queued_since_ms(c, *run));
    }
    grant = LeaseGrant{*run, spec, cp, queued_since, now};
    return add_event(c, {run_id, now, "leased", run->attempt, offer.worker_id});
  });
  if (!s.is_ok()) return s;
  if (restarted) emit(*restarted, RunState::kRunning);
  if (grant) emit({grant->run.id, now, "leased", grant->run.attempt, offer.worker_id}, RunState::kRunning);
  return grant;
}

Result<std::optional<EventRecord>> JobQueue::restart_if_other_physics(Connection& c, const RunRecord& run,
                                                                     const std::optional<CheckpointRecord>& checkpoint,
                                                                     const WorkerOffer& offer, int64_t now) {
  std::optional<EventRecord> event;
  const bool has_output = run.stored_steps > 0 || checkpoint.has_value();
  if (has_output && run.physics_version != offer.physics_version) {
    std::string message = "restarting from step 0: this worker runs physics version " +
                          std::to_string(offer.physics_version) + ", the " + std::to_string(run.stored_steps) +
                          " stored samples";
    if (checkpoint) message += " and the checkpoint at step " + std::to_string(checkpoint->step);
    message += run.physics_version > 0 ? " came from physics version " + std::to_string(run.physics_version) + " (" +
                                             run.engine_version + "); they are dropped"
                                       : " predate physics versions (unknown version); they are dropped";
    Status s = drop_samples_and_checkpoint(c, run.id);
    if (!s.is_ok()) return s;
    event = EventRecord{run.id, now, "restarted", run.attempt, message};
    s = add_event(c, *event);
    if (!s.is_ok()) return s;
  }
  ASSIGN_OR_RETURN(auto st, c.prepare("UPDATE runs SET engine_version = ?, physics_version = ? WHERE id = ?"));
  RETURN_IF_ERROR(st->bind_text(1, offer.engine_version).bind(2, int64_t{offer.physics_version}).bind(3, run.id).run());
  return event;
}

Result<std::optional<LeaseGrant>> JobQueue::acquire(const WorkerOffer& offer, int wait_ms) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::milliseconds(std::max(0, wait_ms));
  for (;;) {
    uint64_t generation;
    {
      std::lock_guard lock(wait_mu_);
      generation = queued_generation_;
    }
    auto r = try_acquire(offer);
    if (!r.is_ok() || r->has_value()) return r;
    std::unique_lock lock(wait_mu_);
    // Also poll every second, a safety net for a wake-up that was missed.
    const auto wake = std::min(deadline, std::chrono::steady_clock::now() + std::chrono::seconds(1));
    wait_cv_.wait_until(lock, wake, [&] { return queued_generation_ != generation || stop_waiting_; });
    if (stop_waiting_) return r;
    if (std::chrono::steady_clock::now() >= deadline && queued_generation_ == generation) return r;
  }
}

Result<HeartbeatResult> JobQueue::heartbeat(int64_t run_id, const std::string& lease_id) {
  HeartbeatResult out;
  const int64_t now = clock_();
  Status s = db_.write([&](Connection& c) {
    RETURN_IF_ERROR(server::check_lease(c, run_id, lease_id));
    ASSIGN_OR_RETURN(auto st, c.prepare("UPDATE runs SET lease_expires_ms = ? WHERE id = ? RETURNING cancel_requested, lease_owner"));
    RETURN_IF_ERROR(st->bind(1, now + options_.lease_ms).bind(2, run_id).step());
    out.cancel_requested = st->column_int(0) != 0;
    out.lease_owner = st->column_text(1);
    out.expires_ms = now + options_.lease_ms;
    return Status::ok();
  });
  if (!s.is_ok()) return s;
  return out;
}

Result<RunRecord> JobQueue::complete(int64_t run_id, const std::string& lease_id, const std::string& summary_json,
                                     std::optional<int64_t> final_steps) {
  RunRecord out;
  const int64_t now = clock_();
  Status s = db_.write([&](Connection& c) {
    RETURN_IF_ERROR(server::check_lease(c, run_id, lease_id));
    auto run = load_run(c, run_id);
    if (!run.is_ok()) return run.status();
    if (final_steps && *final_steps != run->stored_steps) {
      return Status::failed_precondition("final_steps: run " + std::to_string(run_id) + " has " +
                                         std::to_string(run->stored_steps) + " stored steps, got " +
                                         std::to_string(*final_steps));
    }
    auto st = c.prepare("UPDATE runs SET state = " + state_sql(RunState::kSucceeded) +
                        ", summary_json = ?, finished_ms = ?, lease_id = NULL, lease_expires_ms = NULL WHERE id = ?");
    if (!st.is_ok()) return st.status();
    Status u = (*st)->bind_text(1, summary_json).bind(2, now).bind(3, run_id).run();
    if (!u.is_ok()) return u;
    u = add_event(c, {run_id, now, "succeeded", run->attempt, ""});
    if (!u.is_ok()) return u;
    ASSIGN_OR_RETURN(auto done, load_run(c, run_id));
    out = done;
    return Status::ok();
  });
  if (!s.is_ok()) return s;
  emit({run_id, now, "succeeded", out.attempt, ""}, RunState::kSucceeded);
  return out;
}

Result<EventRecord> JobQueue::end_attempt(Connection& c, const RunRecord& run, const std::string& reason, bool retry,
                                          RunState* state_after) {
  const int64_t now = clock_();
  RunState next;
  std::string kind;
  if (run.cancel_requested) {
    next = RunState::kCancelled;
    kind = "cancelled";
  } else if (retry && run.attempt < run.max_attempts) {
    next = RunState::kQueued;
    kind = "requeued";
  } else {
    next = RunState::kFailed;
    kind = "failed";
  }
  const bool final = is_final(next);
  auto st = c.prepare(
      "UPDATE runs SET state = ?, lease_id = NULL, lease_owner = NULL, lease_expires_ms = NULL, "
      "error = ?, finished_ms = ? WHERE id = ?");
  if (!st.is_ok()) return st.status();
  Statement& q = **st;
  q.bind(1, int64_t{static_cast<int>(next)}).bind_text(2, reason);
  if (final) q.bind(3, now); else q.bind_null(3);
  Status s = q.bind(4, run.id).run();
  if (!s.is_ok()) return s;
  EventRecord e{run.id, now, kind, run.attempt, reason};
  s = add_event(c, e);
  if (!s.is_ok()) return s;
  *state_after = next;
  return e;
}

Result<RunRecord> JobQueue::fail(int64_t run_id, const std::string& lease_id, const std::string& reason,
                                 bool retryable) {
  RunRecord out;
  EventRecord event;
  RunState after = RunState::kFailed;
  Status s = db_.write([&](Connection& c) {
    RETURN_IF_ERROR(server::check_lease(c, run_id, lease_id));
    ASSIGN_OR_RETURN(auto run, load_run(c, run_id));
    ASSIGN_OR_RETURN(auto e, end_attempt(c, run, reason, retryable, &after));
    event = e;
    ASSIGN_OR_RETURN(auto done, load_run(c, run_id));
    out = done;
    return Status::ok();
  });
  if (!s.is_ok()) return s;
  emit(event, after);
  if (after == RunState::kQueued) notify_queued();
  return out;
}

Result<RunRecord> JobQueue::cancel(int64_t run_id) {
  RunRecord out;
  const int64_t now = clock_();
  EventRecord event;
  RunState after = RunState::kRunning;
  Status s = db_.write([&](Connection& c) {
    auto run = load_run(c, run_id);
    if (!run.is_ok()) return run.status();
    if (is_final(run->state)) {
      return Status::failed_precondition("run " + std::to_string(run_id) + " is already " + run_state_name(run->state));
    }
    const bool queued = run->state == RunState::kQueued;
    auto st = c.prepare(queued ? "UPDATE runs SET state = " + state_sql(RunState::kCancelled) +
                                     ", cancel_requested = 1, finished_ms = ?1 WHERE id = ?2"
                               : std::string("UPDATE runs SET cancel_requested = 1 WHERE id = ?2 AND ?1 = ?1"));
    if (!st.is_ok()) return st.status();
    Status u = (*st)->bind(1, now).bind(2, run_id).run();
    if (!u.is_ok()) return u;
    event = {run_id, now, queued ? "cancelled" : "cancel_requested", run->attempt, ""};
    after = queued ? RunState::kCancelled : run->state;
    u = add_event(c, event);
    if (!u.is_ok()) return u;
    ASSIGN_OR_RETURN(auto done, load_run(c, run_id));
    out = done;
    return Status::ok();
  });
  if (!s.is_ok()) return s;
  emit(event, after);
  return out;
}

Result<std::vector<int64_t>> JobQueue::reap_expired() {
  std::vector<int64_t> handled;
  std::vector<std::pair<EventRecord, RunState>> events;
  const int64_t now = clock_();
  Status s = db_.write([&](Connection& c) {
    auto st = c.prepare(std::string("SELECT ") + kRunColumns + " FROM runs WHERE state = " +
                        state_sql(RunState::kRunning) + " AND lease_expires_ms < ?");
    if (!st.is_ok()) return st.status();
    (*st)->bind(1, now);
    std::vector<RunRecord> expired;
    for (;;) {
      ASSIGN_OR_RETURN(auto row, (*st)->step());
      if (!row) break;
      expired.push_back(read_run_row(**st));
    }
    (*st)->reset();
    for (const RunRecord& run : expired) {
      const std::string reason = "lease of worker '" + run.lease_owner + "' expired (attempt " +
                                 std::to_string(run.attempt) + " of " + std::to_string(run.max_attempts) + ")";
      RunState after;
      auto e = end_attempt(c, run, reason, true, &after);
      if (!e.is_ok()) return e.status();
      events.emplace_back(*e, after);
      handled.push_back(run.id);
    }
    return Status::ok();
  });
  if (!s.is_ok()) return s;
  for (const auto& [e, after] : events) emit(e, after);
  if (!handled.empty()) notify_queued();
  return handled;
}

}  // namespace seaprop::server
