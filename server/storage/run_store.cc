#include "server/storage/run_store.h"

#include <nlohmann/json.hpp>

namespace seaprop::server {

using nlohmann::json;

const char* run_state_name(RunState s) {
  switch (s) {
    case RunState::kQueued: return "QUEUED";
    case RunState::kRunning: return "RUNNING";
    case RunState::kSucceeded: return "SUCCEEDED";
    case RunState::kFailed: return "FAILED";
    case RunState::kCancelled: return "CANCELLED";
  }
  return "UNKNOWN";
}

const char* const kRunColumns =
    "id, case_id, case_revision, model, overrides, labels, priority, state, attempt, max_attempts, "
    "cancel_requested, error, created_ms, started_ms, finished_ms, study_id, study_value, channels, "
    "stored_steps, last_time_s, lease_id, lease_owner, lease_expires_ms, summary_json IS NOT NULL, "
    "engine_version, physics_version, backend, mesh, ranks, "
    // The case's name, by its primary key: listings name a run's case without a lookup per run.
    "(SELECT name FROM cases WHERE cases.id = runs.case_id)";

std::string channels_to_json(const std::vector<ChannelInfo>& channels) {
  json arr = json::array();
  for (const auto& ch : channels) arr.push_back({{"name", ch.name}, {"unit", ch.unit}, {"description", ch.description}});
  return arr.dump();
}

std::vector<ChannelInfo> channels_from_json(const std::string& text) {
  std::vector<ChannelInfo> out;
  if (text.empty()) return out;
  json arr = json::parse(text, nullptr, false);
  if (!arr.is_array()) return out;
  for (const auto& e : arr) {
    out.push_back({e.value("name", ""), e.value("unit", ""), e.value("description", "")});
  }
  return out;
}

RunRecord read_run_row(const Statement& st) {
  RunRecord r;
  r.id = st.column_int(0);
  r.case_id = st.column_int(1);
  r.case_revision = st.column_int(2);
  r.model = st.column_text(3);
  json ov = json::parse(st.column_text(4), nullptr, false);
  if (ov.is_array()) for (const auto& e : ov) if (e.is_string()) r.overrides.push_back(e.get<std::string>());
  json lb = json::parse(st.column_text(5), nullptr, false);
  if (lb.is_object()) for (auto it = lb.begin(); it != lb.end(); ++it) if (it->is_string()) r.labels[it.key()] = it->get<std::string>();
  r.priority = static_cast<int>(st.column_int(6));
  r.state = static_cast<RunState>(st.column_int(7));
  r.attempt = static_cast<int>(st.column_int(8));
  r.max_attempts = static_cast<int>(st.column_int(9));
  r.cancel_requested = st.column_int(10) != 0;
  r.error = st.column_text(11);
  r.created_ms = st.column_int(12);
  r.started_ms = st.column_int(13);
  r.finished_ms = st.column_int(14);
  r.study_id = st.column_int(15);
  r.study_value = st.column_text(16);
  r.channels = channels_from_json(st.column_text(17));
  r.stored_steps = st.column_int(18);
  r.last_time_s = st.column_double(19);
  r.lease_id = st.column_text(20);
  r.lease_owner = st.column_text(21);
  r.lease_expires_ms = st.column_int(22);
  r.has_summary = st.column_int(23) != 0;
  r.engine_version = st.column_text(24);
  r.physics_version = static_cast<int>(st.column_int(25));
  r.backend = {st.column_text(26), st.column_text(27), static_cast<int>(st.column_int(28))};
  r.case_name = st.column_text(29);
  return r;
}

Result<int64_t> insert_run(Connection& c, const NewRun& run, int64_t now) {
  auto st = c.prepare(
      "INSERT INTO runs(case_id, case_revision, model, overrides, spec, state, max_attempts, priority, labels, "
      "created_ms, study_id, study_value, backend, mesh, ranks) VALUES(?, ?, ?, ?, ?, 1, ?, ?, ?, ?, ?, ?, ?, ?, ?)");
  if (!st.is_ok()) return st.status();
  json labels = json::object();
  for (const auto& [k, v] : run.labels) labels[k] = v;
  Statement& s = **st;
  s.bind(1, run.case_id).bind(2, run.case_revision).bind_text(3, run.model).bind_text(4, json(run.overrides).dump());
  s.bind_blob(5, run.resolved_spec.data(), run.resolved_spec.size()).bind(6, int64_t{run.max_attempts});
  s.bind(7, int64_t{run.priority}).bind_text(8, labels.dump()).bind(9, now);
  if (run.study_id > 0) s.bind(10, run.study_id); else s.bind_null(10);
  s.bind_text(11, run.study_value).bind_text(12, run.backend.name).bind_text(13, run.backend.mesh);
  s.bind(14, int64_t{run.backend.ranks});
  Status r = s.run();
  if (!r.is_ok()) return r;
  const int64_t id = c.last_insert_rowid();
  ASSIGN_OR_RETURN(auto ls, c.prepare("INSERT INTO run_labels(run_id, key, value) VALUES(?, ?, ?)"));
  for (const auto& [k, v] : run.labels) {
    ls->reset();
    r = ls->bind(1, id).bind_text(2, k).bind_text(3, v).run();
    if (!r.is_ok()) return r;
  }
  r = add_event(c, {id, now, "submitted", 0, ""});
  if (!r.is_ok()) return r;
  return id;
}

Result<RunRecord> load_run(Connection& c, int64_t run_id) {
  ASSIGN_OR_RETURN(auto st, c.prepare(std::string("SELECT ") + kRunColumns + " FROM runs WHERE id = ?"));
  ASSIGN_OR_RETURN(auto row, st->bind(1, run_id).step());
  if (!row) return Status::not_found("run " + std::to_string(run_id) + " not found");
  return read_run_row(*st);
}

namespace {
Result<std::string> load_run_column(Connection& c, int64_t run_id, const std::string& column) {
  ASSIGN_OR_RETURN(auto st, c.prepare("SELECT " + column + " FROM runs WHERE id = ?"));
  ASSIGN_OR_RETURN(auto row, st->bind(1, run_id).step());
  if (!row) return Status::not_found("run " + std::to_string(run_id) + " not found");
  return st->column_blob(0);
}
}  // namespace

Status check_lease(Connection& c, int64_t run_id, const std::string& lease_id) {
  ASSIGN_OR_RETURN(auto st, c.prepare("SELECT state, lease_id, lease_expires_ms FROM runs WHERE id = ?"));
  ASSIGN_OR_RETURN(auto row, st->bind(1, run_id).step());
  if (!row) return Status::not_found("run " + std::to_string(run_id) + " not found");
  const auto state = static_cast<RunState>(st->column_int(0));
  if (state != RunState::kRunning || st->column_text(1) != lease_id) {
    return Status::aborted("lease_id: run " + std::to_string(run_id) + " is not leased under this lease (state " +
                           run_state_name(state) + ")");
  }
  return Status::ok();
}

Result<std::string> load_run_spec(Connection& c, int64_t run_id) { return load_run_column(c, run_id, "spec"); }
Result<std::string> load_summary(Connection& c, int64_t run_id) { return load_run_column(c, run_id, "summary_json"); }

Result<std::vector<RunRecord>> list_runs(Connection& c, const RunFilter& f) {
  std::string sql = std::string("SELECT ") + kRunColumns + " FROM runs WHERE 1=1";
  if (f.case_id) sql += " AND case_id = ?1";
  if (f.state) sql += " AND state = ?2";
  if (!f.model.empty()) sql += " AND model = ?3";
  if (f.created_after_ms) sql += " AND created_ms >= ?4";
  if (f.created_before_ms) sql += " AND created_ms < ?5";
  if (f.study_id) sql += " AND study_id = ?6";
  if (f.before_id) sql += " AND id < ?7";
  for (size_t i = 0; i < f.labels.size(); ++i) {
    const std::string k = std::to_string(20 + 2 * i), v = std::to_string(21 + 2 * i);
    sql += " AND EXISTS (SELECT 1 FROM run_labels l WHERE l.run_id = runs.id AND l.key = ?" + k + " AND l.value = ?" + v + ")";
  }
  sql += " ORDER BY id DESC LIMIT ?8";
  ASSIGN_OR_RETURN(auto st, c.prepare(sql));
  Statement& s = *st;
  s.bind(1, f.case_id).bind(2, static_cast<int64_t>(f.state ? static_cast<int>(*f.state) : 0)).bind_text(3, f.model);
  s.bind(4, f.created_after_ms).bind(5, f.created_before_ms).bind(6, f.study_id).bind(7, f.before_id);
  s.bind(8, int64_t{f.limit});
  for (size_t i = 0; i < f.labels.size(); ++i) {
    s.bind_text(static_cast<int>(20 + 2 * i), f.labels[i].first).bind_text(static_cast<int>(21 + 2 * i), f.labels[i].second);
  }
  std::vector<RunRecord> out;
  for (;;) {
    ASSIGN_OR_RETURN(auto row, s.step());
    if (!row) break;
    out.push_back(read_run_row(s));
  }
  return out;
}

Result<std::map<RunState, int64_t>> count_runs_by_state(Connection& c) {
  std::map<RunState, int64_t> out;
  for (RunState s : {RunState::kQueued, RunState::kRunning, RunState::kSucceeded, RunState::kFailed,
                     RunState::kCancelled})
    out[s] = 0;
  ASSIGN_OR_RETURN(auto st, c.prepare("SELECT state, COUNT(*) FROM runs GROUP BY state"));
  for (;;) {
    ASSIGN_OR_RETURN(auto row, st->step());
    if (!row) break;
    out[static_cast<RunState>(st->column_int(0))] = st->column_int(1);
  }
  return out;
}

Result<int64_t> queued_since_ms(Connection& c, const RunRecord& run) {
  ASSIGN_OR_RETURN(auto st, c.prepare("SELECT MAX(at_ms) FROM events WHERE run_id = ? AND kind = 'requeued'"));
  ASSIGN_OR_RETURN(auto row, st->bind(1, run.id).step());
  if (!row || st->column_is_null(0)) return run.created_ms;
  return st->column_int(0);
}

Status add_event(Connection& c, const EventRecord& e) {
  ASSIGN_OR_RETURN(auto st, c.prepare("INSERT INTO events(run_id, at_ms, kind, attempt, message) VALUES(?, ?, ?, ?, ?)"));
  return st->bind(1, e.run_id).bind(2, e.at_ms).bind_text(3, e.kind).bind(4, int64_t{e.attempt}).bind_text(5, e.message).run();
}

Result<std::vector<EventRecord>> list_events(Connection& c, int64_t run_id) {
  ASSIGN_OR_RETURN(auto st, c.prepare("SELECT run_id, at_ms, kind, attempt, message FROM events WHERE run_id = ? ORDER BY id"));
  st->bind(1, run_id);
  std::vector<EventRecord> out;
  for (;;) {
    ASSIGN_OR_RETURN(auto row, st->step());
    if (!row) break;
    Statement& s = *st;
    out.push_back({s.column_int(0), s.column_int(1), s.column_text(2), static_cast<int>(s.column_int(3)), s.column_text(4)});
  }
  return out;
}

Result<int64_t> insert_study(Connection& c, const StudyRecord& study) {
  ASSIGN_OR_RETURN(auto st, c.prepare("INSERT INTO studies(name, case_id, case_revision, field_path, created_ms) VALUES(?, ?, ?, ?, ?)"));
  Status r = st->bind_text(1, study.name).bind(2, study.case_id).bind(3, study.case_revision)
                 .bind_text(4, study.field_path).bind(5, study.created_ms).run();
  if (!r.is_ok()) return r;
  return c.last_insert_rowid();
}

Result<StudyRecord> load_study(Connection& c, int64_t study_id) {
  ASSIGN_OR_RETURN(auto st, c.prepare("SELECT id, name, case_id, case_revision, field_path, created_ms FROM studies WHERE id = ?"));
  ASSIGN_OR_RETURN(auto row, st->bind(1, study_id).step());
  if (!row) return Status::not_found("study " + std::to_string(study_id) + " not found");
  Statement& s = *st;
  StudyRecord out{s.column_int(0), s.column_text(1), s.column_int(2), s.column_int(3), s.column_text(4), s.column_int(5), {}, {}};
  ASSIGN_OR_RETURN(auto runs, c.prepare("SELECT id, study_value FROM runs WHERE study_id = ? ORDER BY id"));
  runs->bind(1, study_id);
  for (;;) {
    ASSIGN_OR_RETURN(auto r, runs->step());
    if (!r) break;
    out.run_ids.push_back(runs->column_int(0));
    out.values.push_back(runs->column_text(1));
  }
  return out;
}

}  // namespace seaprop::server
