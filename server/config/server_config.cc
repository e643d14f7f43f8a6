#include "server/config/server_config.h"

#include <yaml-cpp/yaml.h>

#include <functional>
#include <map>
#include <regex>

namespace seaprop::server {
namespace {

template <typename T>
Status read_key(const YAML::Node& node, const std::string& key, T* out) {
  try {
    *out = node.as<T>();
    return Status::ok();
  } catch (const YAML::Exception&) {
    return Status::invalid_argument(key + ": wrong type, got '" + YAML::Dump(node) + "'");
  }
}

using Setter = std::function<Status(const YAML::Node&)>;

std::map<std::string, Setter> setters(ServerConfig* c) {
  Limits* l = &c->limits;
  std::map<std::string, Setter> m;
  auto add = [&m](const std::string& key, auto* field) {
    m[key] = [key, field](const YAML::Node& n) { return read_key(n, key, field); };
  };
  add("listen", &c->listen);
  add("allow_insecure", &c->allow_insecure);
  add("tls.cert", &c->tls_cert);
  add("tls.key", &c->tls_key);
  add("log_level", &c->log_level);
  add("storage.path", &c->db_path);
  add("storage.synchronous", &c->synchronous);
  add("storage.readers", &c->reader_connections);
  add("storage.max_page_count", &c->max_page_count);
  add("queue.lease_ms", &c->lease_ms);
  add("queue.heartbeat_interval_ms", &c->heartbeat_interval_ms);
  add("queue.reaper_interval_ms", &c->reaper_interval_ms);
  add("queue.default_max_attempts", &c->default_max_attempts);
  add("metrics.listen", &c->metrics_listen);
  add("http.listen", &c->http_listen);
  add("http.session_ttl_s", &c->http_session_ttl_s);
  add("http.chartjs", &c->http_chartjs);
  add("limits.case_bytes", &l->case_bytes);
  add("limits.artifact_bytes", &l->artifact_bytes);
  add("limits.batch_samples", &l->batch_samples);
  add("limits.channels", &l->channels);
  add("limits.message_bytes", &l->message_bytes);
  add("limits.series_points", &l->series_points);
  add("limits.default_page_size", &l->default_page_size);
  add("limits.max_page_size", &l->max_page_size);
  add("limits.study_runs", &l->study_runs);
  add("limits.checkpoint_bytes", &l->checkpoint_bytes);
  add("limits.watchers_per_run", &l->watchers_per_run);
  add("limits.acquire_wait_ms", &l->acquire_wait_ms);
  add("limits.summary_bytes", &l->summary_bytes);
  add("limits.watcher_buffer_rows", &l->watcher_buffer_rows);
  add("limits.table_metrics", &l->table_metrics);
  add("limits.overrides", &l->overrides);
  add("limits.labels", &l->labels);
  add("limits.log_bytes", &l->log_bytes);
  add("limits.log_chunk_bytes", &l->log_chunk_bytes);
  add("limits.http_sessions", &l->http_sessions);
  add("limits.http_sse_clients", &l->http_sse_clients);
  add("limits.http_body_bytes", &l->http_body_bytes);
  return m;
}

Status apply_node(const YAML::Node& node, const std::string& prefix, std::map<std::string, Setter>& set) {
  for (auto it = node.begin(); it != node.end(); ++it) {
    const std::string key = prefix + it->first.as<std::string>();
    if (it->second.IsMap()) {
      Status s = apply_node(it->second, key + ".", set);
      if (!s.is_ok()) return s;
      continue;
    }
    auto found = set.find(key);
    if (found == set.end()) return Status::invalid_argument(key + ": unknown configuration key");
    RETURN_IF_ERROR(found->second(it->second));
  }
  return Status::ok();
}

// metrics.listen goes to civetweb as its listening_ports, which would also
// take a list ("a,b"), ports alone (all interfaces) and suffixes (443s = TLS,
// r = redirect); only one host:port with a numeric IPv4 address, [IPv6] or
// localhost passes, so that the loopback check sees the whole address. The
// web monitor's http.listen has the same form.
Status check_http_address(const std::string& key, const std::string& value) {
  static const std::regex form(
      R"(^(localhost|\[[0-9A-Fa-f:.]+\]|([0-9]{1,3})\.([0-9]{1,3})\.([0-9]{1,3})\.([0-9]{1,3})):([0-9]{1,5})$)");
  std::smatch m;
  const auto bad = [&](const std::string& why) {
    return Status::invalid_argument(key + ": must be host:port (IPv4, [IPv6] or localhost), " + why + ", got '" +
                                    value + "'");
  };
  if (!std::regex_match(value, m, form)) return bad("one address");
  for (int i = 2; i <= 5; ++i)
    if (m[i].matched && std::stoi(m[i]) > 255) return bad("each IPv4 part 0..255");
  if (std::stoi(m[6]) > 65535) return bad("port 0..65535");
  return Status::ok();
}

Status check_metrics_listen(const ServerConfig& c) {
  RETURN_IF_ERROR(check_http_address("metrics.listen", c.metrics_listen));
  if (!c.allow_insecure && !is_loopback_address(c.metrics_listen)) {
    return Status::invalid_argument("metrics.listen: '" + c.metrics_listen +
                                    "' is not a loopback address; the metrics endpoint is plain HTTP without a token, "
                                    "serving it there needs --allow-insecure");
  }
  return Status::ok();
}

// The web monitor is HTTPS with the gRPC port's certificate when TLS is
// configured; plain HTTP would carry tokens and session cookies in clear, so
// off loopback it needs allow_insecure, as the gRPC listener does.
Status check_http_listen(const ServerConfig& c) {
  RETURN_IF_ERROR(check_http_address("http.listen", c.http_listen));
  if (c.tls_cert.empty() && !c.allow_insecure && !is_loopback_address(c.http_listen)) {
    return Status::invalid_argument("http.listen: '" + c.http_listen +
                                    "' is not a loopback address; plain HTTP there needs --allow-insecure (or TLS: "
                                    "tls.cert and tls.key)");
  }
  if (c.http_session_ttl_s < 60 || c.http_session_ttl_s > 30LL * 24 * 3600) {
    return Status::invalid_argument("http.session_ttl_s: must be 60..2592000 (30 days), got " +
                                    std::to_string(c.http_session_ttl_s));
  }
  const Limits& l = c.limits;
  if (l.http_sessions < 1 || l.http_sessions > 1000000) {
    return Status::invalid_argument("limits.http_sessions: must be 1..1000000, got " + std::to_string(l.http_sessions));
  }
  if (l.http_sse_clients < 1 || l.http_sse_clients > 1024) {
    return Status::invalid_argument("limits.http_sse_clients: must be 1..1024, got " +
                                    std::to_string(l.http_sse_clients));
  }
  if (l.http_body_bytes < 1024 || l.http_body_bytes > (1 << 20)) {
    return Status::invalid_argument("limits.http_body_bytes: must be 1024..1048576, got " +
                                    std::to_string(l.http_body_bytes));
  }
  return Status::ok();
}

}  // namespace

Status load_config_file(const std::string& path, ServerConfig* config) {
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const YAML::Exception& e) {
    return Status::invalid_argument("config: cannot read '" + path + "': " + e.what());
  }
  if (root.IsNull()) return Status::ok();
  if (!root.IsMap()) return Status::invalid_argument("config: '" + path + "' must be a YAML mapping");
  auto set = setters(config);
  return apply_node(root, "", set);
}

bool is_loopback_address(const std::string& listen) {
  const auto colon = listen.rfind(':');
  const std::string host = listen.substr(0, colon);
  return host == "localhost" || host.rfind("127.", 0) == 0 || host == "[::1]" || host == "::1" ||
         listen.rfind("unix:", 0) == 0;
}

Status check_config(const ServerConfig& c) {
  const bool tls = !c.tls_cert.empty() || !c.tls_key.empty();
  if (tls && (c.tls_cert.empty() || c.tls_key.empty())) {
    return Status::invalid_argument("tls: both tls.cert and tls.key must be set");
  }
  if (!tls && !c.allow_insecure && !is_loopback_address(c.listen)) {
    return Status::invalid_argument("listen: '" + c.listen +
                                    "' is not a loopback address; plain text there needs --allow-insecure (or TLS)");
  }
  if (!c.metrics_listen.empty()) RETURN_IF_ERROR(check_metrics_listen(c));
  if (!c.http_listen.empty()) RETURN_IF_ERROR(check_http_listen(c));
  if (c.lease_ms < 500) return Status::invalid_argument("queue.lease_ms: must be >= 500, got " + std::to_string(c.lease_ms));
  if (c.default_max_attempts < 1 || c.default_max_attempts > 20) {
    return Status::invalid_argument("queue.default_max_attempts: must be 1..20");
  }
  // SQLite's own largest page count (https://sqlite.org/limits.html).
  constexpr int64_t kSqliteMaxPageCount = 4294967294;
  if (c.max_page_count < 0 || c.max_page_count > kSqliteMaxPageCount) {
    return Status::invalid_argument("storage.max_page_count: must be 0 (no cap) .. " +
                                    std::to_string(kSqliteMaxPageCount) + ", got " + std::to_string(c.max_page_count));
  }
  if (c.limits.max_page_size < 1 || c.limits.default_page_size < 1) {
    return Status::invalid_argument("limits.max_page_size: must be >= 1");
  }
  return Status::ok();
}

}  // namespace seaprop::server
