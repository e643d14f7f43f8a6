// The web monitor's latency and cost (issue 17 item 3), real processes on
// loopback:
//   latency — a pusher (WorkerService client in this process, as in
//             worker_service_bench) sends 1000 samples/s of the 7 charted
//             channels in 20-row batches every 20 ms, recording each batch's
//             wall-clock send time; headless chromium shows the run page,
//             which records, for every SSE update it draws, the wall-clock
//             time after the chart update (window.seaprop.drawn). Latency of
//             an update = drawn − send time of the batch holding its newest
//             step; also of its oldest step (what ChartFeed's 100 ms
//             collection adds). Median, p99, max over the updates.
//   cpu     — the server's CPU time (utime + stime, /proc/PID/stat) over the
//             same push with no stream, then with 20 SSE clients (raw HTTP
//             readers) reading it: (difference) / 20 = CPU per SSE client.
// Usage: worker_web_latency_bench [latency|cpu]... (default both). Needs
// Debian's chromium for latency.
#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <memory>
#include <mutex>
#include <thread>

#include "bench/bench_lease.h"
#include "client/grpc_channel.h"
#include "engine/common/version.h"
#include "seaprop/v1/worker_service.grpc.pb.h"
#include "tests/integration/headless_browser.h"

namespace seaprop::testing {
namespace {

const std::vector<std::string> kChannels = {"thrust", "torque", "KT", "KQ", "speed", "heave", "pitch"};
constexpr long kSamples = 20000;  // 20 s at 1000 samples/s
constexpr int kRows = 20;
constexpr auto kPeriod = std::chrono::milliseconds(20);

[[noreturn]] void fail(const std::string& what) {
  std::fprintf(stderr, "worker_web_latency_bench: %s\n", what.c_str());
  std::exit(1);
}

int64_t wall_ms() {
  return std::chrono::duration_cast<std::chrono::milliseconds>(std::chrono::system_clock::now().time_since_epoch())
      .count();
}

using bench::acquire;
using bench::Lease;
using bench::LeaseKeeper;

// Pushes kSamples rows, kRows per kPeriod, heartbeating; returns each batch's
// send time by its first step. Completes the run.
std::map<long, int64_t> push(v1::WorkerService::Stub& stub, const std::string& token, const Lease& lease) {
  auto keeper = std::make_unique<LeaseKeeper>(stub, token, lease, std::chrono::milliseconds(200));
  std::map<long, int64_t> sent;
  grpc::ClientContext context;
  client::prepare_context(context, token, 0);
  auto stream = stub.PushSamples(&context);
  std::thread reader([&] {
    v1::PushSamplesResponse ack;
    while (stream->Read(&ack)) {
    }
  });
  auto due = std::chrono::steady_clock::now();
  for (long step = 0; step < kSamples; step += kRows) {
    std::this_thread::sleep_until(due);
    due += kPeriod;
    v1::PushSamplesRequest request;
    if (step == 0)
      for (const auto& name : kChannels) request.add_channels()->set_name(name);
    auto* batch = request.mutable_batch();
    batch->set_run_id(lease.run_id);
    batch->set_lease_id(lease.lease_id);
    batch->set_first_step(step);
    batch->set_channel_count(static_cast<int>(kChannels.size()));
    for (long i = step; i < step + kRows; ++i) {
      batch->add_times_s(double(i) * 1e-3);
      for (size_t c = 0; c < kChannels.size(); ++c) batch->add_values(std::sin(1e-3 * double(i) * double(c + 1)));
    }
    sent[step] = wall_ms();
    if (!stream->Write(request)) fail("PushSamples: stream broken");
  }
  stream->WritesDone();
  reader.join();
  if (!stream->Finish().ok()) fail("PushSamples failed");
  keeper.reset();  // before CompleteJob (bench_lease.h)
  grpc::ClientContext c;
  client::prepare_context(c, token, 10000);
  v1::CompleteJobRequest complete;
  complete.set_run_id(lease.run_id);
  complete.set_lease_id(lease.lease_id);
  complete.set_summary_json("{}");
  complete.set_final_steps(kSamples);
  v1::Run run;
  if (!stub.CompleteJob(&c, complete, &run).ok()) fail("CompleteJob failed");
  return sent;
}

double cpu_seconds(pid_t pid) {
  std::ifstream in("/proc/" + std::to_string(pid) + "/stat");
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::istringstream fields(text.substr(text.rfind(')') + 2));
  std::string field;
  long utime = 0, stime = 0;
  for (int i = 3; i <= 15 && fields >> field; ++i) {
    if (i == 14) utime = std::stol(field);
    if (i == 15) stime = std::stol(field);
  }
  return double(utime + stime) / double(sysconf(_SC_CLK_TCK));
}

double percentile(std::vector<double> v, double p) {
  std::sort(v.begin(), v.end());
  return v[std::min(v.size() - 1, static_cast<size_t>(p * double(v.size())))];
}

const ServerFlags kFlags{10000, 1000, 500, {"--http-listen", "127.0.0.1:0"}};

void bench_latency() {
  ServiceHarness service(kFlags);
  std::string why;
  auto browser = HeadlessBrowser::launch(service.dir(), 1400, 1000, &why);
  if (!browser) fail(why);
  const std::int64_t run_id = service.submit(service.create_case(source_path("examples/dtc_calm.yaml")));
  auto stub = v1::WorkerService::NewStub(client::make_channel(service.client_config("")));
  const Lease lease = acquire(*stub, service.worker_token());
  const std::string base = "http://127.0.0.1:" + std::to_string(service.http_port());
  if (!log_in(*browser, base, "/runs/" + std::to_string(run_id), service.user_token())) fail("log in");
  // The page's stream is open (its header came) before the first push.
  if (!browser->wait_for("window.seaprop && seaprop.run", std::chrono::seconds(10))) fail("page did not load");
  const auto sent = push(*stub, service.worker_token(), lease);
  if (!browser->wait_for("seaprop.final !== null", std::chrono::seconds(30))) fail("page did not finish");
  const nlohmann::json drawn = browser->evaluate("seaprop.drawn");
  const auto send_time = [&](long step) { return std::prev(sent.upper_bound(step))->second; };
  std::vector<double> newest, oldest;
  for (const auto& d : drawn) {
    const long first = d[0], next = d[1];
    const double at = d[3].get<double>();
    newest.push_back(at - double(send_time(next - 1)));
    oldest.push_back(at - double(send_time(first)));
  }
  if (newest.empty()) fail("no update drawn");
  std::printf(
      "latency: 1000 samples/s x 7 channels (20-row batches every 20 ms), run page in headless chromium, "
      "%zu updates drawn (%ld samples): push -> drawn, newest sample of an update: median %.0f ms, p99 %.0f "
      "ms, max %.0f ms; oldest sample: median %.0f ms, p99 %.0f ms\n",
      newest.size(), kSamples, percentile(newest, 0.5), percentile(newest, 0.99), percentile(newest, 1.0),
      percentile(oldest, 0.5), percentile(oldest, 0.99));
}

// A raw SSE client: reads the stream until it ends.
void read_stream(int port, std::int64_t run_id, const std::string& token, std::atomic<long>* bytes) {
  const int fd = socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in addr{};
  addr.sin_family = AF_INET;
  addr.sin_port = htons(static_cast<uint16_t>(port));
  addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  if (connect(fd, reinterpret_cast<sockaddr*>(&addr), sizeof addr) != 0) fail("SSE connect");
  const std::string request = "GET /api/runs/" + std::to_string(run_id) +
                              "/stream HTTP/1.1\r\nHost: 127.0.0.1\r\nAuthorization: Bearer " + token + "\r\n\r\n";
  if (send(fd, request.data(), request.size(), 0) < 0) fail("SSE send");
  char buffer[16384];
  for (ssize_t n; (n = recv(fd, buffer, sizeof buffer, 0)) > 0;) {
    *bytes += n;
    if (std::string_view(buffer, static_cast<size_t>(n)).find("event: final") != std::string_view::npos) break;
  }
  close(fd);
}

double push_cpu(int clients) {
  ServiceHarness service(kFlags);
  const std::int64_t run_id = service.submit(service.create_case(source_path("examples/dtc_calm.yaml")));
  auto stub = v1::WorkerService::NewStub(client::make_channel(service.client_config("")));
  const Lease lease = acquire(*stub, service.worker_token());
  std::atomic<long> bytes{0};
  std::vector<std::thread> readers;
  for (int i = 0; i < clients; ++i)
    readers.emplace_back(read_stream, service.http_port(), run_id, service.user_token(), &bytes);
  std::this_thread::sleep_for(std::chrono::milliseconds(500));  // the streams are open
  const double before = cpu_seconds(service.server_pid());
  push(*stub, service.worker_token(), lease);
  for (auto& t : readers) t.join();
  const double cpu = cpu_seconds(service.server_pid()) - before;
  std::printf("cpu: %d SSE clients: server CPU %.2f s over the 20 s push (%.1f %% of a core), %.1f MB streamed\n",
              clients, cpu, 100 * cpu / 20.0, double(bytes) / 1e6);
  return cpu;
}

void bench_cpu() {
  const double none = push_cpu(0);
  const int n = 20;
  const double with = push_cpu(n);
  std::printf("cpu: per SSE client %.3f s over 20 s = %.2f %% of a core (1000 samples/s x 7 channels)\n",
              (with - none) / n, 100 * (with - none) / n / 20.0);
}

}  // namespace
}  // namespace seaprop::testing

int main(int argc, char** argv) {
  std::vector<std::string> which(argv + 1, argv + argc);
  if (which.empty()) which = {"latency", "cpu"};
  for (const auto& w : which) {
    if (w == "latency")
      seaprop::testing::bench_latency();
    else if (w == "cpu")
      seaprop::testing::bench_cpu();
    else
      return std::fprintf(stderr, "usage: worker_web_latency_bench [latency|cpu]...\n"), 2;
  }
  return 0;
}
