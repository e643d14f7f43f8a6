// ServiceHarness: real seaprop processes on loopback for integration tests.
//
// A harness owns a temporary directory with the SQLite file, the tokens
// (made with `seaprop-server token create`), a seaprop-server listening on a
// free port (port 0, read back from its log) and any number of
// seaprop-worker processes. Processes are killed when the harness goes away.
// Waiting is always on a condition with a deadline (wait_until), never a
// fixed sleep.
#pragma once

#include <sys/types.h>

#include <atomic>
#include <chrono>
#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "client/seaprop_client.h"

namespace seaprop::testing {

// A child process with stdout/stderr in files.
class Process {
 public:
  Process(std::vector<std::string> argv, const std::string& log_path);
  ~Process();
  pid_t pid() const { return pid_; }
  void signal(int sig);
  // Waits for the exit; returns the exit status (or 128 + signal).
  int wait();
  bool running();

 private:
  pid_t pid_ = -1;
  bool reaped_ = false;
  int status_ = 0;
};

// Polls `condition` every few milliseconds until it holds or `timeout` ends.
bool wait_until(const std::function<bool()>& condition, std::chrono::milliseconds timeout);

std::string read_file(const std::string& path);
std::string binary_path(const std::string& relative);  // under SEAPROP_BINARY_DIR
std::string source_path(const std::string& relative);  // under SEAPROP_SOURCE_DIR

struct ServerFlags {
  int lease_ms = 1500;
  int heartbeat_interval_ms = 250;
  int reaper_interval_ms = 100;
  std::vector<std::string> extra;
};

class ServiceHarness {
 public:
  explicit ServiceHarness(ServerFlags flags = {});
  ~ServiceHarness();

  void start_server();        // on the same port after the first start
  // The flags of the next start_server (e.g. a restart with another cap).
  ServerFlags& server_flags() { return flags_; }
  int kill_server(int sig);  // and waits for it; returns its exit status (Process::wait)
  pid_t server_pid() const { return server_->pid(); }
  // Starts a worker named `name`; returns its index.
  std::size_t start_worker(const std::string& name, std::vector<std::string> extra = {});
  Process& worker(std::size_t index) { return *workers_[index]; }
  std::size_t worker_count() const { return workers_.size(); }
  std::string worker_log(const std::string& name) const { return read_file(dir_ + "/worker-" + name + ".log"); }

  const std::string& dir() const { return dir_; }
  // The log of the server's latest start.
  std::string server_log() const;
  // The port of the metrics endpoint (the server started with
  // --metrics-listen; read back from its log as the gRPC port is); 0 without.
  int metrics_port() const;
  // The port of the web monitor (the server started with --http-listen),
  // read back from its log; 0 without.
  int http_port() const;
  std::string address() const { return "127.0.0.1:" + std::to_string(port_); }
  const std::string& user_token() const { return user_token_; }
  const std::string& worker_token() const { return worker_token_; }
  client::ClientConfig client_config(const std::string& token) const;
  client::SeapropClient& client() { return *client_; }

  // Runs the `seaprop` CLI with SEAPROP_SERVER/SEAPROP_TOKEN set; returns
  // the exit code and puts stdout/stderr into the strings.
  // `extra_env` ("NAME=value") is added to that environment.
  int run_cli(const std::vector<std::string>& args, std::string* out = nullptr, std::string* err = nullptr,
              const std::vector<std::string>& extra_env = {});

  // Creates the case in `path` on the server; returns its id.
  std::int64_t create_case(const std::string& path);
  std::int64_t submit(std::int64_t case_id, const std::vector<std::string>& overrides = {});
  v1::Run get_run(std::int64_t run_id);
  // Waits for a final state; returns the run.
  v1::Run wait_final(std::int64_t run_id, std::chrono::milliseconds timeout);

 private:
  std::string create_token(const std::string& role);

  ServerFlags flags_;
  std::string dir_;
  int port_ = 0;
  int server_starts_ = 0;
  std::string user_token_, worker_token_;
  std::unique_ptr<Process> server_;
  std::vector<std::unique_ptr<Process>> workers_;
  std::unique_ptr<client::SeapropClient> client_;
};

// Watches a run from step 0 on its own thread through server restarts (the
// client resumes from the last step it delivered, backoff <= 200 ms) and
// records every step it is sent, until the run's final state.
class RunWatcher {
 public:
  RunWatcher(const ServiceHarness& service, std::int64_t run_id);
  ~RunWatcher();
  // Waits for the watch to end; returns its status.
  grpc::Status join();
  std::int64_t steps_seen() const { return steps_seen_; }
  // After join(): whether the steps were 0, 1, ..., count - 1, each once.
  bool saw_each_step_once(std::int64_t count) const;
  const v1::Run& final_run() const { return final_; }  // after join()
  int reconnects() const { return reconnects_; }
  // The status that ended the first interrupted stream ("" if none).
  std::string first_interruption() const;

 private:
  std::vector<std::int64_t> steps_;
  std::atomic<std::int64_t> steps_seen_{0};
  std::atomic<int> reconnects_{0};
  mutable std::mutex interruption_mu_;
  std::string first_interruption_;
  v1::Run final_;
  grpc::Status status_;
  std::thread thread_;
};

// A plain HTTP/1.0 GET of http://127.0.0.1:port/path (as a Prometheus
// scrape) with extra request header lines ("Name: value"); status 0 when the
// connection failed.
struct HttpResponse {
  int status = 0;
  std::string headers;  // the response's header lines, as sent
  std::string body;
};
HttpResponse http_get(int port, const std::string& path, const std::vector<std::string>& headers = {});

// The series.csv and summary.json of a local `seaprop run` of `case_path`
// with `overrides` applied (written to dir/local).
struct LocalRun {
  std::string series_csv;
  std::string summary_json;
};
LocalRun run_locally(const std::string& case_path, const std::string& dir,
                     const std::vector<std::string>& overrides = {});

}  // namespace seaprop::testing
