#include "server/http/web_monitor.h"

#include <spdlog/spdlog.h>

#include <condition_variable>
#include <deque>
#include <fstream>
#include <sstream>
#include <thread>

#include "server/http/web_assets.h"
#include "server/http/web_context.h"

namespace seaprop::server {
namespace {

using web::Context;

// httplib's ThreadPool queues accepted connections without bound. This one
// makes the accept thread wait while `max_queued` connections wait for a
// thread; the kernel's listen backlog then holds, and beyond it refuses, new
// ones. Jobs queued at shutdown still run: httplib's connection loop sees the
// closed listener and returns at once.
class BoundedPool final : public httplib::TaskQueue {
 public:
  BoundedPool(size_t threads, size_t max_queued) : max_queued_(max_queued) {
    for (size_t i = 0; i < threads; ++i) threads_.emplace_back([this] { work(); });
  }
  void enqueue(std::function<void()> fn) override {
    std::unique_lock lock(mu_);
    room_.wait(lock, [&] { return jobs_.size() < max_queued_ || shutdown_; });
    jobs_.push_back(std::move(fn));
    ready_.notify_one();
  }
  void shutdown() override {
    {
      std::lock_guard lock(mu_);
      shutdown_ = true;
    }
    ready_.notify_all();
    room_.notify_all();
    for (auto& t : threads_) t.join();
  }

 private:
  void work() {
    for (;;) {
      std::function<void()> fn;
      {
        std::unique_lock lock(mu_);
        ready_.wait(lock, [&] { return !jobs_.empty() || shutdown_; });
        if (jobs_.empty()) return;
        fn = std::move(jobs_.front());
        jobs_.pop_front();
      }
      room_.notify_one();
      fn();
    }
  }

  const size_t max_queued_;
  std::mutex mu_;
  std::condition_variable ready_, room_;
  std::deque<std::function<void()>> jobs_;
  bool shutdown_ = false;
  std::vector<std::thread> threads_;
};

// Threads beyond the SSE streams, for pages, JSON and the login.
constexpr int kRequestThreads = 8;
constexpr int kMaxQueuedConnections = 64;

std::string cookie_value(const httplib::Request& req, std::string_view name) {
  const std::string cookies = req.get_header_value("Cookie");
  std::string_view rest(cookies);
  while (!rest.empty()) {
    const size_t end = rest.find(';');
    std::string_view item = rest.substr(0, end);
    while (!item.empty() && item.front() == ' ') item.remove_prefix(1);
    if (item.size() > name.size() && item.substr(0, name.size()) == name && item[name.size()] == '=') {
      return std::string(item.substr(name.size() + 1));
    }
    if (end == std::string_view::npos) break;
    rest.remove_prefix(end + 1);
  }
  return "";
}

bool is_api(const httplib::Request& req) { return req.path.rfind("/api/", 0) == 0; }

// OK for a user (or admin) token, in the Authorization header or behind the
// session cookie; UNAUTHENTICATED / PERMISSION_DENIED otherwise.
Status authenticate(Context& ctx, const httplib::Request& req, bool* by_cookie) {
  *by_cookie = false;
  if (req.has_header("Authorization")) {
    return authorize(*ctx.state.db, req.get_header_value("Authorization"), {Role::kUser});
  }
  const std::string session = cookie_value(req, web::kSessionCookie);
  if (session.empty()) {
    return Status::unauthenticated(
        "authorization: missing; log in at /login, or send \"Authorization: Bearer <token>\"");
  }
  ASSIGN_OR_RETURN(Role role, ctx.sessions.lookup(session));
  if (role == Role::kWorker) return Status::permission_denied("role: the web monitor needs a user token");
  *by_cookie = true;
  return Status::ok();
}

// A local path to go to after the login: "/..." but not "//host" (an open
// redirect); /runs otherwise.
std::string safe_next(const std::string& next) {
  if (next.size() > 1024 || next.empty() || next[0] != '/' || (next.size() > 1 && (next[1] == '/' || next[1] == '\\')))
    return "/runs";
  return next;
}

httplib::Server::HandlerResponse check_access(Context& ctx, const httplib::Request& req, httplib::Response& res) {
  using R = httplib::Server::HandlerResponse;
  if (req.path == "/login" || req.path.rfind("/static/", 0) == 0) return R::Unhandled;
  bool by_cookie = false;
  const Status s = authenticate(ctx, req, &by_cookie);
  if (s.is_ok()) {
    // A cookie rides along with any request the browser makes to this host;
    // a state change also needs this header, which only a script of the
    // page itself (same origin) can add (SameSite=Strict covers the rest).
    if (by_cookie && req.method == "POST" && req.get_header_value("X-Seaprop-Request") != "1") {
      web::send_error_json(res, Status::permission_denied("X-Seaprop-Request: a POST with the session cookie needs "
                                                          "the header \"X-Seaprop-Request: 1\""));
      return R::Handled;
    }
    return R::Unhandled;
  }
  // A browser without a session goes to the login form; a script that sent
  // a bad token gets the status.
  if (is_api(req)) {
    web::send_error_json(res, s);
  } else if (s.code() == StatusCode::kUnauthenticated && !req.has_header("Authorization")) {
    std::string next = req.path;
    if (!req.params.empty() && req.target.find('?') != std::string::npos) next = req.target;
    res.set_redirect("/login?next=" + web::url_encode(next), 303);
  } else {
    res.status = web::http_status(s);
    res.set_content(web::page_html("seaprop: " + std::to_string(res.status),
                                   "<p class=\"error\">" + web::html_escape(s.message()) + "</p>"),
                    "text/html; charset=utf-8");
  }
  return R::Handled;
}

void login(Context& ctx, const httplib::Request& req, httplib::Response& res) {
  const std::string next = safe_next(req.get_param_value("next"));
  std::string token = req.get_param_value("token");
  while (!token.empty() && (token.back() == '\n' || token.back() == '\r' || token.back() == ' ')) token.pop_back();
  auto session = ctx.sessions.login(token);
  if (!session.is_ok()) {
    web::login_page(next, session.status().message(), res);
    res.status = web::http_status(session.status());
    return;
  }
  std::string cookie =
      std::string(web::kSessionCookie) + "=" + *session +
      "; Path=/; HttpOnly; SameSite=Strict; Max-Age=" + std::to_string(ctx.sessions.options().ttl_ms / 1000);
  if (ctx.tls) cookie += "; Secure";
  res.set_header("Set-Cookie", cookie);
  res.set_redirect(next, 303);
}

void logout(Context& ctx, const httplib::Request& req, httplib::Response& res) {
  const std::string session = cookie_value(req, web::kSessionCookie);
  if (!session.empty()) (void)ctx.sessions.logout(session);
  res.set_header("Set-Cookie", std::string(web::kSessionCookie) + "=; Path=/; HttpOnly; SameSite=Strict; Max-Age=0");
  res.set_redirect("/login", 303);
}

void serve_static(Context& ctx, const std::string& name, httplib::Response& res) {
  if (name == "chart.js") {
    if (ctx.chartjs.empty()) {
      res.status = 404;
      res.set_content("Chart.js is not installed at http.chartjs=" + ctx.state.config.http_chartjs +
                          " (Debian: apt-get install libjs-chart.js)",
                      "text/plain");
      return;
    }
    res.set_header("Cache-Control", "max-age=3600");
    res.set_content(ctx.chartjs, "application/javascript");
    return;
  }
  const WebAsset* asset = find_web_asset(name);
  if (asset == nullptr) {
    res.status = 404;
    res.set_content("no such file: /static/" + name, "text/plain");
    return;
  }
  res.set_header("Cache-Control", "no-cache");
  res.set_content(std::string(asset->content), asset->content_type);
}

// Runs `f(id)` for a route whose first match is a numeric id.
template <typename F>
httplib::Server::Handler with_id(const char* what, F f) {
  return [what, f](const httplib::Request& req, httplib::Response& res) {
    auto id = web::parse_id(req.matches[1], what);
    if (!id.is_ok()) return web::send_error_json(res, id.status());
    f(req, *id, res);
  };
}

void add_routes(Context& ctx, httplib::Server& svr) {
  Context* c = &ctx;
  svr.Get("/", [](const httplib::Request&, httplib::Response& res) { res.set_redirect("/runs", 303); });
  svr.Get("/login", [](const httplib::Request& req, httplib::Response& res) {
    web::login_page(safe_next(req.get_param_value("next")), "", res);
  });
  svr.Post("/login", [c](const httplib::Request& req, httplib::Response& res) { login(*c, req, res); });
  svr.Post("/logout", [c](const httplib::Request& req, httplib::Response& res) { logout(*c, req, res); });
  svr.Get(R"(/static/([A-Za-z0-9_.-]+))",
          [c](const httplib::Request& req, httplib::Response& res) { serve_static(*c, req.matches[1], res); });
  svr.Get("/runs", [c](const httplib::Request& req, httplib::Response& res) { web::runs_page(*c, req, res); });
  svr.Get(R"(/runs/(\d+))", with_id("run id", [c](auto&, int64_t id, auto& res) { web::run_page(*c, id, res); }));
  svr.Get(R"(/studies/(\d+))",
          with_id("study id", [c](auto&, int64_t id, auto& res) { web::study_page(*c, id, res); }));
  svr.Get("/api/runs", [c](const httplib::Request& req, httplib::Response& res) { web::api_runs(*c, req, res); });
  svr.Get(R"(/api/runs/(\d+))", with_id("run id", [c](auto&, int64_t id, auto& res) { web::api_run(*c, id, res); }));
  svr.Get(R"(/api/runs/(\d+)/summary)",
          with_id("run id", [c](auto&, int64_t id, auto& res) { web::api_summary(*c, id, res); }));
  svr.Get(R"(/api/runs/(\d+)/events)",
          with_id("run id", [c](auto&, int64_t id, auto& res) { web::api_events(*c, id, res); }));
  svr.Get(R"(/api/runs/(\d+)/stream)",
          with_id("run id", [c](auto& req, int64_t id, auto& res) { web::run_stream(*c, req, id, res); }));
  svr.Post(R"(/api/runs/(\d+)/cancel)",
           with_id("run id", [c](auto&, int64_t id, auto& res) { web::api_cancel(*c, id, res); }));
  svr.Get(R"(/api/studies/(\d+))",
          with_id("study id", [c](auto&, int64_t id, auto& res) { web::api_study(*c, id, res); }));
}

// host and port of "host:port" / "[v6]:port" (checked by check_config).
std::pair<std::string, int> split_listen(const std::string& listen) {
  const size_t colon = listen.rfind(':');
  std::string host = listen.substr(0, colon);
  if (host.size() >= 2 && host.front() == '[') host = host.substr(1, host.size() - 2);
  return {host, std::stoi(listen.substr(colon + 1))};
}

std::string read_whole_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return "";
  std::ostringstream out;
  out << in.rdbuf();
  return out.str();
}

}  // namespace

struct WebMonitor::Impl {
  explicit Impl(ServerState& state)
      : ctx(state, WebSessionOptions{state.config.http_session_ttl_s * 1000, state.config.limits.http_sessions}) {}
  Context ctx;
  std::unique_ptr<httplib::Server> server;
  std::thread thread;
  int port = 0;
};

WebMonitor::WebMonitor(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
WebMonitor::~WebMonitor() { stop(); }
int WebMonitor::port() const { return impl_->port; }
bool WebMonitor::tls() const { return impl_->ctx.tls; }

void WebMonitor::stop() {
  if (!impl_->thread.joinable()) return;
  impl_->server->stop();
  impl_->thread.join();
}

Result<std::unique_ptr<WebMonitor>> WebMonitor::start(ServerState& state) {
  const ServerConfig& cfg = state.config;
  auto impl = std::make_unique<Impl>(state);
  Context& ctx = impl->ctx;
  ctx.tls = !cfg.tls_cert.empty();
  if (ctx.tls) {
    impl->server = std::make_unique<httplib::SSLServer>(cfg.tls_cert.c_str(), cfg.tls_key.c_str());
  } else {
    impl->server = std::make_unique<httplib::Server>();
  }
  if (!impl->server->is_valid()) {
    return Status::invalid_argument("http.listen: cannot load tls.cert '" + cfg.tls_cert + "' and tls.key '" +
                                    cfg.tls_key + "' for HTTPS");
  }
  ctx.chartjs = read_whole_file(cfg.http_chartjs);
  if (ctx.chartjs.empty()) {
    spdlog::warn("event=http_chartjs_missing http.chartjs={} (charts will not draw; Debian: libjs-chart.js)",
                 cfg.http_chartjs);
  }
  httplib::Server& svr = *impl->server;
  const size_t threads = static_cast<size_t>(cfg.limits.http_sse_clients) + kRequestThreads;
  svr.new_task_queue = [threads] { return new BoundedPool(threads, kMaxQueuedConnections); };
  svr.set_payload_max_length(static_cast<size_t>(cfg.limits.http_body_bytes));
  svr.set_read_timeout(2, 0);
  // A stream to a client that stopped reading fails its write after this and
  // gives its thread back.
  svr.set_write_timeout(2, 0);
  svr.set_keep_alive_timeout(1);
  svr.set_keep_alive_max_count(100);
  svr.set_default_headers(
      {{"X-Content-Type-Options", "nosniff"}, {"X-Frame-Options", "DENY"}, {"Referrer-Policy", "same-origin"}});
  Context* c = &ctx;
  svr.set_pre_routing_handler(
      [c](const httplib::Request& req, httplib::Response& res) { return check_access(*c, req, res); });
  svr.set_exception_handler([](const httplib::Request&, httplib::Response& res, std::exception_ptr) {
    web::send_error_json(res, Status::internal("internal error"));
  });
  add_routes(ctx, svr);

  const auto [host, port] = split_listen(cfg.http_listen);
  if (port == 0) {
    impl->port = svr.bind_to_any_port(host);
  } else {
    impl->port = svr.bind_to_port(host, port) ? port : -1;
  }
  if (impl->port <= 0) {
    return Status::unavailable("http.listen: cannot listen on " + cfg.http_listen +
                               " (in use, or not an address of this host)");
  }
  impl->thread = std::thread([s = impl->server.get()] { s->listen_after_bind(); });
  return std::unique_ptr<WebMonitor>(new WebMonitor(std::move(impl)));
}

}  // namespace seaprop::server
