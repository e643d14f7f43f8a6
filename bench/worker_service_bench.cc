// End-to-end service benchmarks with real processes on loopback (issue 3):
//   ingest   — a seaprop-worker process streams a 20-channel run into the
//              server (SQLite, synchronous=FULL commits); samples/s from the
//              run's started_at to finished_at. The worker runs the synthetic
//              backend (--run-model-as ad=synthetic) so that the figure is
//              the service's, not the engine's.
//   latency  — a pusher (WorkerService client, in this process) sends 2 000
//              samples/s in 10 ms batches stamped with their send time; 10
//              watchers (client library) record receipt − send; p50/p99/max.
//   memory   — 50 watchers of which 10 never read while a 20-channel run is
//              ingested; the server's peak resident set (VmHWM).
// Usage: worker_service_bench [ingest|latency|memory]... (default all)
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <thread>

#include "client/grpc_channel.h"
#include "seaprop/v1/worker_service.grpc.pb.h"
#include "tests/integration/service_harness.h"

namespace seaprop::testing {
namespace {

constexpr int kChannels = 20;

double seconds_between(const google::protobuf::Timestamp& a, const google::protobuf::Timestamp& b) {
  return double(b.seconds() - a.seconds()) + 1e-9 * double(b.nanos() - a.nanos());
}

double now_epoch_s() {
  return std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
}

long server_peak_rss_kb(pid_t pid) {
  std::ifstream status("/proc/" + std::to_string(pid) + "/status");
  std::string line;
  while (std::getline(status, line))
    if (line.starts_with("VmHWM:")) return std::stol(line.substr(6));
  return -1;
}

// A synthetic run of `samples` rows: the DTC calm case at a 1 kHz output.
std::vector<std::string> synthetic_overrides(long samples) {
  return {"numerics.time_step_s=0.001", "numerics.output_rate_hz=1000",
          "numerics.duration_s=" + std::to_string(double(samples - 1) / 1000.0)};
}

void bench_ingest() {
  ServiceHarness service(ServerFlags{15000, 3000, 1000, {}});
  const std::int64_t case_id = service.create_case(source_path("examples/dtc_calm.yaml"));
  const long samples = 1'000'000;
  const std::int64_t run_id = service.submit(case_id, synthetic_overrides(samples));
  service.start_worker("bench", {"--run-model-as", "ad=synthetic", "--batch-samples", "10000", "--batch-max-ms",
                                 "500", "--max-in-flight-batches", "8", "--log-level", "warn"});
  const v1::Run run = service.wait_final(run_id, std::chrono::seconds(600));
  const double wall_s = seconds_between(run.started_at(), run.finished_at());
  std::printf("ingest: %lld samples x %d channels in %.2f s = %.0f samples/s (%s, state %s)\n",
              static_cast<long long>(run.stored_steps()), kChannels, wall_s, double(run.stored_steps()) / wall_s,
              "seaprop-worker --run-model-as ad=synthetic --batch-samples 10000", v1::RunState_Name(run.state()).c_str());
}

struct Lease {
  std::int64_t run_id = 0;
  std::string lease_id;
};

Lease acquire(v1::WorkerService::Stub& stub, const std::string& token) {
  grpc::ClientContext context;
  client::prepare_context(context, token, 20000);
  v1::AcquireJobRequest request;
  request.set_worker_id("bench-pusher");
  request.add_models("ad");
  request.set_wait_ms(5000);
  v1::AcquireJobResponse job;
  if (!stub.AcquireJob(&context, request, &job).ok() || !job.has_job()) return {};
  return {job.lease().run_id(), job.lease().lease_id()};
}

// Pushes `samples` rows in batches of `rows`, one batch per `period`; channel 0 holds the send time.
void push(v1::WorkerService::Stub& stub, const std::string& token, const Lease& lease, long samples, int rows,
          std::chrono::microseconds period) {
  grpc::ClientContext context;
  client::prepare_context(context, token, 0);
  auto stream = stub.PushSamples(&context);
  std::thread reader([&] {
    v1::PushSamplesResponse ack;
    while (stream->Read(&ack)) {}
  });
  auto due = std::chrono::steady_clock::now();
  for (long step = 0; step < samples; step += rows) {
    std::this_thread::sleep_until(due);
    due += period;
    v1::PushSamplesRequest request;
    if (step == 0)
      for (int c = 0; c < kChannels; ++c) request.add_channels()->set_name("c" + std::to_string(c));
    auto* batch = request.mutable_batch();
    batch->set_run_id(lease.run_id);
    batch->set_lease_id(lease.lease_id);
    batch->set_first_step(step);
    batch->set_channel_count(kChannels);
    const double sent = now_epoch_s();
    for (long i = step; i < std::min(samples, step + rows); ++i) {
      batch->add_times_s(double(i) * 1e-3);
      batch->add_values(sent);
      for (int c = 1; c < kChannels; ++c) batch->add_values(std::sin(double(i + c)));
    }
    stream->Write(request);
  }
  stream->WritesDone();
  reader.join();
  (void)stream->Finish();
  grpc::ClientContext done;
  client::prepare_context(done, token, 10000);
  v1::CompleteJobRequest complete;
  complete.set_run_id(lease.run_id);
  complete.set_lease_id(lease.lease_id);
  complete.set_summary_json("{}");
  v1::Run run;
  (void)stub.CompleteJob(&done, complete, &run);
}

void bench_latency() {
  ServiceHarness service;
  const std::int64_t case_id = service.create_case(source_path("examples/dtc_calm.yaml"));
  const std::int64_t run_id = service.submit(case_id);
  auto stub = v1::WorkerService::NewStub(client::make_channel(service.client_config("")));
  const Lease lease = acquire(*stub, service.worker_token());
  std::vector<std::vector<double>> latencies(10);
  std::vector<std::thread> watchers;
  for (int w = 0; w < 10; ++w)
    watchers.emplace_back([&, w] {
      client::SeapropClient c(service.client_config(service.user_token()));
      client::WatchHandler handler;
      handler.on_samples = [&](const v1::SampleBatch& b) {
        latencies[w].push_back(now_epoch_s() - b.values(0));
        return true;
      };
      v1::Run final_run;
      (void)c.watch_run(run_id, 0, handler, &final_run);
    });
  // Watchers subscribe before the first push (their first batches are live).
  std::this_thread::sleep_for(std::chrono::milliseconds(500));
  push(*stub, service.worker_token(), lease, 20000, 20, std::chrono::microseconds(10000));
  for (auto& t : watchers) t.join();
  std::vector<double> all;
  for (auto& l : latencies) all.insert(all.end(), l.begin(), l.end());
  std::sort(all.begin(), all.end());
  if (all.empty()) return void(std::printf("latency: no samples received\n"));
  auto pct = [&](double p) { return 1e3 * all[std::min(all.size() - 1, std::size_t(p * double(all.size())))]; };
  std::printf("latency: 2000 samples/s (20-row batches every 10 ms), 10 watchers, %zu batch receipts: "
              "p50 %.2f ms, p99 %.2f ms, max %.2f ms\n", all.size(), pct(0.5), pct(0.99), 1e3 * all.back());
}

void bench_memory() {
  ServiceHarness service;
  const std::int64_t case_id = service.create_case(source_path("examples/dtc_calm.yaml"));
  const std::int64_t run_id = service.submit(case_id);
  auto stub = v1::WorkerService::NewStub(client::make_channel(service.client_config("")));
  const Lease lease = acquire(*stub, service.worker_token());
  // 10 watchers that open the stream and never read.
  auto run_stub = v1::RunService::NewStub(client::make_channel(service.client_config("")));
  std::vector<std::unique_ptr<grpc::ClientContext>> stalled_contexts;
  std::vector<std::unique_ptr<grpc::ClientReader<v1::WatchRunResponse>>> stalled;
  for (int i = 0; i < 10; ++i) {
    stalled_contexts.push_back(std::make_unique<grpc::ClientContext>());
    client::prepare_context(*stalled_contexts.back(), service.user_token(), 0);
    v1::WatchRunRequest request;
    request.set_run_id(run_id);
    stalled.push_back(run_stub->WatchRun(stalled_contexts.back().get(), request));
  }
  std::vector<std::thread> readers;
  std::atomic<long> received{0};
  for (int w = 0; w < 40; ++w)
    readers.emplace_back([&] {
      client::SeapropClient c(service.client_config(service.user_token()));
      client::WatchHandler handler;
      handler.on_samples = [&](const v1::SampleBatch& b) { received += b.times_s_size(); return true; };
      v1::Run final_run;
      (void)c.watch_run(run_id, 0, handler, &final_run);
    });
  const long samples = 500'000;
  push(*stub, service.worker_token(), lease, samples, 5000, std::chrono::microseconds(0));
  for (auto& t : readers) t.join();
  std::printf("memory: 50 watchers (10 never read), %ld samples x %d channels ingested: server peak RSS %.1f MB; "
              "readers received %ld rows\n", samples, kChannels, double(server_peak_rss_kb(service.server_pid())) / 1024.0,
              received.load());
  for (auto& c : stalled_contexts) c->TryCancel();
}

}  // namespace
}  // namespace seaprop::testing

int main(int argc, char** argv) {
  std::vector<std::string> which(argv + 1, argv + argc);
  if (which.empty()) which = {"ingest", "latency", "memory"};
  for (const auto& w : which) {
    if (w == "ingest") seaprop::testing::bench_ingest();
    else if (w == "latency") seaprop::testing::bench_latency();
    else if (w == "memory") seaprop::testing::bench_memory();
    else std::cerr << "unknown benchmark " << w << "\n";
  }
  return 0;
}
