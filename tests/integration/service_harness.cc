#include "tests/integration/service_harness.h"

#include <arpa/inet.h>
#include <fcntl.h>
#include <netinet/in.h>
#include <signal.h>
#include <sys/socket.h>
#include <sys/time.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <regex>
#include <sstream>
#include <stdexcept>
#include <thread>

namespace seaprop::testing {
namespace {

pid_t spawn(const std::vector<std::string>& argv, const std::string& out_path, const std::string& err_path,
            const std::vector<std::string>& env) {
  const pid_t pid = fork();
  if (pid != 0) return pid;
  const int out = open(out_path.c_str(), O_WRONLY | O_CREAT | O_APPEND, 0644);
  const int err = open(err_path.c_str(), O_WRONLY | O_CREAT | O_APPEND, 0644);
  dup2(out, STDOUT_FILENO);
  dup2(err, STDERR_FILENO);
  for (const auto& e : env) putenv(const_cast<char*>(e.c_str()));
  std::vector<char*> args;
  for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  execv(args[0], args.data());
  _exit(127);
}

}  // namespace

Process::Process(std::vector<std::string> argv, const std::string& log_path)
    : pid_(spawn(argv, log_path, log_path, {})) {}

Process::~Process() {
  if (running()) signal(SIGKILL);
  wait();
}

void Process::signal(int sig) {
  if (pid_ > 0 && !reaped_) ::kill(pid_, sig);
}

int Process::wait() {
  if (!reaped_ && pid_ > 0) {
    waitpid(pid_, &status_, 0);
    reaped_ = true;
  }
  return WIFEXITED(status_) ? WEXITSTATUS(status_) : 128 + WTERMSIG(status_);
}

bool Process::running() {
  if (reaped_ || pid_ <= 0) return false;
  if (waitpid(pid_, &status_, WNOHANG) == pid_) reaped_ = true;
  return !reaped_;
}

bool wait_until(const std::function<bool()>& condition, std::chrono::milliseconds timeout) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (!condition()) {
    if (std::chrono::steady_clock::now() >= deadline) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return true;
}

std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::string binary_path(const std::string& relative) { return std::string(SEAPROP_BINARY_DIR) + "/" + relative; }
// SEAPROP_TEST_SERVER_BINARY and SEAPROP_TEST_WORKER_BINARY override the
// server and worker under test (e.g. a build of another revision, for a
// benchmark's before/after); default the ones in this build tree.
std::string binary_or_override(const char* variable, const std::string& relative) {
  const char* override_path = std::getenv(variable);
  return override_path && *override_path ? override_path : binary_path(relative);
}
std::string server_binary() { return binary_or_override("SEAPROP_TEST_SERVER_BINARY", "server/seaprop-server"); }

std::string source_path(const std::string& relative) { return std::string(SEAPROP_SOURCE_DIR) + "/" + relative; }

ServiceHarness::ServiceHarness(ServerFlags flags) : flags_(std::move(flags)) {
  char pattern[] = "/tmp/seaprop-it-XXXXXX";
  dir_ = mkdtemp(pattern);
  user_token_ = create_token("user");
  worker_token_ = create_token("worker");
  start_server();
  client_ = std::make_unique<client::SeapropClient>(client_config(user_token_));
}

ServiceHarness::~ServiceHarness() {
  workers_.clear();
  server_.reset();
  if (std::getenv("SEAPROP_KEEP_TEST_DIR") == nullptr) std::system(("rm -rf '" + dir_ + "'").c_str());
}

std::string ServiceHarness::create_token(const std::string& role) {
  const std::string out = dir_ + "/token-" + role;
  const pid_t pid = spawn({server_binary(), "token", "create", "--role", role, "--db",
                           dir_ + "/seaprop.db"},
                          out, dir_ + "/token.log", {});
  int status = 0;
  waitpid(pid, &status, 0);
  std::string token = read_file(out);
  while (!token.empty() && (token.back() == '\n' || token.back() == '\r')) token.pop_back();
  if (token.empty()) throw std::runtime_error("token create failed: " + read_file(dir_ + "/token.log"));
  return token;
}

void ServiceHarness::start_server() {
  const std::string log = dir_ + "/server-" + std::to_string(server_starts_++) + ".log";
  std::vector<std::string> argv = {server_binary(), "--db", dir_ + "/seaprop.db", "--listen",
                                   "127.0.0.1:" + std::to_string(port_), "--lease-ms",
                                   std::to_string(flags_.lease_ms), "--heartbeat-interval-ms",
                                   std::to_string(flags_.heartbeat_interval_ms), "--reaper-interval-ms",
                                   std::to_string(flags_.reaper_interval_ms)};
  argv.insert(argv.end(), flags_.extra.begin(), flags_.extra.end());
  server_ = std::make_unique<Process>(argv, log);
  const std::regex listening("event=listening .*port=([0-9]+)");
  std::smatch match;
  std::string text;
  const bool up = wait_until([&] {
    text = read_file(log);
    return std::regex_search(text, match, listening) || !server_->running();
  }, std::chrono::seconds(20));
  if (!up || !std::regex_search(text, match, listening)) throw std::runtime_error("server did not start: " + text);
  port_ = std::stoi(match[1]);
}

std::string ServiceHarness::server_log() const {
  return read_file(dir_ + "/server-" + std::to_string(server_starts_ - 1) + ".log");
}

int ServiceHarness::metrics_port() const {
  static const std::regex listening("event=metrics_listening .*port=([0-9]+)");
  const std::string text = server_log();
  std::smatch match;
  return std::regex_search(text, match, listening) ? std::stoi(match[1]) : 0;
}

int ServiceHarness::http_port() const {
  static const std::regex listening("event=http_listening .*port=([0-9]+)");
  const std::string text = server_log();
  std::smatch match;
  return std::regex_search(text, match, listening) ? std::stoi(match[1]) : 0;
}

HttpResponse http_get(int port, const std::string& path, const std::vector<std::string>& headers) {
  HttpResponse response;
  const int fd = socket(AF_INET, SOCK_STREAM, 0);
  if (fd < 0) return response;
  timeval timeout{10, 0};  // a stuck server fails the test instead of hanging it
  setsockopt(fd, SOL_SOCKET, SO_RCVTIMEO, &timeout, sizeof timeout);
  setsockopt(fd, SOL_SOCKET, SO_SNDTIMEO, &timeout, sizeof timeout);
  sockaddr_in addr{};
  addr.sin_family = AF_INET;
  addr.sin_port = htons(static_cast<uint16_t>(port));
  addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  std::string request = "GET " + path + " HTTP/1.0\r\nHost: 127.0.0.1\r\n";
  for (const std::string& h : headers) request += h + "\r\n";
  request += "\r\n";
  std::string raw;
  if (connect(fd, reinterpret_cast<sockaddr*>(&addr), sizeof addr) == 0 &&
      send(fd, request.data(), request.size(), 0) == static_cast<ssize_t>(request.size())) {
    char buffer[16384];
    for (ssize_t n; (n = recv(fd, buffer, sizeof buffer, 0)) > 0;) raw.append(buffer, static_cast<size_t>(n));
  }
  close(fd);
  // "HTTP/1.1 200 OK\r\n...headers...\r\n\r\nbody"; HTTP/1.0 ends the body at close.
  const std::size_t space = raw.find(' ');
  const std::size_t body = raw.find("\r\n\r\n");
  if (raw.rfind("HTTP/", 0) != 0 || space == std::string::npos || body == std::string::npos) return response;
  response.status = std::atoi(raw.c_str() + space + 1);
  response.headers = raw.substr(0, body);
  response.body = raw.substr(body + 4);
  return response;
}

int ServiceHarness::kill_server(int sig) {
  server_->signal(sig);
  return server_->wait();
}

std::size_t ServiceHarness::start_worker(const std::string& name, std::vector<std::string> extra) {
  std::vector<std::string> argv = {binary_or_override("SEAPROP_TEST_WORKER_BINARY", "worker/seaprop-worker"),
                                   "--server", address(), "--token",
                                   worker_token_, "--name", name};
  // The harness's defaults, unless `extra` sets the flag itself.
  const std::vector<std::pair<std::string, std::string>> defaults = {
      {"--acquire-wait-ms", "500"}, {"--backoff-max-ms", "300"}, {"--batch-max-ms", "50"}};
  for (const auto& [flag, value] : defaults)
    if (std::find(extra.begin(), extra.end(), flag) == extra.end()) argv.insert(argv.end(), {flag, value});
  argv.insert(argv.end(), extra.begin(), extra.end());
  workers_.push_back(std::make_unique<Process>(argv, dir_ + "/worker-" + name + ".log"));
  return workers_.size() - 1;
}

client::ClientConfig ServiceHarness::client_config(const std::string& token) const {
  client::ClientConfig config;
  config.server = address();
  config.token = token;
  return config;
}

int ServiceHarness::run_cli(const std::vector<std::string>& args, std::string* out, std::string* err,
                            const std::vector<std::string>& extra_env) {
  static int counter = 0;
  const std::string base = dir_ + "/cli-" + std::to_string(counter++);
  std::vector<std::string> argv = {binary_path("cli/seaprop")};
  argv.insert(argv.end(), args.begin(), args.end());
  std::vector<std::string> env = {"SEAPROP_SERVER=" + address(), "SEAPROP_TOKEN=" + user_token_, "HOME=" + dir_};
  env.insert(env.end(), extra_env.begin(), extra_env.end());
  const pid_t pid = spawn(argv, base + ".out", base + ".err", env);
  int status = 0;
  waitpid(pid, &status, 0);
  if (out) *out = read_file(base + ".out");
  if (err) *err = read_file(base + ".err");
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

std::int64_t ServiceHarness::create_case(const std::string& path) {
  std::string out, err;
  if (run_cli({"case", "create", path}, &out, &err) != 0) throw std::runtime_error("case create: " + err);
  return std::stoll(out);
}

std::int64_t ServiceHarness::submit(std::int64_t case_id, const std::vector<std::string>& overrides) {
  v1::SubmitRunRequest request;
  request.set_case_id(case_id);
  request.set_model(v1::MODEL_KIND_ACTUATOR_DISK);
  for (const auto& o : overrides) request.add_overrides(o);
  v1::Run run;
  const grpc::Status status = client_->submit_run(request, &run);
  if (!status.ok()) throw std::runtime_error("submit: " + status.error_message());
  return run.id();
}

v1::Run ServiceHarness::get_run(std::int64_t run_id) {
  v1::Run run;
  (void)client_->get_run(run_id, &run);
  return run;
}

v1::Run ServiceHarness::wait_final(std::int64_t run_id, std::chrono::milliseconds timeout) {
  v1::Run run;
  wait_until([&] {
    run = get_run(run_id);
    return run.state() == v1::SUCCEEDED || run.state() == v1::FAILED || run.state() == v1::CANCELLED;
  }, timeout);
  return run;
}

LocalRun run_locally(const std::string& case_path, const std::string& dir,
                     const std::vector<std::string>& overrides) {
  const std::string out_dir = dir + "/local";
  std::vector<std::string> argv = {binary_path("cli/seaprop"), "run", case_path, "--quiet", "--out", out_dir};
  for (const auto& o : overrides) argv.insert(argv.end(), {"--set", o});
  const pid_t pid = spawn(argv, dir + "/local.out", dir + "/local.err", {});
  int status = 0;
  waitpid(pid, &status, 0);
  return {read_file(out_dir + "/series.csv"), read_file(out_dir + "/summary.json")};
}

RunWatcher::RunWatcher(const ServiceHarness& service, std::int64_t run_id) {
  thread_ = std::thread([this, config = service.client_config(service.user_token()), run_id] {
    client::RetryPolicy retry;
    retry.max_backoff = std::chrono::milliseconds(200);
    client::SeapropClient watcher(config, retry);
    client::WatchHandler handler;
    handler.on_samples = [this](const v1::SampleBatch& b) {
      for (int i = 0; i < b.times_s_size(); ++i) steps_.push_back(b.first_step() + i);
      steps_seen_ = static_cast<std::int64_t>(steps_.size());
      return true;
    };
    handler.on_reconnect = [this](std::int64_t, const grpc::Status& why) {
      if (reconnects_++ == 0) {
        std::lock_guard lock(interruption_mu_);
        first_interruption_ = std::to_string(why.error_code()) + " " + why.error_message();
      }
    };
    status_ = watcher.watch_run(run_id, 0, handler, &final_);
  });
}

RunWatcher::~RunWatcher() {
  if (thread_.joinable()) thread_.join();
}

grpc::Status RunWatcher::join() {
  if (thread_.joinable()) thread_.join();
  return status_;
}

std::string RunWatcher::first_interruption() const {
  std::lock_guard lock(interruption_mu_);
  return first_interruption_;
}

bool RunWatcher::saw_each_step_once(std::int64_t count) const {
  if (static_cast<std::int64_t>(steps_.size()) != count) return false;
  for (std::size_t i = 0; i < steps_.size(); ++i)
    if (steps_[i] != static_cast<std::int64_t>(i)) return false;
  return true;
}

}  // namespace seaprop::testing
