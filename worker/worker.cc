#include "worker/worker.h"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <thread>

#include "client/backoff.h"
#include "client/grpc_channel.h"
#include "engine/common/version.h"
#include "worker/engine_backend.h"
#include "worker/job_runner.h"

namespace seaprop::worker {

Worker::Worker(WorkerConfig config, std::vector<v1::BackendOffer> offers)
    : config_(std::move(config)), offers_(std::move(offers)) {
  for (const auto& offer : offers_)
    for (const auto& model : offer.models())
      if (std::find(models_.begin(), models_.end(), model) == models_.end()) models_.push_back(model);
  client::ClientConfig channel_config;
  channel_config.server = config_.server;
  channel_config.tls = config_.tls;
  channel_config.ca_file = config_.ca_file;
  channel_config.ca_pem = config_.ca_pem;
  auto channel = client::make_channel(channel_config);
  stub_ = v1::WorkerService::NewStub(channel);
  cases_ = v1::CaseService::NewStub(channel);
}

void Worker::request_shutdown() {
  shutdown_ = true;
  std::lock_guard lock(contexts_mutex_);
  for (auto* context : acquiring_) context->TryCancel();
}

bool Worker::acquire(v1::AcquireJobResponse* job) {
  v1::AcquireJobRequest request;
  request.set_worker_id(config_.name);
  for (const auto& model : models_) request.add_models(model);
  for (const auto& offer : offers_) *request.add_backends() = offer;
  request.set_engine_version(advertised_engine_version(config_));
  request.set_physics_version(kPhysicsVersion);
  request.set_concurrency(config_.concurrency);
  request.set_wait_ms(config_.acquire_wait_ms);
  client::Backoff backoff(std::chrono::milliseconds(config_.backoff_initial_ms),
                          std::chrono::milliseconds(config_.backoff_max_ms));
  while (!shutdown_) {
    grpc::ClientContext context;
    client::prepare_context(context, config_.token, config_.acquire_wait_ms + 10000);
    {
      std::lock_guard lock(contexts_mutex_);
      if (shutdown_) return false;
      acquiring_.insert(&context);
    }
    const grpc::Status status = stub_->AcquireJob(&context, request, job);
    {
      std::lock_guard lock(contexts_mutex_);
      acquiring_.erase(&context);
    }
    if (status.ok()) {
      if (job->has_job()) return true;
      backoff.reset();
      continue;
    }
    if (shutdown_) return false;
    const auto delay = backoff.next();
    spdlog::warn("event=acquire_failed worker={} delay_ms={} error=\"{}\"", config_.name, delay.count(),
                 client::describe(status));
    const auto until = std::chrono::steady_clock::now() + delay;
    while (!shutdown_ && std::chrono::steady_clock::now() < until)
      std::this_thread::sleep_for(std::min<std::chrono::steady_clock::duration>(std::chrono::milliseconds(20),
                                                                                 until - std::chrono::steady_clock::now()));
  }
  return false;
}

void Worker::slot_loop(int slot) {
  JobRunner runner(config_, config_.token, *stub_, *cases_, shutdown_);
  while (!shutdown_) {
    v1::AcquireJobResponse job;
    if (!acquire(&job)) break;
    spdlog::info("event=leased worker={} slot={} run={} attempt={} backend={} model={} checkpoint_step={}",
                 config_.name, slot, job.lease().run_id(), job.lease().attempt(), job.backend().name(), job.model(),
                 job.has_checkpoint() ? job.checkpoint().step() : 0);
    runner.run(job);
  }
}

int Worker::run() {
  std::string backends;
  for (const auto& offer : offers_) {
    std::string models;
    for (const auto& m : offer.models()) models += (models.empty() ? "" : ",") + m;
    backends += (backends.empty() ? "" : " ") + offer.name() + ":" + models + ":" + std::to_string(offer.max_ranks());
  }
  spdlog::info("event=start worker={} server={} concurrency={} backends={} engine_version={}", config_.name,
               config_.server, config_.concurrency, backends, advertised_engine_version(config_));
  std::vector<std::thread> slots;
  for (int i = 0; i < config_.concurrency; ++i) slots.emplace_back([this, i] { slot_loop(i); });
  for (auto& slot : slots) slot.join();
  spdlog::info("event=stop worker={}", config_.name);
  return 0;
}

}  // namespace seaprop::worker
