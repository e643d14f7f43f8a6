// WebMonitor: seaprop-server's web pages on their own HTTP port
// (http.listen; docs/web-monitor.md).
//
// Pages: the runs list (/runs, filters as `seaprop runs`), a run page
// (/runs/ID: live charts, summary tables, events) and a study page
// (/studies/ID: swept value vs metrics, verification, plot); their JSON under
// /api/, and /api/runs/ID/stream, the run's samples and events as
// Server-Sent Events. The stream is a fan-out watcher like a WatchRun (the
// same limits.watchers_per_run), resumes from Last-Event-ID (the next step)
// and is decimated for the browser (ChartFeed). Read-only, plus cancel.
//
// Auth: the user tokens of the gRPC API. Every request may carry
// "Authorization: Bearer TOKEN"; a browser logs in once at /login and then
// sends the HttpOnly, SameSite=Strict session cookie (Secure under TLS)
// (WebSessions). A worker token gets 403; no token gets 401 (/api/) or a
// redirect to /login (pages).
//
// Transport: HTTPS with the gRPC port's certificate (tls.cert, tls.key) when
// TLS is configured, else plain HTTP (check_config: loopback only unless
// allow_insecure). cpp-httplib (Debian's libcpp-httplib-dev) with a bounded
// pool: limits.http_sse_clients streams plus a few threads for the other
// requests, a bounded accept queue, request bodies <= limits.http_body_bytes.
// Chart.js is served from its installed file (http.chartjs), never a CDN.
//
// Threading: start() returns once the port is bound; requests run on the
// pool. stop() (after SampleFanout::shutdown(), which ends every stream)
// closes the listener and returns when every connection has ended: an idle
// keep-alive connection within 1 s.
#pragma once

#include <memory>
#include <string>

#include "engine/common/status.h"
#include "server/service/server_state.h"

namespace seaprop::server {

class WebMonitor {
 public:
  // Binds http.listen of state.config (port 0 = any free one) and serves.
  // UNAVAILABLE naming the address when it cannot be bound; INVALID_ARGUMENT
  // when the TLS files cannot be loaded. `state` must outlive the monitor.
  static Result<std::unique_ptr<WebMonitor>> start(ServerState& state);
  ~WebMonitor();  // stop()

  int port() const;
  bool tls() const;
  void stop();

  struct Impl;

 private:
  explicit WebMonitor(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace seaprop::server
