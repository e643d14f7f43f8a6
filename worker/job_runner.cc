#include "worker/job_runner.h"

#include <spdlog/spdlog.h>

#include <thread>

#include "client/backoff.h"
#include "client/grpc_channel.h"
#include "worker/case_artifacts.h"
#include "worker/engine_backend.h"
#include "worker/engine_pump.h"
#include "worker/sample_uploader.h"

namespace seaprop::worker {
namespace {
// After a shutdown request, how long the worker keeps trying to deliver its
// last batch and release the lease before it exits anyway.
constexpr auto kShutdownGrace = std::chrono::seconds(10);
// How long final calls (complete, fail) are retried while the server is down.
constexpr auto kFinalCallWindow = std::chrono::seconds(120);
// The solver log: shipped about once a second in chunks of this size (below
// the server's limits.log_chunk_bytes), and at most this many chunks more
// when the attempt ends.
constexpr auto kLogInterval = std::chrono::seconds(1);
constexpr std::size_t kLogChunkBytes = 64 << 10;
constexpr int kFinalLogChunks = 16;
}  // namespace

JobRunner::JobRunner(const WorkerConfig& config, const std::string& token, v1::WorkerService::Stub& stub,
                     v1::CaseService::Stub& cases, const std::atomic<bool>& shutdown)
    : config_(config), token_(token), stub_(stub), cases_(cases), shutdown_(shutdown) {}

template <typename Call>
grpc::Status JobRunner::call_with_retry(Call call) {
  client::Backoff backoff(std::chrono::milliseconds(config_.backoff_initial_ms),
                          std::chrono::milliseconds(config_.backoff_max_ms));
  const auto give_up = std::chrono::steady_clock::now() + (shutdown_ ? kShutdownGrace : kFinalCallWindow);
  while (true) {
    grpc::ClientContext context;
    client::prepare_context(context, token_, 10000);
    const grpc::Status status = call(context);
    // A full server storage (CompleteJob stores the summary) clears when space is freed.
    const bool retryable = client::is_transient(status) || client::is_storage_full(context, status);
    if (status.ok() || !retryable || std::chrono::steady_clock::now() >= give_up) return status;
    std::this_thread::sleep_for(backoff.next());
  }
}

void JobRunner::heartbeat_loop(JobState& state, const v1::Lease& lease, const std::atomic<bool>& done) {
  int interval_ms = config_.heartbeat_ms > 0 ? config_.heartbeat_ms : lease.heartbeat_interval_ms();
  if (interval_ms <= 0) interval_ms = std::max(100, lease.lease_ms() / 3);
  std::unique_lock lock(state.mutex);
  while (!done) {
    state.cv.wait_for(lock, std::chrono::milliseconds(interval_ms), [&] { return done.load(); });
    if (done) break;
    if (shutdown_ && state.stop == StopReason::kNone) state.request_stop(StopReason::kShutdown);
    v1::HeartbeatRequest request;
    request.set_run_id(lease.run_id());
    request.set_lease_id(lease.lease_id());
    request.set_sim_time_s(state.sim_time_s);
    lock.unlock();
    grpc::ClientContext context;
    client::prepare_context(context, token_, std::max(1000, interval_ms));
    v1::HeartbeatResponse response;
    const grpc::Status status = stub_.Heartbeat(&context, request, &response);
    lock.lock();
    if (status.ok() && response.cancel_requested() && !state.cancel_requested) {
      state.cancel_requested = true;
      state.request_stop(StopReason::kCancelled);
    } else if (lease_gone(status)) {
      state.lease_lost = true;
      state.request_stop(StopReason::kLeaseLost);
    } else if (!status.ok()) {
      spdlog::warn("event=heartbeat_failed run={} error=\"{}\"", lease.run_id(), client::describe(status));
    }
  }
}

bool JobRunner::ship_log(const v1::Lease& lease, const EngineBackend& engine, std::int64_t* offset) {
  v1::AppendLogRequest request;
  request.set_text(engine.log_since(*offset, kLogChunkBytes));
  if (request.text().empty()) return false;
  request.set_run_id(lease.run_id());
  request.set_lease_id(lease.lease_id());
  request.set_offset(*offset);
  grpc::ClientContext context;
  client::prepare_context(context, token_, 10000);
  v1::AppendLogResponse response;
  const grpc::Status status = stub_.AppendLog(&context, request, &response);
  if (!status.ok()) {
    spdlog::warn("event=append_log_failed run={} offset={} error=\"{}\"", lease.run_id(), *offset, client::describe(status));
    return false;
  }
  *offset = response.total_bytes();
  return true;
}

void JobRunner::log_loop(JobState& state, const v1::Lease& lease, const EngineBackend& engine,
                         const std::atomic<bool>& done) {
  std::int64_t offset = 0;
  {
    std::unique_lock lock(state.mutex);
    while (!done) {
      state.cv.wait_for(lock, kLogInterval, [&] { return done.load(); });
      lock.unlock();
      while (ship_log(lease, engine, &offset)) {}
      lock.lock();
    }
  }
  for (int chunk = 0; chunk < kFinalLogChunks && ship_log(lease, engine, &offset); ++chunk) {}
}

void JobRunner::fail(const v1::Lease& lease, const std::string& reason, bool retryable) {
  v1::FailJobRequest request;
  request.set_run_id(lease.run_id());
  request.set_lease_id(lease.lease_id());
  request.set_reason(reason.substr(0, 4096));
  request.set_retryable(retryable);
  v1::Run run;
  const grpc::Status status =
      call_with_retry([&](grpc::ClientContext& c) { return stub_.FailJob(&c, request, &run); });
  if (!status.ok())
    spdlog::warn("event=fail_job_failed run={} error=\"{}\"", lease.run_id(), client::describe(status));
}

void JobRunner::finish(JobState& /*state*/, const v1::Lease& lease, const std::string& summary_json,
                       std::int64_t final_steps) {
  v1::CompleteJobRequest request;
  request.set_run_id(lease.run_id());
  request.set_lease_id(lease.lease_id());
  request.set_summary_json(summary_json);
  request.set_final_steps(final_steps);
  v1::Run run;
  const grpc::Status status =
      call_with_retry([&](grpc::ClientContext& c) { return stub_.CompleteJob(&c, request, &run); });
  if (!status.ok())
    spdlog::error("event=complete_failed run={} error=\"{}\"", lease.run_id(), client::describe(status));
}

Result<std::unique_ptr<EngineBackend>> JobRunner::create_backend(const v1::AcquireJobResponse& job) {
  const v1::Lease& lease = job.lease();
  const std::string model = effective_model(config_, job.model());
  ASSIGN_OR_RETURN(const v1::CaseSpec spec,
                   localise_case_artifacts(job.spec(), config_.artifact_cache_dir, [&](const std::string& sha256) {
                     v1::GetArtifactRequest request;
                     request.set_sha256(sha256);
                     v1::GetArtifactResponse artifact;
                     const grpc::Status status = call_with_retry(
                         [&](grpc::ClientContext& c) { return cases_.GetArtifact(&c, request, &artifact); });
                     if (!status.ok())
                       return Result<std::string>(Status::not_found("GetArtifact: " + client::describe(status)));
                     return Result<std::string>(std::move(*artifact.mutable_content()));
                   }));
  BackendJob backend_job;
  backend_job.backend = job.backend().name().empty() ? "builtin" : job.backend().name();
  backend_job.model = model;
  backend_job.spec = spec;
  backend_job.mesh = job.backend().mesh();
  backend_job.ranks = std::max(1, job.backend().ranks());
  backend_job.run_id = lease.run_id();
  backend_job.attempt = lease.attempt();
  ASSIGN_OR_RETURN(std::unique_ptr<EngineBackend> backend, EngineBackendRegistry::create(backend_job));
  if (!job.has_checkpoint()) return backend;
  const Status restored = backend->restore(job.checkpoint().blob());
  if (restored.is_ok() && backend->next_output_step() == job.checkpoint().step()) {
    spdlog::info("event=resumed run={} attempt={} step={}", lease.run_id(), lease.attempt(), job.checkpoint().step());
    return backend;
  }
  // An unreadable checkpoint (another format, another case): start over.
  // The server has already dropped output of another physics version
  // (JobQueue::restart_if_other_physics), so what it still stores is this
  // physics version's and the recomputed steps arrive as duplicates of it.
  spdlog::warn("event=checkpoint_rejected run={} error=\"{}\"", lease.run_id(), restored.message());
  backend.reset();  // before its successor: both may use the same scratch directory
  return EngineBackendRegistry::create(backend_job);
}

JobOutcome JobRunner::run(const v1::AcquireJobResponse& job) {
  const v1::Lease& lease = job.lease();
  JobState state;
  state.durable_steps = job.stored_steps();
  std::atomic<bool> done{false};
  // The lease is renewed from the start: fetching the hull artifact and
  // building the engine (the strip-theory solution of a fine hull; any of it
  // on a loaded or sanitizer-slowed machine) can outlast the lease, which
  // would then expire before the first sample (found under TSan).
  std::thread heartbeat([&] { heartbeat_loop(state, lease, done); });
  auto created = create_backend(job);
  if (!created.is_ok()) {  // end the attempt now rather than when the lease expires
    stop_heartbeat(state, done, heartbeat);
    // Unavailable (e.g. this worker's OpenFOAM is broken): another attempt, perhaps elsewhere, may succeed.
    fail(lease, created.status().message(), created.status().code() == StatusCode::kUnavailable);
    return {StopReason::kEngineError, created.status().message()};
  }
  EngineBackend& engine = **created;
  std::vector<v1::Channel> channels;
  for (const auto& info : engine.channels()) {
    v1::Channel channel;
    channel.set_name(info.name);
    channel.set_unit(info.unit);
    channel.set_description(info.description);
    channels.push_back(channel);
  }

  std::thread log_shipper([&] { log_loop(state, lease, engine, done); });
  EnginePump pump(config_, engine, state, lease.run_id(), lease.lease_id(), lease.attempt());
  SampleUploader uploader(config_, token_, stub_, state, lease.run_id(), lease.lease_id(), channels);
  pump.start();
  std::thread watch_shutdown([&] {
    std::unique_lock lock(state.mutex);
    while (!done && !shutdown_) state.cv.wait_for(lock, std::chrono::milliseconds(50));
    if (shutdown_ && !done) {
      state.request_stop(StopReason::kShutdown);
      uploader.set_deadline(std::chrono::steady_clock::now() + kShutdownGrace);
    }
  });
  uploader.run();
  {
    std::lock_guard lock(state.mutex);
    if (state.lease_lost || state.stop == StopReason::kServerRejected) state.request_stop(StopReason::kLeaseLost);
  }
  pump.join();
  stop_heartbeat(state, done, heartbeat);
  log_shipper.join();
  watch_shutdown.join();
  return end_attempt(state, lease, engine);
}

void JobRunner::stop_heartbeat(JobState& state, std::atomic<bool>& done, std::thread& heartbeat) {
  {
    std::lock_guard lock(state.mutex);
    done = true;
    state.cv.notify_all();
  }
  heartbeat.join();
}

JobOutcome JobRunner::end_attempt(JobState& state, const v1::Lease& lease, EngineBackend& engine) {
  JobOutcome outcome{state.stop, state.error.message()};
  const bool all_durable = state.outbox.empty() && state.unacked.empty();
  if (state.lease_lost) outcome.reason = StopReason::kLeaseLost;
  switch (outcome.reason) {
    case StopReason::kFinished: {
      auto summary = engine.summary_json();
      if (!all_durable) fail(lease, "released: not every batch was acknowledged", true);
      else if (summary.is_ok()) finish(state, lease, summary.value(), engine.total_output_steps());
      else fail(lease, "summary: " + summary.status().message(), false);
      break;
    }
    case StopReason::kCancelled: fail(lease, "cancelled by user", false); break;
    case StopReason::kShutdown: fail(lease, "released: worker shutting down", true); break;
    // Unavailable: a failure that need not recur (a solver killed by a signal); the attempt limit decides.
    case StopReason::kEngineError:
      fail(lease, outcome.message, state.error.code() == StatusCode::kUnavailable);
      break;
    case StopReason::kServerRejected: fail(lease, "server rejected samples: " + outcome.message, false); break;
    case StopReason::kLeaseLost:
    case StopReason::kNone: break;
  }
  spdlog::info("event=job_end run={} attempt={} reason={} steps={}", lease.run_id(), lease.attempt(),
               stop_reason_name(outcome.reason), state.durable_steps);
  return outcome;
}

}  // namespace seaprop::worker
