// The web monitor's JSON (/api/...): what the pages' scripts read. Each is
// the gRPC call's response as JSON, read from storage by the same functions
// (to_proto, load_summary, load_study_report), so the page shows the numbers
// GetRun, GetSummary and GetStudy give.
#include <google/protobuf/util/json_util.h>

#include <nlohmann/json.hpp>

#include "seaprop/v1/case.pb.h"
#include "seaprop/v1/run_service.pb.h"
#include "server/http/web_context.h"
#include "server/service/case_service_impl.h"
#include "server/service/proto_convert.h"
#include "server/service/study_report.h"
#include "server/storage/case_store.h"
#include "server/storage/run_store.h"

namespace seaprop::server::web {
namespace {

Result<RunState> parse_state(const std::string& text) {
  for (RunState s :
       {RunState::kQueued, RunState::kRunning, RunState::kSucceeded, RunState::kFailed, RunState::kCancelled}) {
    std::string name = run_state_name(s);
    for (char& ch : name) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
    if (text == name || text == run_state_name(s)) return s;
  }
  return Status::invalid_argument("state: must be queued, running, succeeded, failed or cancelled, got '" + text + "'");
}

Result<int64_t> optional_id(const httplib::Request& req, const char* key) {
  if (!req.has_param(key) || req.get_param_value(key).empty()) return int64_t{0};
  return parse_id(req.get_param_value(key), key);
}

Result<RunFilter> run_filter(Context& ctx, const httplib::Request& req, Connection& c) {
  RunFilter f;
  const std::string which = req.get_param_value("case");
  if (!which.empty()) {
    if (which.find_first_not_of("0123456789") == std::string::npos) {
      ASSIGN_OR_RETURN(f.case_id, parse_id(which, "case"));
    } else {
      ASSIGN_OR_RETURN(auto found, load_case(c, 0, which, 0));
      f.case_id = found.id;
    }
  }
  if (const std::string state = req.get_param_value("state"); !state.empty()) {
    ASSIGN_OR_RETURN(f.state, parse_state(state));
  }
  f.model = req.get_param_value("model");
  if (f.model.size() > 64) return Status::invalid_argument("model: must be <= 64 characters");
  const size_t labels = req.get_param_value_count("label");
  if (labels > 16) return Status::invalid_argument("label: at most 16 label filters");
  for (size_t i = 0; i < labels; ++i) {
    const std::string l = req.get_param_value("label", i);
    const auto eq = l.find('=');
    if (eq == std::string::npos || eq == 0)
      return Status::invalid_argument("label: must be key=value, got '" + l + "'");
    f.labels.emplace_back(l.substr(0, eq), l.substr(eq + 1));
  }
  ASSIGN_OR_RETURN(f.study_id, optional_id(req, "study"));
  ASSIGN_OR_RETURN(f.before_id, parse_page_token(req.get_param_value("page_token")));
  int requested = 0;
  if (req.has_param("limit")) {
    ASSIGN_OR_RETURN(int64_t limit, parse_id(req.get_param_value("limit"), "limit"));
    requested = static_cast<int>(std::min<int64_t>(limit, ctx.state.config.limits.max_page_size));
  }
  f.limit = page_size(requested, ctx.state.config.limits);
  return f;
}

// The case's name and the run's duration, for one run in a read transaction;
// `names` caches the cases of a listing.
Result<RunRow> make_row(Context& ctx, Connection& c, const RunRecord& record, std::map<int64_t, std::string>& names) {
  RunRow row;
  to_proto(record, *ctx.state.roster, &row.run);
  auto name = names.find(record.case_id);
  if (name == names.end()) {
    ASSIGN_OR_RETURN(auto found, load_case(c, record.case_id, "", record.case_revision));
    name = names.emplace(record.case_id, found.name).first;
  }
  row.case_name = name->second;
  ASSIGN_OR_RETURN(std::string spec_bytes, load_run_spec(c, record.id));
  v1::CaseSpec spec;
  if (spec.ParseFromString(spec_bytes)) row.duration_s = spec.numerics().duration_s();
  return row;
}

nlohmann::json row_json(const RunRow& row) {
  nlohmann::json j = nlohmann::json::parse(to_json(row.run));
  j["case_name"] = row.case_name;
  j["duration_s"] = row.duration_s;
  return j;
}

void send_json(httplib::Response& res, const std::string& body) { res.set_content(body, "application/json"); }

}  // namespace

std::string to_json(const google::protobuf::Message& message) {
  google::protobuf::util::JsonPrintOptions options;
  options.preserve_proto_field_names = true;
  options.always_print_primitive_fields = true;
  std::string out;
  (void)google::protobuf::util::MessageToJsonString(message, &out, options);
  return out;
}

Result<RunListing> list_run_rows(Context& ctx, const httplib::Request& req) {
  RunListing listing;
  RETURN_IF_ERROR(ctx.state.db->read([&](Connection& c) {
    ASSIGN_OR_RETURN(RunFilter f, run_filter(ctx, req, c));
    const int limit = f.limit;
    f.limit = limit + 1;
    ASSIGN_OR_RETURN(auto runs, list_runs(c, f));
    std::map<int64_t, std::string> names;
    for (size_t i = 0; i < runs.size() && static_cast<int>(i) < limit; ++i) {
      ASSIGN_OR_RETURN(RunRow row, make_row(ctx, c, runs[i], names));
      listing.rows.push_back(std::move(row));
    }
    if (static_cast<int>(runs.size()) > limit) listing.next_page_token = std::to_string(runs[limit - 1].id);
    return Status::ok();
  }));
  return listing;
}

Result<RunRow> load_run_row(Context& ctx, int64_t run_id) {
  RunRow row;
  RETURN_IF_ERROR(ctx.state.db->read([&](Connection& c) {
    ASSIGN_OR_RETURN(auto record, load_run(c, run_id));
    std::map<int64_t, std::string> names;
    ASSIGN_OR_RETURN(row, make_row(ctx, c, record, names));
    return Status::ok();
  }));
  return row;
}

void api_runs(Context& ctx, const httplib::Request& req, httplib::Response& res) {
  auto listing = list_run_rows(ctx, req);
  if (!listing.is_ok()) return send_error_json(res, listing.status());
  nlohmann::json runs = nlohmann::json::array();
  for (const RunRow& row : listing->rows) runs.push_back(row_json(row));
  send_json(res, nlohmann::json{{"runs", runs}, {"next_page_token", listing->next_page_token}}.dump());
}

void api_run(Context& ctx, int64_t run_id, httplib::Response& res) {
  auto row = load_run_row(ctx, run_id);
  if (!row.is_ok()) return send_error_json(res, row.status());
  send_json(res, row_json(*row).dump());
}

void api_summary(Context& ctx, int64_t run_id, httplib::Response& res) {
  v1::GetSummaryResponse out;
  Status s = ctx.state.db->read([&](Connection& c) {
    ASSIGN_OR_RETURN(auto run, load_run(c, run_id));
    ASSIGN_OR_RETURN(auto sum, load_summary(c, run_id));
    out.set_run_id(run.id);
    out.set_state(static_cast<v1::RunState>(static_cast<int>(run.state)));
    out.set_summary_json(sum);
    return Status::ok();
  });
  if (!s.is_ok()) return send_error_json(res, s);
  send_json(res, to_json(out));
}

void api_events(Context& ctx, int64_t run_id, httplib::Response& res) {
  nlohmann::json events = nlohmann::json::array();
  Status s = ctx.state.db->read([&](Connection& c) {
    ASSIGN_OR_RETURN(auto run, load_run(c, run_id));
    ASSIGN_OR_RETURN(auto list, list_events(c, run.id));
    for (const EventRecord& e : list) {
      v1::RunEvent ev;
      to_proto(e, &ev);
      events.push_back(nlohmann::json::parse(to_json(ev)));
    }
    return Status::ok();
  });
  if (!s.is_ok()) return send_error_json(res, s);
  send_json(res, nlohmann::json{{"events", events}}.dump());
}

void api_study(Context& ctx, int64_t study_id, httplib::Response& res) {
  v1::GetStudyResponse out;
  Status s = load_study_report(*ctx.state.db, *ctx.state.roster, ctx.state.config.limits.table_metrics, study_id, &out);
  if (!s.is_ok()) return send_error_json(res, s);
  send_json(res, to_json(out));
}

void api_cancel(Context& ctx, int64_t run_id, httplib::Response& res) {
  auto run = ctx.state.queue->cancel(run_id);
  if (!run.is_ok()) return send_error_json(res, run.status());
  v1::Run out;
  to_proto(*run, *ctx.state.roster, &out);
  send_json(res, to_json(out));
}

}  // namespace seaprop::server::web
