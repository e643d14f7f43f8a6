// seaprop-server: the gRPC server of seaprop (docs/architecture.md).
//
//   seaprop-server [--config FILE] [--listen ADDR] [--db PATH] ...   serve
//   seaprop-server token create --role user|worker [--name N] --db PATH
//   seaprop-server backup --db PATH --out FILE          online backup (WAL)
//
// Settings come from the YAML config file, then flags override them; see
// --help and deploy/server.example.yaml. Exit codes: 0 after a clean
// shutdown (SIGINT/SIGTERM), 1 bad configuration, 2 storage/migration error
// (a corrupt database file among them: PRAGMA quick_check runs at every
// start), 3 the listen address (or metrics.listen, http.listen) could not be
// bound.
#include <grpcpp/ext/proto_server_reflection_plugin.h>
#include <grpcpp/grpcpp.h>
#include <grpcpp/health_check_service_interface.h>
#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

#include <CLI/CLI.hpp>
#include <cstdio>
#include <ctime>
#include <csignal>
#include <iostream>
#include <thread>

#include "engine/common/file_reader.h"
#include "server/auth/token_store.h"
#include "server/config/server_config.h"
#include "server/fanout/sample_fanout.h"
#include "server/http/web_monitor.h"
#include "server/metrics/metrics_endpoint.h"
#include "server/metrics/server_metrics.h"
#include "server/queue/job_queue.h"
#include "server/queue/lease_reaper.h"
#include "server/service/case_service_impl.h"
#include "server/service/run_service_impl.h"
#include "server/service/server_state.h"
#include "server/service/worker_service_impl.h"
#include "server/storage/allocator_tuning.h"
#include "server/storage/backup.h"
#include "server/storage/migrations.h"

namespace seaprop::server {
namespace {

Result<std::unique_ptr<Database>> open_database(const ServerConfig& cfg) {
  DatabaseOptions opts;
  opts.path = cfg.db_path;
  opts.synchronous = cfg.synchronous;
  opts.reader_connections = cfg.reader_connections;
  opts.max_page_count = cfg.max_page_count;
  auto db = Database::open(opts);
  const auto refuse = [](const Status& s) {
    return s.code() == StatusCode::kDataLoss
               ? Status::data_loss(s.message() + "; refusing to serve it (restore a copy made with "
                                                 "`seaprop-server backup`)")
               : s;
  };
  if (!db.is_ok()) return refuse(db.status());
  // Before migrations: a damaged file is neither changed nor served.
  const auto check_start = std::chrono::steady_clock::now();
  if (Status s = (*db)->quick_check(); !s.is_ok()) return refuse(s);
  const auto check_ms = std::chrono::duration_cast<std::chrono::milliseconds>(std::chrono::steady_clock::now() -
                                                                              check_start).count();
  ASSIGN_OR_RETURN(auto version, apply_migrations(**db, builtin_migrations()));
  spdlog::info("event=storage_ready db={} schema_version={} synchronous={} max_page_count={} quick_check_ms={}",
               cfg.db_path, version, cfg.synchronous, cfg.max_page_count, check_ms);
  return db;
}

Result<std::shared_ptr<grpc::ServerCredentials>> credentials(const ServerConfig& cfg) {
  if (cfg.tls_cert.empty()) return grpc::InsecureServerCredentials();
  // An unreadable or empty PEM is an error naming the key and the path
  // (gRPC would only fail to listen).
  ASSIGN_OR_RETURN(auto key, read_setting_file("tls.key", cfg.tls_key));
  ASSIGN_OR_RETURN(auto cert, read_setting_file("tls.cert", cfg.tls_cert));
  grpc::SslServerCredentialsOptions ssl;
  ssl.pem_key_cert_pairs.push_back({key, cert});
  return grpc::SslServerCredentials(ssl);
}

// SIGINT and SIGTERM: blocked in every thread, awaited by serve().
sigset_t shutdown_signals() {
  sigset_t set;
  sigemptyset(&set);
  sigaddset(&set, SIGINT);
  sigaddset(&set, SIGTERM);
  return set;
}

// How long calls in flight at SIGTERM may run on before gRPC cancels them;
// with the shutdown of the fan-out the server exits within about this time.
constexpr auto kShutdownGrace = std::chrono::milliseconds(500);

// The metrics endpoint when metrics.listen is set: bound before the gRPC
// listener so that a bad address stops the start-up before anything is
// served. Null without metrics.listen or when binding failed (*failed set).
std::unique_ptr<MetricsEndpoint> start_metrics(const ServerConfig& cfg, const ServerMetrics* metrics, bool* failed) {
  *failed = false;
  if (metrics == nullptr) return nullptr;
  auto endpoint = MetricsEndpoint::start(cfg.metrics_listen, *metrics);
  if (!endpoint.is_ok()) {
    spdlog::critical("event=listen_failed metrics.listen={} error=\"{}\"", cfg.metrics_listen,
                     endpoint.status().message());
    *failed = true;
    return nullptr;
  }
  spdlog::info("event=metrics_listening listen={} port={} path=/metrics", cfg.metrics_listen, (*endpoint)->port());
  return std::move(*endpoint);
}

// The web monitor when http.listen is set (server/http/); null without it.
// *failed when it cannot start (exit 3 for an address, 2 for TLS files).
std::unique_ptr<WebMonitor> start_web(ServerState& state, int* failed) {
  *failed = 0;
  if (state.config.http_listen.empty()) return nullptr;
  auto web = WebMonitor::start(state);
  if (!web.is_ok()) {
    spdlog::critical("event=listen_failed http.listen={} error=\"{}\"", state.config.http_listen,
                     web.status().message());
    *failed = web.status().code() == StatusCode::kUnavailable ? 3 : 2;
    return nullptr;
  }
  const char* scheme = (*web)->tls() ? "https" : "http";
  spdlog::info("event=http_listening listen={} port={} url={}://{}/runs", state.config.http_listen, (*web)->port(),
               scheme, state.config.http_listen.substr(0, state.config.http_listen.rfind(':')) + ":" +
                           std::to_string((*web)->port()));
  return std::move(*web);
}

int serve(const ServerConfig& cfg) {
  auto creds = credentials(cfg);
  if (!creds.is_ok()) {
    spdlog::critical("event=startup_failed error=\"{}\"", creds.status().message());
    return 2;
  }
  auto db = open_database(cfg);
  if (!db.is_ok()) {
    spdlog::critical("event=startup_failed error=\"{}\"", db.status().message());
    return 2;
  }
  JobQueue queue(**db, QueueOptions{cfg.lease_ms, cfg.heartbeat_interval_ms});
  DatabaseSampleSource source(**db);
  FanoutOptions fopts;
  fopts.buffer_rows = cfg.limits.watcher_buffer_rows;
  fopts.max_watchers_per_run = cfg.limits.watchers_per_run;
  SampleFanout fanout(source, fopts);
  connect_queue_to_fanout(queue, fanout);
  std::unique_ptr<ServerMetrics> metrics;
  if (!cfg.metrics_listen.empty()) metrics = std::make_unique<ServerMetrics>(**db, fanout);
  bool metrics_failed = false;
  std::unique_ptr<MetricsEndpoint> metrics_endpoint = start_metrics(cfg, metrics.get(), &metrics_failed);
  if (metrics_failed) return 3;
  ServerState state{cfg, db->get(), &queue, &fanout};
  state.metrics = metrics.get();
  CaseServiceImpl cases(state);
  RunServiceImpl runs(state);
  WorkerServiceImpl workers(state);
  int web_failed = 0;
  std::unique_ptr<WebMonitor> web = start_web(state, &web_failed);
  if (web_failed != 0) return web_failed;

  grpc::EnableDefaultHealthCheckService(true);
  grpc::reflection::InitProtoReflectionServerBuilderPlugin();
  grpc::ServerBuilder builder;
  int port = 0;
  builder.AddListeningPort(cfg.listen, *creds, &port);
  builder.SetMaxReceiveMessageSize(static_cast<int>(cfg.limits.message_bytes));
  builder.SetMaxSendMessageSize(static_cast<int>(cfg.limits.message_bytes));
  builder.RegisterService(&cases);
  builder.RegisterService(&runs);
  builder.RegisterService(&workers);
  if (metrics) builder.experimental().SetInterceptorCreators(metrics->rpc().interceptor_creators());
  std::unique_ptr<grpc::Server> server = builder.BuildAndStart();
  if (!server || port == 0) {
    spdlog::critical("event=listen_failed listen={}", cfg.listen);
    return 3;
  }
  LeaseReaper reaper(queue, cfg.reaper_interval_ms, metrics.get());
  spdlog::info("event=listening listen={} port={} tls={}", cfg.listen, port, !cfg.tls_cert.empty());

  int sig = 0;
  const sigset_t set = shutdown_signals();
  sigwait(&set, &sig);
  spdlog::info("event=shutdown signal={}", sig);
  const auto shutdown_start = std::chrono::steady_clock::now();
  // Watches end at once with UNAVAILABLE (their clients resume from their
  // last step); no new call is accepted from here on. Unary calls in flight
  // finish; a worker's PushSamples stream is cancelled at the deadline, after
  // the batch it is committing (nothing acknowledged is lost, and the worker
  // resends from its last acknowledged step).
  fanout.shutdown();
  // Idle workers' AcquireJob long-polls return now, without a run.
  queue.stop_waiting();
  reaper.stop();
  // The web monitor's streams have ended with the fan-out; its idle
  // keep-alive connections close within 1 s, while gRPC's grace runs.
  std::thread web_stop([&web] {
    if (web) web->stop();
  });
  server->Shutdown(std::chrono::system_clock::now() + kShutdownGrace);
  web_stop.join();
  spdlog::info("event=shutdown_complete ms={}", std::chrono::duration_cast<std::chrono::milliseconds>(
                                                     std::chrono::steady_clock::now() - shutdown_start).count());
  return 0;
}

// The database for a maintenance command; null (the error printed) when it
// cannot be opened.
std::unique_ptr<Database> open_for_maintenance(const ServerConfig& cfg) {
  auto db = open_database(cfg);
  if (db.is_ok()) return std::move(*db);
  std::cerr << db.status().message() << "\n";
  return nullptr;
}

int token_create(const ServerConfig& cfg, const std::string& role_text, const std::string& name) {
  auto role = parse_role(role_text);
  if (!role.is_ok()) {
    std::cerr << role.status().message() << "\n";
    return 1;
  }
  auto db = open_for_maintenance(cfg);
  if (!db) return 2;
  auto token = create_token(*db, *role, name);
  if (!token.is_ok()) {
    std::cerr << token.status().message() << "\n";
    return 2;
  }
  std::cout << *token << "\n";
  return 0;
}

// `token list`: id, role, name and creation time; the tokens themselves are
// not stored, so they cannot be shown.
int token_list(const ServerConfig& cfg) {
  auto db = open_for_maintenance(cfg);
  if (!db) return 2;
  auto tokens = list_tokens(*db);
  if (!tokens.is_ok()) {
    std::cerr << tokens.status().message() << "\n";
    return 2;
  }
  std::printf("%-6s %-7s %-24s %s\n", "id", "role", "name", "created (UTC)");
  for (const TokenRecord& t : *tokens) {
    const std::time_t seconds = static_cast<std::time_t>(t.created_ms / 1000);
    char when[32];
    std::strftime(when, sizeof when, "%Y-%m-%d %H:%M:%S", std::gmtime(&seconds));
    std::printf("%-6lld %-7s %-24s %s\n", static_cast<long long>(t.id), role_name(t.role), t.name.c_str(), when);
  }
  return 0;
}

int token_revoke(const ServerConfig& cfg, int64_t id) {
  auto db = open_for_maintenance(cfg);
  if (!db) return 2;
  if (Status s = revoke_token(*db, id); !s.is_ok()) {
    std::cerr << "seaprop-server token revoke: " << s.message() << "\n";
    return s.code() == StatusCode::kNotFound ? 1 : 2;
  }
  std::printf("token %lld revoked: it no longer authenticates\n", static_cast<long long>(id));
  return 0;
}

int backup(const ServerConfig& cfg, const std::string& out, const BackupOptions& options) {
  auto report = backup_database(cfg.db_path, out, options);
  if (!report.is_ok()) {
    std::cerr << "seaprop-server backup: " << report.status().message() << "\n";
    return report.status().code() == StatusCode::kInvalidArgument ? 1 : 2;
  }
  std::printf("backup: %s -> %s: %lld pages, %.1f MiB in %d steps, copy %.2f s, quick_check %.2f s\n",
              cfg.db_path.c_str(), out.c_str(), static_cast<long long>(report->pages),
              static_cast<double>(report->bytes) / (1 << 20), report->steps, report->copy_s, report->check_s);
  return 0;
}

// The maintenance sub-commands and what they were given.
struct Maintenance {
  CLI::App* token_create = nullptr;
  CLI::App* token_list = nullptr;
  CLI::App* token_revoke = nullptr;
  std::string role, name = "unnamed";
  int64_t token_id = 0;
  CLI::App* backup = nullptr;
  std::string backup_out;
  BackupOptions backup_options;
};

void add_maintenance_commands(CLI::App& app, Maintenance& m) {
  auto* token_cmd = app.add_subcommand("token", "manage bearer tokens");
  m.token_create = token_cmd->add_subcommand("create", "create a token and print it (shown once)");
  m.token_create->add_option("--role", m.role, "user or worker (or admin)")->required();
  m.token_create->add_option("--name", m.name, "a label for the token")->capture_default_str();
  m.token_list = token_cmd->add_subcommand("list", "list the stored tokens: id, role, name, created");
  m.token_revoke = token_cmd->add_subcommand("revoke", "delete a token by id (token list): it stops authenticating");
  m.token_revoke->add_option("id", m.token_id, "the token's id")->required();
  token_cmd->require_subcommand(1);
  // Parent options (--db, --config) may follow the sub-command.
  token_cmd->fallthrough();
  for (CLI::App* sub : {m.token_create, m.token_list, m.token_revoke}) sub->fallthrough();
  m.backup = app.add_subcommand("backup",
                                "copy the database (--db) to a new file while a server may be using it, with "
                                "SQLite's online backup; start a server on the copy to restore it");
  m.backup->add_option("--out", m.backup_out, "the backup file to create (must not exist)")->required();
  m.backup->add_option("--pages-per-step", m.backup_options.pages_per_step,
                       "64 KiB pages copied per step")->capture_default_str();
  m.backup->add_option("--pause-ms", m.backup_options.pause_ms, "pause between steps")->capture_default_str();
  m.backup->fallthrough();
}

}  // namespace
}  // namespace seaprop::server

int main(int argc, char** argv) {
  using namespace seaprop::server;
  tune_allocator_for_large_buffers();
  // Block the shutdown signals in every thread; serve() waits for them.
  const sigset_t set = shutdown_signals();
  pthread_sigmask(SIG_BLOCK, &set, nullptr);

  ServerConfig defaults, flags;
  CLI::App app{"seaprop-server: gRPC server storing cases and runs in SQLite, with a job queue for workers"};
  std::string config_path;
  app.add_option("--config", config_path, "YAML config file (keys: see deploy/server.example.yaml)");
  auto* o_listen = app.add_option("--listen", flags.listen, "listen address host:port (config: listen)")->capture_default_str();
  auto* o_db = app.add_option("--db", flags.db_path, "SQLite database file (config: storage.path)")->capture_default_str();
  auto* o_insecure = app.add_flag("--allow-insecure", flags.allow_insecure,
                                  "allow plain text on a non-loopback address (config: allow_insecure)");
  auto* o_cert = app.add_option("--tls-cert", flags.tls_cert, "TLS certificate PEM (config: tls.cert)");
  auto* o_key = app.add_option("--tls-key", flags.tls_key, "TLS private key PEM (config: tls.key)");
  auto* o_log = app.add_option("--log-level", flags.log_level, "trace|debug|info|warn|error (config: log_level)")->capture_default_str();
  auto* o_sync = app.add_option("--synchronous", flags.synchronous,
                                "SQLite synchronous: FULL (survives power loss) or NORMAL (survives process crash) "
                                "(config: storage.synchronous)")->capture_default_str();
  auto* o_lease = app.add_option("--lease-ms", flags.lease_ms, "lease duration (config: queue.lease_ms)")->capture_default_str();
  auto* o_hb = app.add_option("--heartbeat-interval-ms", flags.heartbeat_interval_ms,
                              "heartbeat period suggested to workers (config: queue.heartbeat_interval_ms)")->capture_default_str();
  auto* o_reap = app.add_option("--reaper-interval-ms", flags.reaper_interval_ms,
                                "lease reaper period (config: queue.reaper_interval_ms)")->capture_default_str();
  auto* o_att = app.add_option("--max-attempts", flags.default_max_attempts,
                               "default attempts per run (config: queue.default_max_attempts)")->capture_default_str();
  auto* o_pages = app.add_option("--max-page-count", flags.max_page_count,
                                 "cap of the database file in 64 KiB pages, 0 = none; beyond it writes fail "
                                 "RESOURCE_EXHAUSTED (config: storage.max_page_count)")->capture_default_str();
  auto* o_metrics = app.add_option("--metrics-listen", flags.metrics_listen,
                                   "serve Prometheus metrics on http://ADDR/metrics (host:port; off when unset; a "
                                   "non-loopback address needs --allow-insecure) (config: metrics.listen)");
  auto* o_http = app.add_option("--http-listen", flags.http_listen,
                                "serve the web monitor on http://ADDR/runs (host:port; off when unset; HTTPS with "
                                "--tls-cert/--tls-key; plain HTTP off loopback needs --allow-insecure) "
                                "(config: http.listen)");
  app.footer("Limits (limits.*) are set in the config file; see deploy/server.example.yaml.");
  Maintenance maintenance;
  add_maintenance_commands(app, maintenance);
  CLI11_PARSE(app, argc, argv);

  ServerConfig cfg = defaults;
  if (!config_path.empty()) {
    seaprop::Status s = load_config_file(config_path, &cfg);
    if (!s.is_ok()) {
      std::cerr << "seaprop-server: " << s.message() << "\n";
      return 1;
    }
  }
  if (o_listen->count()) cfg.listen = flags.listen;
  if (o_db->count()) cfg.db_path = flags.db_path;
  if (o_insecure->count()) cfg.allow_insecure = flags.allow_insecure;
  if (o_cert->count()) cfg.tls_cert = flags.tls_cert;
  if (o_key->count()) cfg.tls_key = flags.tls_key;
  if (o_log->count()) cfg.log_level = flags.log_level;
  if (o_sync->count()) cfg.synchronous = flags.synchronous;
  if (o_lease->count()) cfg.lease_ms = flags.lease_ms;
  if (o_hb->count()) cfg.heartbeat_interval_ms = flags.heartbeat_interval_ms;
  if (o_reap->count()) cfg.reaper_interval_ms = flags.reaper_interval_ms;
  if (o_att->count()) cfg.default_max_attempts = flags.default_max_attempts;
  if (o_pages->count()) cfg.max_page_count = flags.max_page_count;
  if (o_metrics->count()) cfg.metrics_listen = flags.metrics_listen;
  if (o_http->count()) cfg.http_listen = flags.http_listen;
  spdlog::set_default_logger(spdlog::stderr_color_mt("seaprop-server"));
  spdlog::set_level(spdlog::level::from_str(cfg.log_level));
  if (maintenance.token_create->parsed()) return token_create(cfg, maintenance.role, maintenance.name);
  if (maintenance.token_list->parsed()) return token_list(cfg);
  if (maintenance.token_revoke->parsed()) return token_revoke(cfg, maintenance.token_id);
  if (maintenance.backup->parsed()) return backup(cfg, maintenance.backup_out, maintenance.backup_options);
  seaprop::Status s = check_config(cfg);
  if (!s.is_ok()) {
    std::cerr << "seaprop-server: " << s.message() << "\n";
    return 1;
  }
  return serve(cfg);
}
