// The web monitor's HTML pages. The runs list and the study page are
// rendered here whole (so `curl /runs` is the list); the run page is a frame
// that run.js fills from /api/ and the live stream.
#include <cmath>
#include <cstdio>
#include <ctime>
#include <nlohmann/json.hpp>

#include "server/http/web_context.h"
#include "server/service/study_report.h"

namespace seaprop::server::web {
namespace {

std::string number(double v) {
  if (!std::isfinite(v)) return "&ndash;";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

std::string utc(const google::protobuf::Timestamp& t) {
  if (t.seconds() == 0) return "";
  const std::time_t s = static_cast<std::time_t>(t.seconds());
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%d %H:%M:%S", std::gmtime(&s));
  return buf;
}

std::string state_cell(v1::RunState state) {
  std::string name = v1::RunState_Name(state);
  return "<span class=\"state " + name + "\">" + name + "</span>";
}

// Simulated time over duration, as `seaprop watch` shows it.
std::string progress_cell(const RunRow& row) {
  const v1::Run& r = row.run;
  double fraction = r.state() == v1::SUCCEEDED ? 1.0 : 0.0;
  if (r.state() != v1::SUCCEEDED && row.duration_s > 0) fraction = std::min(1.0, r.last_time_s() / row.duration_s);
  const int percent = static_cast<int>(std::floor(100 * fraction));
  return "<div class=\"bar\"><div style=\"width:" + std::to_string(percent) + "%\"></div></div> " +
         std::to_string(percent) + " %";
}

std::string backend_text(const v1::Run& r) {
  std::string text = r.backend().name();
  if (!r.backend().mesh().empty()) text += " " + r.backend().mesh();
  if (r.backend().ranks() > 1) text += " ×" + std::to_string(r.backend().ranks());
  return text;
}

std::string labels_text(const v1::Run& r) {
  std::map<std::string, std::string> sorted(r.labels().begin(), r.labels().end());
  std::string text;
  for (const auto& [k, v] : sorted) text += "<span class=\"label\">" + html_escape(k + "=" + v) + "</span> ";
  return text;
}

std::string run_row_html(const RunRow& row) {
  const v1::Run& r = row.run;
  const std::string id = std::to_string(r.id());
  std::string study;
  if (r.study_id() > 0) {
    study = "<a href=\"/studies/" + std::to_string(r.study_id()) + "\">" + std::to_string(r.study_id()) + "</a> " +
            html_escape(r.study_value());
  }
  return "<tr data-run-id=\"" + id + "\"><td><a href=\"/runs/" + id + "\">" + id + "</a></td><td>" +
         state_cell(r.state()) + "</td><td class=\"progress\">" + progress_cell(row) + "</td><td>" +
         html_escape(row.case_name) + " <span class=\"muted\">r" + std::to_string(r.case_revision()) +
         "</span></td><td>" + html_escape(r.model()) + "</td><td>" + html_escape(backend_text(r)) + "</td><td>" +
         labels_text(r) + "</td><td>" + study + "</td><td>" + utc(r.created_at()) + "</td></tr>\n";
}

std::string filter_form(const httplib::Request& req) {
  const auto value = [&](const char* key) { return html_escape(req.get_param_value(key)); };
  std::string states = "<option value=\"\">any</option>";
  for (const char* s : {"queued", "running", "succeeded", "failed", "cancelled"}) {
    states += std::string("<option") + (req.get_param_value("state") == s ? " selected" : "") + ">" + s + "</option>";
  }
  return "<form class=\"filters\" method=\"get\" action=\"/runs\">"
         "<label>case <input name=\"case\" size=\"14\" value=\"" +
         value("case") +
         "\"></label>"
         "<label>state <select name=\"state\">" +
         states +
         "</select></label>"
         "<label>model <input name=\"model\" size=\"6\" value=\"" +
         value("model") +
         "\"></label>"
         "<label>label <input name=\"label\" size=\"16\" placeholder=\"key=value\" value=\"" +
         value("label") +
         "\"></label>"
         "<label>study <input name=\"study\" size=\"5\" value=\"" +
         value("study") +
         "\"></label>"
         "<button>filter</button> <a href=\"/runs\">clear</a></form>\n";
}

std::string error_page(httplib::Response& res, const Status& s) {
  res.status = http_status(s);
  return page_html("seaprop: error", "<p class=\"error\">" + html_escape(s.message()) + "</p>");
}

// The study's table columns: the key metrics present in its runs' summaries.
std::vector<int> key_metric_columns(const v1::MetricTable& table) {
  static const char* keys[] = {"channels.thrust.mean", "channels.torque.mean", "channels.KT.mean",
                               "channels.KQ.mean",     "channels.speed.mean",  "channels.power.mean",
                               "propulsive_factors.t", "propulsive_factors.w", "propulsive_factors.etaD",
                               "channels.heave.std",   "channels.pitch.std"};
  std::vector<int> columns;
  for (const char* key : keys) {
    for (int i = 0; i < table.metric_names_size(); ++i)
      if (table.metric_names(i) == key) columns.push_back(i);
  }
  return columns;
}

std::string study_table(const v1::GetStudyResponse& study, const std::vector<int>& columns) {
  const v1::MetricTable& t = study.table();
  std::string head = "<tr><th>" +
                     html_escape(study.study().field_path().empty() ? "model" : study.study().field_path()) +
                     "</th><th>run</th><th>state</th>";
  for (int c : columns) head += "<th>" + html_escape(t.metric_names(c)) + "</th>";
  std::string body;
  for (const v1::MetricRow& row : t.rows()) {
    body += "<tr><td>" + html_escape(row.label()) + "</td><td><a href=\"/runs/" + std::to_string(row.run_id()) + "\">" +
            std::to_string(row.run_id()) + "</a></td><td>" + state_cell(row.state()) + "</td>";
    for (int c : columns) body += "<td class=\"num\">" + number(row.values(c)) + "</td>";
    body += "</tr>\n";
  }
  return "<table class=\"grid\" id=\"study-table\"><thead>" + head + "</tr></thead><tbody>" + body +
         "</tbody></table>\n";
}

std::string optional_number(bool has, double v) { return has ? number(v) : "&ndash;"; }

std::string verification_block(const v1::GetStudyResponse& study) {
  if (study.verification_size() == 0) {
    return "<p class=\"muted\">No verification: it needs a discretisation sweep (time step, angle increment, AD "
           "cells, strips, wave components or mesh) with three succeeded runs at a constant ratio.</p>\n";
  }
  std::string rows;
  for (const v1::StudyVerification& v : study.verification()) {
    std::string values;
    for (const auto& value : v.values()) values += (values.empty() ? "" : ", ") + html_escape(value);
    rows += "<tr><td>" + html_escape(v.metric()) + "</td><td>" + values + "</td><td class=\"num\">" + number(v.fine()) +
            "</td><td class=\"num\">" + number(v.medium()) + "</td><td class=\"num\">" + number(v.coarse()) +
            "</td><td class=\"num\">" + number(v.refinement_ratio()) + "</td><td>" + html_escape(v.convergence_type()) +
            "</td><td class=\"num\">" + optional_number(v.has_observed_order(), v.observed_order()) +
            "</td><td class=\"num\">" + optional_number(v.has_extrapolated(), v.extrapolated()) +
            "</td><td class=\"num\">" + optional_number(v.has_gci_fine(), 100 * v.gci_fine()) +
            "</td><td class=\"num\">" + optional_number(v.has_asymptotic_ratio(), v.asymptotic_ratio()) +
            "</td><td class=\"num\">" + number(v.range_uncertainty()) + "</td><td>" + html_escape(v.note()) +
            "</td></tr>\n";
  }
  return "<table class=\"grid\" id=\"verification\"><thead><tr><th>metric</th><th>S1, S2, S3</th><th>S1 fine</th>"
         "<th>S2</th><th>S3 coarse</th><th>r</th><th>convergence</th><th>p</th><th>extrapolated</th><th>GCI21 %</th>"
         "<th>GCI32/(r<sup>p</sup>GCI21)</th><th>U range</th><th>note</th></tr></thead><tbody>" +
         rows + "</tbody></table>\n";
}

// The study's values and metrics for study.js's plot, as JSON safe inside a
// <script> element.
std::string plot_data(const v1::GetStudyResponse& study, const std::vector<int>& columns) {
  // ordered_json: the plot's metric list in the table's order (thrust first).
  nlohmann::ordered_json data = {{"field_path", study.study().field_path()}, {"labels", nlohmann::json::array()}};
  nlohmann::ordered_json metrics = nlohmann::ordered_json::object();
  for (int c : columns) metrics[study.table().metric_names(c)] = nlohmann::json::array();
  for (const v1::MetricRow& row : study.table().rows()) {
    data["labels"].push_back(row.label());
    for (int c : columns) {
      const double v = row.values(c);
      metrics[study.table().metric_names(c)].push_back(std::isfinite(v) ? nlohmann::ordered_json(v)
                                                                        : nlohmann::ordered_json());
    }
  }
  data["metrics"] = metrics;
  std::string text = data.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
  for (size_t at = text.find("</"); at != std::string::npos; at = text.find("</", at + 2)) text.replace(at, 2, "<\\/");
  return text;
}

}  // namespace

void runs_page(Context& ctx, const httplib::Request& req, httplib::Response& res) {
  auto listing = list_run_rows(ctx, req);
  if (!listing.is_ok()) return res.set_content(error_page(res, listing.status()), "text/html; charset=utf-8");
  std::string rows;
  for (const RunRow& row : listing->rows) rows += run_row_html(row);
  if (rows.empty()) rows = "<tr><td colspan=\"9\" class=\"muted\">no runs match</td></tr>";
  std::string more;
  if (!listing->next_page_token.empty()) {
    std::string query;
    for (const auto& [k, v] : req.params)
      if (k != "page_token") query += url_encode(k) + "=" + url_encode(v) + "&";
    more = "<p><a href=\"/runs?" + query + "page_token=" + listing->next_page_token + "\">older runs &rarr;</a></p>";
  }
  const std::string body = "<h1>Runs</h1>\n" + filter_form(req) +
                           "<table class=\"grid\" id=\"runs\"><thead><tr><th>id</th><th>state</th><th>progress</th>"
                           "<th>case</th><th>model</th><th>backend</th><th>labels</th><th>study</th>"
                           "<th>created (UTC)</th></tr></thead><tbody>" +
                           rows + "</tbody></table>\n" + more;
  res.set_content(page_html("seaprop: runs", body, "<script src=\"/static/runs.js\"></script>\n"),
                  "text/html; charset=utf-8");
}

void run_page(Context& ctx, int64_t run_id, httplib::Response& res) {
  auto row = load_run_row(ctx, run_id);
  if (!row.is_ok()) return res.set_content(error_page(res, row.status()), "text/html; charset=utf-8");
  const std::string id = std::to_string(run_id);
  std::string charts;
  for (const char* chart : {"thrust", "torque", "KT/KQ", "speed", "heave", "pitch"}) {
    charts += std::string("<figure class=\"chart\"><canvas data-chart=\"") + chart + "\"></canvas></figure>";
  }
  const std::string body =
      "<section id=\"run\" data-run-id=\"" + id + "\"><h1>Run " + id + " <span id=\"run-state\">" +
      state_cell(row->run.state()) + "</span></h1>\n<p id=\"run-facts\">" + html_escape(row->case_name) + " r" +
      std::to_string(row->run.case_revision()) + ", model " + html_escape(row->run.model()) + ", " +
      html_escape(backend_text(row->run)) +
      "</p>\n<p><span id=\"run-progress\"></span> <span id=\"stream-state\" "
      "class=\"muted\"></span> <button id=\"cancel\" hidden>cancel run</button></p>\n"
      "<div class=\"charts\">" +
      charts +
      "</div>\n"
      "<h2>Summary</h2><div id=\"summary\" class=\"muted\">the summary comes when the run has succeeded</div>\n"
      "<h2>Events</h2><table class=\"grid\" id=\"events\"><thead><tr><th>time (UTC)</th><th>event</th>"
      "<th>attempt</th><th>message</th></tr></thead><tbody></tbody></table></section>\n";
  res.set_content(page_html("seaprop: run " + id, body,
                            "<script src=\"/static/chart.js\"></script><script src=\"/static/run.js\"></script>\n"),
                  "text/html; charset=utf-8");
}

void study_page(Context& ctx, int64_t study_id, httplib::Response& res) {
  v1::GetStudyResponse study;
  Status s =
      load_study_report(*ctx.state.db, *ctx.state.roster, ctx.state.config.limits.table_metrics, study_id, &study);
  if (!s.is_ok()) return res.set_content(error_page(res, s), "text/html; charset=utf-8");
  const std::vector<int> columns = key_metric_columns(study.table());
  const v1::Study& st = study.study();
  const std::string title = "Study " + std::to_string(st.id()) + (st.name().empty() ? "" : ": " + st.name());
  // The case by its name, as the runs list names it (every run of a study is of one case revision).
  const std::string case_name = study.runs_size() > 0 && !study.runs(0).case_name().empty()
                                    ? study.runs(0).case_name()
                                    : "case " + std::to_string(st.case_id());
  const std::string body = "<h1>" + html_escape(title) + "</h1>\n<p>" + html_escape(case_name) + " r" +
                           std::to_string(st.case_revision()) + ", sweep of <code>" +
                           html_escape(st.field_path().empty() ? "model" : st.field_path()) + "</code>, " +
                           std::to_string(st.run_ids_size()) +
                           " runs; <a href=\"/runs?study=" + std::to_string(st.id()) +
                           "\">the runs</a></p>\n<h2>Swept value vs key metrics</h2>\n" + study_table(study, columns) +
                           "<h2>Verification</h2>\n" + verification_block(study) +
                           "<h2>Plot</h2><p><label>metric <select id=\"plot-metric\"></select></label></p>"
                           "<figure class=\"chart wide\"><canvas id=\"study-plot\"></canvas></figure>\n"
                           "<script type=\"application/json\" id=\"study-data\">" +
                           plot_data(study, columns) + "</script>\n";
  res.set_content(page_html("seaprop: " + title, body,
                            "<script src=\"/static/chart.js\"></script><script src=\"/static/study.js\"></script>\n"),
                  "text/html; charset=utf-8");
}

void login_page(const std::string& next, const std::string& message, httplib::Response& res) {
  const std::string error = message.empty() ? "" : "<p class=\"error\">" + html_escape(message) + "</p>";
  const std::string body =
      "<h1>Log in</h1>" + error +
      "<form class=\"login\" method=\"post\" action=\"/login\"><input type=\"hidden\" name=\"next\" value=\"" +
      html_escape(next) +
      "\"><label>user token <input name=\"token\" type=\"password\" size=\"72\" "
      "autocomplete=\"off\" autofocus></label> <button>log in</button></form>"
      "<p class=\"muted\">A user token from <code>seaprop-server token create --role user</code>. The browser keeps a "
      "session cookie, not the token.</p>";
  res.set_content(page_html("seaprop: log in", body), "text/html; charset=utf-8");
}

}  // namespace seaprop::server::web
