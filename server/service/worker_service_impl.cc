#include "server/service/worker_service_impl.h"

#include <spdlog/spdlog.h>

#include <cmath>

#include "server/service/proto_convert.h"
#include "server/service/push_samples_reactor.h"
#include "server/storage/log_store.h"
#include "server/storage/run_store.h"
#include "server/storage/sample_store.h"

namespace seaprop::server {

Status check_batch(const v1::SampleBatch& b, const Limits& limits) {
  const int64_t rows = b.times_s_size();
  if (rows > limits.batch_samples) {
    return Status::resource_exhausted("limits.batch_samples: the batch has " + std::to_string(rows) +
                                      " rows, limit " + std::to_string(limits.batch_samples));
  }
  if (b.channel_count() <= 0 || b.channel_count() > limits.channels) {
    return Status::invalid_argument("channel_count: must be 1..limits.channels (" + std::to_string(limits.channels) +
                                    "), got " + std::to_string(b.channel_count()));
  }
  if (rows == 0) return Status::invalid_argument("times_s: the batch has no rows");
  if (b.values_size() != rows * b.channel_count()) {
    return Status::invalid_argument("values: must have times_s_size * channel_count = " +
                                    std::to_string(rows * b.channel_count()) + " entries, got " +
                                    std::to_string(b.values_size()));
  }
  if (b.first_step() < 0) return Status::invalid_argument("first_step: must be >= 0");
  for (int64_t i = 0; i < rows; ++i) {
    if (!std::isfinite(b.times_s(i)) || (i > 0 && !(b.times_s(i) > b.times_s(i - 1)))) {
      return Status::invalid_argument("times_s[" + std::to_string(i) + "]: must be finite and increasing");
    }
  }
  return Status::ok();
}

namespace {

// Bounds of a worker's offer (AcquireJobRequest): names per list, ranks.
constexpr std::size_t kMaxOfferedNames = 32;
constexpr int kMaxOfferedRanks = 1 << 20;

// The request's offer, every list and name bounded.
Result<WorkerOffer> worker_offer(const v1::AcquireJobRequest& req) {
  auto check_names = [](const auto& names, const std::string& field) {
    if (static_cast<std::size_t>(names.size()) > kMaxOfferedNames)
      return Status::invalid_argument(field + ": at most " + std::to_string(kMaxOfferedNames) + " entries, got " +
                                      std::to_string(names.size()));
    for (const auto& name : names)
      if (name.empty() || name.size() > 64) return Status::invalid_argument(field + ": each must be 1..64 characters");
    return Status::ok();
  };
  RETURN_IF_ERROR(check_names(req.models(), "models"));
  if (req.backends_size() > static_cast<int>(kMaxOfferedNames))
    return Status::invalid_argument("backends: at most " + std::to_string(kMaxOfferedNames) + " entries");
  WorkerOffer offer{req.worker_id(), {req.models().begin(), req.models().end()}, req.engine_version(),
                    req.physics_version(), {}};
  for (int i = 0; i < req.backends_size(); ++i) {
    const v1::BackendOffer& b = req.backends(i);
    const std::string field = "backends[" + std::to_string(i) + "]";
    if (b.name().empty() || b.name().size() > 64) return Status::invalid_argument(field + ".name: must be 1..64 characters");
    RETURN_IF_ERROR(check_names(b.models(), field + ".models"));
    if (b.max_ranks() < 1 || b.max_ranks() > kMaxOfferedRanks)
      return Status::invalid_argument(field + ".max_ranks: must be 1.." + std::to_string(kMaxOfferedRanks) + ", got " +
                                      std::to_string(b.max_ranks()));
    offer.backends.push_back({b.name(), {b.models().begin(), b.models().end()}, b.max_ranks()});
  }
  return offer;
}

}  // namespace

grpc::Status WorkerServiceImpl::AcquireJob(grpc::ServerContext* ctx, const v1::AcquireJobRequest* req,
                                           v1::AcquireJobResponse* resp) {
  if (auto a = check_role(ctx, *state_.db, {Role::kWorker}); !a.ok()) return a;
  if (req->worker_id().empty() || req->worker_id().size() > 128) {
    return to_grpc(Status::invalid_argument("worker_id: must be 1..128 characters"));
  }
  if (req->engine_version().size() > 256) {
    return to_grpc(Status::invalid_argument("engine_version: must be at most 256 characters"));
  }
  if (req->physics_version() < 1) {
    return to_grpc(Status::invalid_argument("physics_version: must be >= 1 (the worker engine's physics version), got " +
                                            std::to_string(req->physics_version())));
  }
  auto offer = worker_offer(*req);
  if (!offer.is_ok()) return to_grpc(offer.status());
  state_.roster->saw(*offer);
  const int wait = std::clamp(req->wait_ms(), 0, state_.config.limits.acquire_wait_ms);
  auto grant = state_.queue->acquire(*offer, wait);
  if (!grant.is_ok()) return to_grpc(ctx, grant.status());
  if (!grant->has_value()) {
    resp->set_has_job(false);
    return grpc::Status::OK;
  }
  const LeaseGrant& g = **grant;
  if (ctx->IsCancelled()) {
    // The worker went away while its acquire call waited (it was stopped):
    // the run must not sit RUNNING until this lease expires. Give it back.
    auto released = state_.queue->fail(g.run.id, g.run.lease_id,
                                       "released: the worker's acquire call ended before the lease reached it", true);
    if (!released.is_ok()) spdlog::warn("event=release_failed run={} error=\"{}\"", g.run.id, released.status().message());
    return grpc::Status::CANCELLED;
  }
  if (state_.metrics) state_.metrics->leased(static_cast<double>(g.leased_ms - g.queued_since_ms) / 1000.0);
  resp->set_has_job(true);
  auto* lease = resp->mutable_lease();
  lease->set_run_id(g.run.id);
  lease->set_attempt(g.run.attempt);
  lease->set_lease_id(g.run.lease_id);
  to_timestamp(g.run.lease_expires_ms, lease->mutable_expires_at());
  lease->set_lease_ms(state_.queue->options().lease_ms);
  lease->set_heartbeat_interval_ms(state_.queue->options().heartbeat_interval_ms);
  resp->mutable_spec()->ParseFromString(g.resolved_spec);
  resp->set_model(g.run.model);
  resp->mutable_backend()->set_name(g.run.backend.name);
  resp->mutable_backend()->set_mesh(g.run.backend.mesh);
  resp->mutable_backend()->set_ranks(g.run.backend.ranks);
  resp->set_case_id(g.run.case_id);
  resp->set_case_revision(g.run.case_revision);
  if (g.checkpoint) {
    resp->mutable_checkpoint()->set_step(g.checkpoint->step);
    resp->mutable_checkpoint()->set_blob(g.checkpoint->blob);
  }
  resp->set_stored_steps(g.run.stored_steps);
  v1::Run tmp;
  to_proto(g.run, &tmp);
  *resp->mutable_channels() = tmp.channels();
  spdlog::info("event=leased run={} attempt={} worker={}", g.run.id, g.run.attempt, req->worker_id());
  return grpc::Status::OK;
}

grpc::Status WorkerServiceImpl::Heartbeat(grpc::ServerContext* ctx, const v1::HeartbeatRequest* req,
                                          v1::HeartbeatResponse* resp) {
  if (auto a = check_role(ctx, *state_.db, {Role::kWorker}); !a.ok()) return a;
  auto r = state_.queue->heartbeat(req->run_id(), req->lease_id());
  if (!r.is_ok()) return to_grpc(ctx, r.status());
  state_.roster->touch(r->lease_owner);
  resp->set_cancel_requested(r->cancel_requested);
  to_timestamp(r->expires_ms, resp->mutable_expires_at());
  return grpc::Status::OK;
}

grpc::ServerBidiReactor<v1::PushSamplesRequest, v1::PushSamplesResponse>* WorkerServiceImpl::PushSamples(
    grpc::CallbackServerContext* ctx) {
  return new PushSamplesReactor(ctx, state_, ingest_group_, commit_pool_, batches_awaiting_commit_);  // deletes itself (OnDone)
}

grpc::Status WorkerServiceImpl::SaveCheckpoint(grpc::ServerContext* ctx, const v1::SaveCheckpointRequest* req,
                                               v1::SaveCheckpointResponse* resp) {
  if (auto a = check_role(ctx, *state_.db, {Role::kWorker}); !a.ok()) return a;
  const auto size = static_cast<int64_t>(req->checkpoint().blob().size());
  if (size > state_.config.limits.checkpoint_bytes) {
    return to_grpc(Status::resource_exhausted("limits.checkpoint_bytes: the checkpoint is " + std::to_string(size) +
                                              " bytes, limit " + std::to_string(state_.config.limits.checkpoint_bytes)));
  }
  Status s = state_.db->write([&](Connection& c) {
    RETURN_IF_ERROR(check_lease(c, req->run_id(), req->lease_id()));
    ASSIGN_OR_RETURN(auto run, load_run(c, req->run_id()));
    if (req->checkpoint().step() < 0 || req->checkpoint().step() > run.stored_steps) {
      return Status::failed_precondition("checkpoint.step: must be 0..stored steps (" +
                                         std::to_string(run.stored_steps) + "), got " +
                                         std::to_string(req->checkpoint().step()));
    }
    return save_checkpoint(c, req->run_id(), run.attempt, req->checkpoint().step(), req->checkpoint().blob(), now_ms());
  });
  if (!s.is_ok()) return to_grpc(ctx, s);
  resp->set_step(req->checkpoint().step());
  return grpc::Status::OK;
}

grpc::Status WorkerServiceImpl::AppendLog(grpc::ServerContext* ctx, const v1::AppendLogRequest* req,
                                          v1::AppendLogResponse* resp) {
  if (auto a = check_role(ctx, *state_.db, {Role::kWorker}); !a.ok()) return a;
  const Limits& limits = state_.config.limits;
  if (static_cast<int64_t>(req->text().size()) > limits.log_chunk_bytes)
    return to_grpc(Status::resource_exhausted("limits.log_chunk_bytes: the chunk is " + std::to_string(req->text().size()) +
                                              " bytes, limit " + std::to_string(limits.log_chunk_bytes)));
  if (req->offset() < 0) return to_grpc(Status::invalid_argument("offset: must be >= 0"));
  int64_t total = 0;
  Status s = state_.db->write([&](Connection& c) {
    RETURN_IF_ERROR(check_lease(c, req->run_id(), req->lease_id()));
    ASSIGN_OR_RETURN(auto run, load_run(c, req->run_id()));
    ASSIGN_OR_RETURN(total, append_log(c, run.id, run.attempt, req->offset(), req->text(), limits.log_bytes));
    return Status::ok();
  });
  if (!s.is_ok()) return to_grpc(ctx, s);
  resp->set_total_bytes(total);
  return grpc::Status::OK;
}

grpc::Status WorkerServiceImpl::CompleteJob(grpc::ServerContext* ctx, const v1::CompleteJobRequest* req, v1::Run* resp) {
  if (auto a = check_role(ctx, *state_.db, {Role::kWorker}); !a.ok()) return a;
  if (static_cast<int64_t>(req->summary_json().size()) > state_.config.limits.summary_bytes) {
    return to_grpc(Status::resource_exhausted("limits.summary_bytes: the summary is " +
                                              std::to_string(req->summary_json().size()) + " bytes"));
  }
  std::optional<int64_t> final_steps;
  if (req->has_final_steps()) final_steps = req->final_steps();
  auto r = state_.queue->complete(req->run_id(), req->lease_id(), req->summary_json(), final_steps);
  if (!r.is_ok()) return to_grpc(ctx, r.status());
  spdlog::info("event=succeeded run={} attempt={} steps={}", r->id, r->attempt, r->stored_steps);
  to_proto(*r, resp);
  return grpc::Status::OK;
}

grpc::Status WorkerServiceImpl::FailJob(grpc::ServerContext* ctx, const v1::FailJobRequest* req, v1::Run* resp) {
  if (auto a = check_role(ctx, *state_.db, {Role::kWorker}); !a.ok()) return a;
  if (req->reason().size() > 4096) return to_grpc(Status::invalid_argument("reason: must be <= 4096 characters"));
  auto r = state_.queue->fail(req->run_id(), req->lease_id(), req->reason(), req->retryable());
  if (!r.is_ok()) return to_grpc(ctx, r.status());
  spdlog::info("event=attempt_ended run={} attempt={} state={} reason=\"{}\"", r->id, r->attempt,
               run_state_name(r->state), req->reason());
  to_proto(*r, resp);
  return grpc::Status::OK;
}

}  // namespace seaprop::server
