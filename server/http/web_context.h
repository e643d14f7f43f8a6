// What the web monitor's handlers share (web_monitor.cc, web_pages.cc,
// web_api.cc, web_stream.cc), and their small helpers. Internal to
// server/http/.
#pragma once

#include <httplib.h>

#include <atomic>
#include <string>
#include <string_view>

#include "seaprop/v1/runs.pb.h"
#include "server/http/web_sessions.h"
#include "server/service/server_state.h"

namespace seaprop::server::web {

inline constexpr char kSessionCookie[] = "seaprop_session";

struct Context {
  Context(ServerState& s, WebSessionOptions session_options) : state(s), sessions(*s.db, session_options) {}
  ServerState& state;
  WebSessions sessions;
  std::string chartjs;  // the installed Chart.js, read at start ("" when missing)
  bool tls = false;
  std::atomic<int> streams{0};  // open SSE streams (limits.http_sse_clients)
};

// The HTTP status of a Status code (NOT_FOUND 404, INVALID_ARGUMENT 400, ...).
int http_status(const Status& status);
// `text` safe inside HTML text and attribute values.
std::string html_escape(std::string_view text);
// `text` percent-encoded for a query value.
std::string url_encode(std::string_view text);
// An error as JSON {"error": message, "code": status} with its status.
void send_error_json(httplib::Response& res, const Status& status);
// A page with the common head (title, style, nav) around `body`.
std::string page_html(const std::string& title, const std::string& body, const std::string& scripts = "");
// A positive id from a path match; INVALID_ARGUMENT naming `what` otherwise.
Result<int64_t> parse_id(const std::string& text, const std::string& what);

// A run as the runs list and the run page show it: the API's Run, its case's
// name (read from storage here) and its simulated duration (the resolved
// spec's numerics.duration_s, for the progress).
struct RunRow {
  v1::Run run;
  std::string case_name;
  double duration_s = 0;
};
struct RunListing {
  std::vector<RunRow> rows;
  std::string next_page_token;  // "" on the last page
};
// The runs matching the query's filters, as `seaprop runs` takes them: case
// (id or name), state, model, label=k=v (repeatable, all must match), study,
// limit, page_token. INVALID_ARGUMENT naming the parameter.
Result<RunListing> list_run_rows(Context& ctx, const httplib::Request& req);
Result<RunRow> load_run_row(Context& ctx, int64_t run_id);
// A message as JSON with the proto field names (as the API's own JSON).
std::string to_json(const google::protobuf::Message& message);

// Pages (web_pages.cc).
void runs_page(Context& ctx, const httplib::Request& req, httplib::Response& res);
void run_page(Context& ctx, int64_t run_id, httplib::Response& res);
void study_page(Context& ctx, int64_t study_id, httplib::Response& res);
void login_page(const std::string& next, const std::string& message, httplib::Response& res);

// JSON (web_api.cc).
void api_runs(Context& ctx, const httplib::Request& req, httplib::Response& res);
void api_run(Context& ctx, int64_t run_id, httplib::Response& res);
void api_summary(Context& ctx, int64_t run_id, httplib::Response& res);
void api_events(Context& ctx, int64_t run_id, httplib::Response& res);
void api_study(Context& ctx, int64_t study_id, httplib::Response& res);
void api_cancel(Context& ctx, int64_t run_id, httplib::Response& res);

// The SSE stream of a run (web_stream.cc).
void run_stream(Context& ctx, const httplib::Request& req, int64_t run_id, httplib::Response& res);

}  // namespace seaprop::server::web
