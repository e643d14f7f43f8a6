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
//   ingest-metrics — ingest with the metrics endpoint on (--metrics-listen),
//              scraped over HTTP every 100 ms meanwhile: the counters' cost
//              (compare with ingest) and the scrape time (p50, max).
//   ingest-small — 1 and 8 workers streaming 500-row batches (a
//              transaction's fsync is the cost; concurrent streams share them).
//   memory100 — as memory with 100 watchers of which 20 never read.
//   catchup  — a watcher that starts after a 1e6-sample run ended: the time
//              to replay it, against raw GetSeries pages of the same rows.
// Usage: worker_service_bench [ingest|ingest-small|latency|memory|memory100|catchup|ingest-metrics]...
// (default all but ingest-metrics)
#include <algorithm>
#include <atomic>
#include <condition_variable>
#include <mutex>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <iterator>
#include <sstream>
#include <thread>

#include <unistd.h>

#include "bench/bench_lease.h"
#include "engine/common/version.h"
#include "client/grpc_channel.h"
#include "seaprop/v1/worker_service.grpc.pb.h"
#include "server/storage/allocator_tuning.h"
#include "server/storage/case_store.h"
#include "server/storage/migrations.h"
#include "server/storage/run_store.h"
#include "server/storage/sample_store.h"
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

// User + system CPU seconds a process has used so far.
double process_cpu_s(pid_t pid) {
  std::ifstream stat("/proc/" + std::to_string(pid) + "/stat");
  std::string text((std::istreambuf_iterator<char>(stat)), std::istreambuf_iterator<char>());
  std::istringstream fields(text.substr(text.rfind(')') + 2));  // after "pid (comm) "
  std::string field;
  double ticks = 0;
  for (int i = 3; i <= 15 && fields >> field; ++i)
    if (i == 14 || i == 15) ticks += std::stod(field);  // utime, stime
  return ticks / double(sysconf(_SC_CLK_TCK));
}

// A synthetic run of `samples` rows: the DTC calm case at a 1 kHz output.
std::vector<std::string> synthetic_overrides(long samples) {
  return {"numerics.time_step_s=0.001", "numerics.output_rate_hz=1000",
          "numerics.duration_s=" + std::to_string(double(samples - 1) / 1000.0)};
}

// Scrapes /metrics every 100 ms until stopped; the times and the last body.
class Scraper {
 public:
  explicit Scraper(int port)
      : thread_([this, port] {
          while (!stop_) {
            const auto t0 = std::chrono::steady_clock::now();
            HttpResponse r = http_get(port, "/metrics");
            const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
            if (r.status == 200) {
              times_ms_.push_back(ms);
              last_ = std::move(r.body);
            }
            std::this_thread::sleep_for(std::chrono::milliseconds(100));
          }
        }) {}
  // Stops; prints the scrape figures.
  void report() {
    stop_ = true;
    thread_.join();
    std::sort(times_ms_.begin(), times_ms_.end());
    if (times_ms_.empty()) return void(std::printf("scrape: no successful scrape\n"));
    std::printf("scrape: %zu scrapes of /metrics during ingest: p50 %.2f ms, max %.2f ms, %zu bytes\n",
                times_ms_.size(), times_ms_[times_ms_.size() / 2], times_ms_.back(), last_.size());
  }

 private:
  std::atomic<bool> stop_{false};
  std::vector<double> times_ms_;
  std::string last_;
  std::thread thread_;
};

constexpr int kIngestBatchRows = 10000;

// The in-run reference: the server's storage path alone in this process
// (append_samples, one write transaction per batch, synchronous=FULL as the
// server's default) on the same disk as the server's file, batches as the
// worker sends them. Samples/s of the writes only.
double storage_only_samples_per_s(const std::string& dir, long samples) {
  server::DatabaseOptions o;
  o.path = dir + "/storage_reference.db";
  o.synchronous = "FULL";
  auto db = std::move(server::Database::open(o)).value();
  (void)server::apply_migrations(*db, server::builtin_migrations());
  std::int64_t run = 0;
  (void)db->write([&](server::Connection& c) {
    auto cs = server::create_case(c, "reference", "spec", "{}", 1);
    server::NewRun r;
    r.case_id = cs->id;
    r.case_revision = 1;
    r.model = "ad";
    r.resolved_spec = "spec";
    run = *server::insert_run(c, r, 1);
    std::vector<server::ChannelInfo> ch;
    for (int i = 0; i < kChannels; ++i) ch.push_back({"ch" + std::to_string(i), "-", ""});
    return server::set_channels(c, run, ch);
  });
  double seconds = 0;
  for (long first = 0; first < samples; first += kIngestBatchRows) {
    server::SampleRows b;
    b.first_step = first;
    b.channel_count = kChannels;
    for (long i = first; i < std::min(samples, first + kIngestBatchRows); ++i) {
      b.times_s.push_back(1e-3 * double(i));
      for (int c = 0; c < kChannels; ++c) b.values.push_back(std::sin(1e-3 * double(i) * (c + 1)));
    }
    const auto t0 = std::chrono::steady_clock::now();
    (void)db->write([&](server::Connection& c) { return server::append_samples(c, run, b).status(); });
    seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  }
  return double(samples) / seconds;
}

std::vector<std::string> ingest_worker_flags(int batch_rows) {
  return {"--run-model-as", "ad=synthetic", "--batch-samples", std::to_string(batch_rows),
          "--max-in-flight-batches", "8", "--log-level", "warn"};
}

// `workers` workers, each streaming its own run of samples / workers rows
// at once; aggregate samples/s from the first start to the last finish.
double ingest_samples_per_s(ServiceHarness& service, std::int64_t case_id, long samples, int workers,
                            int batch_rows = kIngestBatchRows) {
  const std::size_t first_worker = service.worker_count();
  // The harness already sets --batch-max-ms 50; batches fill by count long before.
  for (int w = 0; w < workers; ++w) service.start_worker("bench" + std::to_string(first_worker + w), ingest_worker_flags(batch_rows));
  // The workers wait in AcquireJob, as a deployed pool does, before the runs
  // come: the window below times the streams, not 8 processes starting on
  // 2 cores (which took 0.3-0.5 s of a 1-2 s window).
  std::this_thread::sleep_for(std::chrono::seconds(1));
  std::vector<std::int64_t> runs;
  for (int w = 0; w < workers; ++w) runs.push_back(service.submit(case_id, synthetic_overrides(samples / workers)));
  double start = 1e300, end = -1e300;  // from the first run's start
  long stored = 0;
  std::string states;
  google::protobuf::Timestamp origin;
  for (auto id : runs) {
    const v1::Run run = service.wait_final(id, std::chrono::seconds(600));
    if (id == runs.front()) origin = run.started_at();
    start = std::min(start, seconds_between(origin, run.started_at()));
    end = std::max(end, seconds_between(origin, run.finished_at()));
    stored += run.stored_steps();
    if (run.state() != v1::SUCCEEDED) states += " " + std::to_string(id) + ":" + v1::RunState_Name(run.state());
  }
  if (!states.empty()) std::printf("ingest: runs not SUCCEEDED:%s\n", states.c_str());
  return double(stored) / (end - start);
}

void bench_ingest(bool metrics) {
  ServerFlags flags{15000, 3000, 1000, {}};
  if (metrics) flags.extra = {"--metrics-listen", "127.0.0.1:0"};
  ServiceHarness service(flags);
  std::unique_ptr<Scraper> scraper;
  if (metrics) scraper = std::make_unique<Scraper>(service.metrics_port());
  const long samples = 1'000'000;
  const double reference = storage_only_samples_per_s(service.dir(), samples);
  const double cpu0 = process_cpu_s(service.server_pid());
  const std::int64_t case_id = service.create_case(source_path("examples/dtc_calm.yaml"));
  const double one = ingest_samples_per_s(service, case_id, samples, 1);
  if (scraper) scraper->report();
  // CPU used, so that a figure from a busy machine can be judged.
  std::printf("ingest: server CPU %.2f s, worker CPU %.2f s (processes' totals)\n",
              process_cpu_s(service.server_pid()) - cpu0, process_cpu_s(service.worker(0).pid()));
  std::printf("ingest%s: %ld samples x %d channels, 1 worker: %.0f samples/s; storage alone (append_samples, "
              "synchronous=FULL, %d-row transactions, this process): %.0f samples/s; ratio %.2f (%s)\n",
              metrics ? " (metrics on, scraped)" : "", samples, kChannels, one, kIngestBatchRows, reference,
              one / reference,
              "seaprop-worker --run-model-as ad=synthetic --batch-samples 10000 --max-in-flight-batches 8");
  if (metrics) return;
  const double cpu8 = process_cpu_s(service.server_pid());
  const double eight = ingest_samples_per_s(service, case_id, samples, 8);
  std::printf("ingest: 8 workers, %ld samples each x %d channels: aggregate %.0f samples/s; ratio to 1 worker %.2f, "
              "to storage alone %.2f; server CPU %.2f s\n", samples / 8, kChannels, eight, eight / one,
              eight / reference, process_cpu_s(service.server_pid()) - cpu8);
}

// Batches of 500 rows, as a slow run's worker flushes them every
// --batch-max-ms: here the fsync per transaction, not the bytes, is the
// cost, and concurrent streams gain from sharing transactions (GroupCommit).
void bench_ingest_small_batches() {
  ServiceHarness service(ServerFlags{15000, 3000, 1000, {}});
  const long samples = 1'000'000;
  const std::int64_t case_id = service.create_case(source_path("examples/dtc_calm.yaml"));
  const double one = ingest_samples_per_s(service, case_id, samples, 1, 500);
  const double eight = ingest_samples_per_s(service, case_id, samples, 8, 500);
  std::printf("ingest-small: %ld samples x %d channels in 500-row batches: 1 worker %.0f samples/s, 8 workers "
              "aggregate %.0f samples/s; ratio 8 to 1 %.2f\n", samples, kChannels, one, eight, eight / one);
}

[[noreturn]] void fail(const std::string& what, const grpc::Status& status) {
  std::fprintf(stderr, "worker_service_bench: %s failed: %s\n", what.c_str(), status.error_message().c_str());
  std::exit(1);
}

using bench::acquire;
using bench::Lease;
using bench::LeaseKeeper;

// Pushes `samples` rows in batches of `rows`, one batch per `period`
// (0 = as fast as the acks allow); channel 0 holds the send time. Completes
// the run with final_steps so the server checks every step arrived.
void push(v1::WorkerService::Stub& stub, const std::string& token, const Lease& lease, long samples, int rows,
          std::chrono::microseconds period) {
  auto keeper = std::make_unique<LeaseKeeper>(stub, token, lease, std::chrono::milliseconds(200));
  grpc::ClientContext context;
  client::prepare_context(context, token, 0);
  auto stream = stub.PushSamples(&context);
  std::atomic<long> acked_rows{0};
  std::thread reader([&] {
    v1::PushSamplesResponse ack;
    while (stream->Read(&ack)) acked_rows = ack.durable_steps();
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
    if (!stream->Write(request)) break;
  }
  stream->WritesDone();
  reader.join();
  const grpc::Status pushed = stream->Finish();
  if (!pushed.ok()) fail("PushSamples", pushed);
  // Heartbeats end before the run does (bench_lease.h; a keeper living to
  // the end of this function raced CompleteJob's commit once, with latency
  // and memory run back to back).
  keeper.reset();
  grpc::ClientContext done;
  client::prepare_context(done, token, 10000);
  v1::CompleteJobRequest complete;
  complete.set_run_id(lease.run_id);
  complete.set_lease_id(lease.lease_id);
  complete.set_summary_json("{}");
  complete.set_final_steps(samples);
  v1::Run run;
  const grpc::Status completed = stub.CompleteJob(&done, complete, &run);
  if (!completed.ok()) fail("CompleteJob (" + std::to_string(acked_rows.load()) + " rows acknowledged)", completed);
}

// Leases long enough that a loaded machine's delayed heartbeat does not
// re-queue the run mid-measurement (lease expiry is not what is measured).
const ServerFlags kPatientLeases{10000, 1000, 500, {}};

void bench_latency() {
  ServiceHarness service(kPatientLeases);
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
  if (std::getenv("SEAPROP_BENCH_TRACE"))
    for (std::size_t i = 0; i < latencies[0].size(); ++i)
      if (latencies[0][i] > 0.02) std::printf("  watcher 0 receipt %zu: %.1f ms\n", i, 1e3 * latencies[0][i]);
  std::sort(all.begin(), all.end());
  if (all.empty()) return void(std::printf("latency: no samples received\n"));
  auto pct = [&](double p) { return 1e3 * all[std::min(all.size() - 1, std::size_t(p * double(all.size())))]; };
  std::printf("latency: 2000 samples/s (20-row batches every 10 ms), 10 watchers, %zu batch receipts: "
              "p50 %.2f ms, p99 %.2f ms, max %.2f ms\n", all.size(), pct(0.5), pct(0.99), 1e3 * all.back());
}

// `watchers` watchers of which `stalled` never read.
void bench_memory(int watchers, int stalled_count) {
  ServerFlags flags = kPatientLeases;
  // More watchers of one run than limits.watchers_per_run (64) allows by default.
  const std::string config = "/tmp/seaprop_memory_bench_" + std::to_string(::getpid()) + ".yaml";
  if (watchers > 64) {
    std::ofstream(config) << "limits:\n  watchers_per_run: " << watchers << "\n";
    flags.extra = {"--config", config};
  }
  ServiceHarness service(flags);
  const std::int64_t case_id = service.create_case(source_path("examples/dtc_calm.yaml"));
  const std::int64_t run_id = service.submit(case_id);
  auto stub = v1::WorkerService::NewStub(client::make_channel(service.client_config("")));
  const Lease lease = acquire(*stub, service.worker_token());
  // Watchers that open the stream and never read.
  auto run_stub = v1::RunService::NewStub(client::make_channel(service.client_config("")));
  std::vector<std::unique_ptr<grpc::ClientContext>> stalled_contexts;
  std::vector<std::unique_ptr<grpc::ClientReader<v1::WatchRunResponse>>> stalled;
  for (int i = 0; i < stalled_count; ++i) {
    stalled_contexts.push_back(std::make_unique<grpc::ClientContext>());
    client::prepare_context(*stalled_contexts.back(), service.user_token(), 0);
    v1::WatchRunRequest request;
    request.set_run_id(run_id);
    stalled.push_back(run_stub->WatchRun(stalled_contexts.back().get(), request));
  }
  std::vector<std::thread> readers;
  std::atomic<long> received{0};
  for (int w = 0; w < watchers - stalled_count; ++w)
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
  std::printf("memory: %d watchers (%d never read), %ld samples x %d channels ingested: server peak RSS %.1f MB; "
              "readers received %ld rows\n", watchers, stalled_count, samples, kChannels,
              double(server_peak_rss_kb(service.server_pid())) / 1024.0, received.load());
  for (auto& c : stalled_contexts) c->TryCancel();
  std::remove(config.c_str());
}

// A watcher that comes after a 1e6-sample run has ended: the time from its
// WatchRun to the final message (every stored sample replayed), against the
// server reading the same rows alone (GetSeries raw pages, the in-run
// reference of the storage read).
void bench_catchup() {
  ServiceHarness service(kPatientLeases);
  const std::int64_t case_id = service.create_case(source_path("examples/dtc_calm.yaml"));
  const std::int64_t run_id = service.submit(case_id);
  auto stub = v1::WorkerService::NewStub(client::make_channel(service.client_config("")));
  const Lease lease = acquire(*stub, service.worker_token());
  const long samples = 1'000'000;
  push(*stub, service.worker_token(), lease, samples, 10000, std::chrono::microseconds(0));
  client::SeapropClient c(service.client_config(service.user_token()));
  for (int rep = 0; rep < 3; ++rep) {
    long received = 0;
    client::WatchHandler handler;
    handler.on_samples = [&](const v1::SampleBatch& b) { received += b.times_s_size(); return true; };
    v1::Run final_run;
    const auto t0 = std::chrono::steady_clock::now();
    const grpc::Status status = c.watch_run(run_id, 0, handler, &final_run);
    const double watch_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    // The same rows as raw GetSeries pages (the server's read and one copy out).
    auto run_stub = v1::RunService::NewStub(client::make_channel(service.client_config("")));
    long paged = 0;
    const auto t1 = std::chrono::steady_clock::now();
    for (std::int64_t from = 0; from >= 0;) {
      grpc::ClientContext context;
      client::prepare_context(context, service.user_token(), 30000);
      v1::GetSeriesRequest request;
      request.set_run_id(run_id);
      request.set_from_step(from);
      v1::GetSeriesResponse response;
      const grpc::Status s = run_stub->GetSeries(&context, request, &response);
      if (!s.ok()) fail("GetSeries", s);
      paged += response.times_s_size();
      from = response.next_step() > 0 ? response.next_step() : -1;
    }
    const double series_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t1).count();
    std::printf("catch-up: a late watcher of a %ld-sample x %d-channel run: %ld samples in %.0f ms (%s); raw GetSeries "
                "pages of the same rows (reference): %ld samples in %.0f ms; ratio %.2f\n",
                samples, kChannels, received, watch_ms, status.ok() ? "OK" : status.error_message().c_str(), paged,
                series_ms, watch_ms / series_ms);
  }
}

}  // namespace
}  // namespace seaprop::testing

int main(int argc, char** argv) {
  // As seaprop-server does: the in-process storage reference must allocate
  // as the server does, or the ratio compares allocators, not the service.
  seaprop::server::tune_allocator_for_large_buffers();
  std::vector<std::string> which(argv + 1, argv + argc);
  if (which.empty()) which = {"ingest", "ingest-small", "latency", "memory", "memory100", "catchup"};
  for (const auto& w : which) {
    if (w == "ingest") seaprop::testing::bench_ingest(false);
    else if (w == "ingest-metrics") seaprop::testing::bench_ingest(true);
    else if (w == "ingest-small") seaprop::testing::bench_ingest_small_batches();
    else if (w == "latency") seaprop::testing::bench_latency();
    else if (w == "memory") seaprop::testing::bench_memory(50, 10);
    else if (w == "memory100") seaprop::testing::bench_memory(100, 20);
    else if (w == "catchup") seaprop::testing::bench_catchup();
    else std::cerr << "unknown benchmark " << w << "\n";
  }
  return 0;
}
