// ServerConfig: every setting of seaprop-server, read from a YAML file and
// overridden by command-line flags (see server/main.cc and
// deploy/server.example.yaml). Defaults start a server on 127.0.0.1:50051
// with ./seaprop.db and no other setup.
#pragma once

#include <string>

#include "engine/common/status.h"

namespace seaprop::server {

// Sizes and counts the server enforces (RESOURCE_EXHAUSTED / INVALID_ARGUMENT
// naming "limits.<key>").
struct Limits {
  int64_t case_bytes = 1 << 20;            // serialized CaseSpec
  int64_t artifact_bytes = 32 << 20;
  int64_t batch_samples = 20000;           // rows per SampleBatch
  int channels = 256;                      // channels per run
  int64_t message_bytes = 64 << 20;        // gRPC max receive message size
  int64_t series_points = 200000;          // GetSeries rows per call
  int default_page_size = 50;
  int max_page_size = 1000;
  int study_runs = 200;                    // runs per study / CompareRuns
  int64_t checkpoint_bytes = 16 << 20;
  int watchers_per_run = 64;
  int acquire_wait_ms = 30000;             // long-poll cap
  int64_t summary_bytes = 4 << 20;
  int64_t watcher_buffer_rows = 8192;      // live rows buffered per watcher
  int table_metrics = 500;                 // columns of a MetricTable
  int overrides = 64;                      // per run
  int labels = 32;                         // per run
  int64_t log_bytes = 1 << 20;             // kept of each attempt's solver log (the last ones)
  int64_t log_chunk_bytes = 256 << 10;     // per AppendLog
  // The web monitor (http.listen, server/http/).
  int http_sessions = 1000;                // rows of the session table
  int http_sse_clients = 64;               // live streams open at once, all runs
  int64_t http_body_bytes = 4096;          // request body (the login form, cancel)
};

struct ServerConfig {
  std::string listen = "127.0.0.1:50051";
  bool allow_insecure = false;             // plain text on a non-loopback address
  std::string tls_cert;                    // PEM paths; both set = TLS
  std::string tls_key;
  std::string log_level = "info";
  std::string db_path = "seaprop.db";
  std::string synchronous = "FULL";        // FULL (power-loss safe) or NORMAL
  int reader_connections = 4;
  // The database file's cap in pages (SQLite PRAGMA max_page_count; pages
  // are 64 KiB). Writes beyond it fail RESOURCE_EXHAUSTED naming the cap, as
  // on a full disk. 0 = no cap.
  int64_t max_page_count = 0;
  int lease_ms = 15000;
  int heartbeat_interval_ms = 3000;
  int reaper_interval_ms = 1000;
  int default_max_attempts = 3;
  // host:port of the Prometheus endpoint (plain HTTP GET /metrics); "" = none.
  std::string metrics_listen;
  // host:port of the web monitor (server/http/, docs/web-monitor.md); "" =
  // none. HTTPS with tls.cert/tls.key when those are set, else plain HTTP
  // (loopback only, unless allow_insecure).
  std::string http_listen;
  int64_t http_session_ttl_s = 12 * 3600;  // a login lasts this long
  // The Chart.js the pages load, served from the installed file (Debian's
  // libjs-chart.js), never from a CDN.
  std::string http_chartjs = "/usr/share/javascript/chart.js/chart.min.js";
  Limits limits;
};

// Reads the YAML file into `config` (keys absent keep their value).
// INVALID_ARGUMENT naming the key for a wrong type or unknown key.
Status load_config_file(const std::string& path, ServerConfig* config);

// Checks ranges and the listen/TLS policy: a non-loopback address without
// TLS needs allow_insecure, and so does a non-loopback metrics.listen (it is
// never TLS) and a non-loopback http.listen without TLS.
Status check_config(const ServerConfig& config);

bool is_loopback_address(const std::string& listen);

}  // namespace seaprop::server
