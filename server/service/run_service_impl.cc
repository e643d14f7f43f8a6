#include "server/service/run_service_impl.h"

#include "server/service/case_service_impl.h"
#include "server/service/proto_convert.h"
#include "server/service/run_submission.h"
#include "server/service/study_report.h"
#include "server/storage/case_store.h"
#include "server/storage/log_store.h"
#include "server/storage/run_store.h"

namespace seaprop::server {
namespace {

struct Planned {
  NewRun run;
  std::string label;
};

// Builds the runs of a submission (one per sweep value) and validates all.
Result<std::vector<Planned>> plan_runs(Connection& c, const v1::SubmitStudyRequest& req, const ServerConfig& cfg,
                                       CaseRecord* revision) {
  ASSIGN_OR_RETURN(auto rev, load_case(c, req.case_id(), "", req.case_revision()));
  *revision = rev;
  std::vector<std::string> base(req.overrides().begin(), req.overrides().end());
  std::vector<std::pair<v1::ModelKind, std::vector<std::string>>> variants;  // (model, overrides)
  std::vector<std::string> labels;
  if (req.has_models()) {
    for (int i = 0; i < req.models().models_size(); ++i) {
      const auto model = static_cast<v1::ModelKind>(req.models().models(i));
      RETURN_IF_ERROR(check_model(model, "models.models[" + std::to_string(i) + "]"));
      variants.push_back({model, base});
      labels.push_back(run_model_name(model));
    }
  } else {
    for (const auto& v : req.field().values()) {
      auto o = base;
      if (req.field().field_path() != kMeshSweepField) o.push_back(req.field().field_path() + "=" + v);
      variants.push_back({req.model(), o});
      labels.push_back(v);
    }
  }
  std::vector<Planned> out;
  for (size_t i = 0; i < variants.size(); ++i) {
    NewRun r;
    r.case_id = rev.id;
    r.case_revision = rev.revision;
    r.model = run_model_name(variants[i].first);
    r.overrides = variants[i].second;
    r.labels.insert(req.labels().begin(), req.labels().end());
    r.priority = req.priority();
    r.max_attempts = req.max_attempts() > 0 ? req.max_attempts() : cfg.default_max_attempts;
    r.study_value = labels[i];
    v1::BackendChoice backend = req.backend();
    if (req.has_field() && req.field().field_path() == kMeshSweepField) backend.set_mesh(labels[i]);
    if (Status s = resolve_run(rev.spec, variants[i].first, backend, r); !s.is_ok()) {
      return Status(s.code() == StatusCode::kInvalidArgument
                        ? Status::invalid_argument("run " + std::to_string(i) + " (" + labels[i] + "): " + s.message())
                        : s);
    }
    out.push_back({std::move(r), labels[i]});
  }
  return out;
}

}  // namespace

Result<RunRecord> RunServiceImpl::load(int64_t run_id) {
  RunRecord out;
  Status s = state_.db->read([&](Connection& c) {
    ASSIGN_OR_RETURN(auto r, load_run(c, run_id));
    out = r;
    return Status::ok();
  });
  if (!s.is_ok()) return s;
  return out;
}

grpc::Status RunServiceImpl::SubmitRun(grpc::ServerContext* ctx, const v1::SubmitRunRequest* req, v1::Run* resp) {
  if (auto a = check_role(ctx, *state_.db, {Role::kUser}); !a.ok()) return a;
  const Limits& lim = state_.config.limits;
  Status s = check_run_options(req->labels(), req->overrides(), req->priority(), req->max_attempts(), lim);
  if (s.is_ok()) s = check_model(req->model());
  if (!s.is_ok()) return to_grpc(s);
  RunRecord created;
  s = state_.db->write([&](Connection& c) {
    ASSIGN_OR_RETURN(auto rev, load_case(c, req->case_id(), "", req->case_revision()));
    NewRun r;
    r.case_id = rev.id;
    r.case_revision = rev.revision;
    r.model = run_model_name(req->model());
    r.overrides.assign(req->overrides().begin(), req->overrides().end());
    r.labels.insert(req->labels().begin(), req->labels().end());
    r.priority = req->priority();
    r.max_attempts = req->max_attempts() > 0 ? req->max_attempts() : state_.config.default_max_attempts;
    RETURN_IF_ERROR(resolve_run(rev.spec, req->model(), req->backend(), r));
    ASSIGN_OR_RETURN(auto id, insert_run(c, r, now_ms()));
    ASSIGN_OR_RETURN(auto run, load_run(c, id));
    created = run;
    return Status::ok();
  });
  if (!s.is_ok()) return to_grpc(s);
  state_.queue->notify_queued();
  to_proto(created, *state_.roster, resp);
  return grpc::Status::OK;
}

grpc::Status RunServiceImpl::SubmitStudy(grpc::ServerContext* ctx, const v1::SubmitStudyRequest* req,
                                         v1::SubmitStudyResponse* resp) {
  if (auto a = check_role(ctx, *state_.db, {Role::kUser}); !a.ok()) return a;
  const Limits& lim = state_.config.limits;
  Status s = check_run_options(req->labels(), req->overrides(), req->priority(), req->max_attempts(), lim);
  if (!s.is_ok()) return to_grpc(s);
  const int n = req->has_models() ? req->models().models_size() : req->field().values_size();
  if (req->sweep_case() == v1::SubmitStudyRequest::SWEEP_NOT_SET || n == 0) {
    return to_grpc(Status::invalid_argument("sweep: set field (field_path and values) or models"));
  }
  if (n > lim.study_runs) {
    return to_grpc(Status::resource_exhausted("limits.study_runs: " + std::to_string(n) + " runs, limit " +
                                              std::to_string(lim.study_runs)));
  }
  if (req->name().size() > 128) return to_grpc(Status::invalid_argument("name: must be <= 128 characters"));
  StudyRecord study;
  std::vector<RunRecord> runs;
  s = state_.db->write([&](Connection& c) {
    CaseRecord rev;
    ASSIGN_OR_RETURN(auto planned, plan_runs(c, *req, state_.config, &rev));
    const int64_t now = now_ms();
    study = {0, req->name(), rev.id, rev.revision, req->has_models() ? "" : req->field().field_path(), now, {}, {}};
    ASSIGN_OR_RETURN(auto sid, insert_study(c, study));
    for (Planned& p : planned) {
      p.run.study_id = sid;
      p.run.labels["study"] = std::to_string(sid);
      ASSIGN_OR_RETURN(auto id, insert_run(c, p.run, now));
      ASSIGN_OR_RETURN(auto run, load_run(c, id));
      runs.push_back(run);
    }
    ASSIGN_OR_RETURN(auto loaded, load_study(c, sid));
    study = loaded;
    return Status::ok();
  });
  if (!s.is_ok()) return to_grpc(s);
  state_.queue->notify_queued();
  to_proto(study, resp->mutable_study());
  for (const auto& r : runs) to_proto(r, *state_.roster, resp->add_runs());
  return grpc::Status::OK;
}

grpc::Status RunServiceImpl::GetRun(grpc::ServerContext* ctx, const v1::GetRunRequest* req, v1::Run* resp) {
  if (auto a = check_role(ctx, *state_.db, {Role::kUser}); !a.ok()) return a;
  auto r = load(req->run_id());
  if (!r.is_ok()) return to_grpc(r.status());
  to_proto(*r, *state_.roster, resp);
  return grpc::Status::OK;
}

grpc::Status RunServiceImpl::ListRuns(grpc::ServerContext* ctx, const v1::ListRunsRequest* req,
                                      v1::ListRunsResponse* resp) {
  if (auto a = check_role(ctx, *state_.db, {Role::kUser}); !a.ok()) return a;
  RunFilter f;
  f.case_id = req->case_id();
  if (req->state() != v1::RUN_STATE_UNSPECIFIED) f.state = static_cast<RunState>(static_cast<int>(req->state()));
  f.model = req->model();
  for (const auto& l : req->labels()) {
    const auto eq = l.find('=');
    if (eq == std::string::npos || eq == 0) return to_grpc(Status::invalid_argument("labels: must be key=value, got '" + l + "'"));
    f.labels.emplace_back(l.substr(0, eq), l.substr(eq + 1));
  }
  if (f.labels.size() > 16) return to_grpc(Status::invalid_argument("labels: at most 16 label filters"));
  if (req->has_created_after()) {
    auto ms = from_timestamp(req->created_after(), "created_after");
    if (!ms.is_ok()) return to_grpc(ms.status());
    f.created_after_ms = *ms;
  }
  if (req->has_created_before()) {
    auto ms = from_timestamp(req->created_before(), "created_before");
    if (!ms.is_ok()) return to_grpc(ms.status());
    f.created_before_ms = *ms;
  }
  f.study_id = req->study_id();
  auto before = parse_page_token(req->page_token());
  if (!before.is_ok()) return to_grpc(before.status());
  f.before_id = *before;
  const int limit = page_size(req->page_size(), state_.config.limits);
  f.limit = limit + 1;
  Status s = state_.db->read([&](Connection& c) {
    ASSIGN_OR_RETURN(auto r, list_runs(c, f));
    for (size_t i = 0; i < r.size() && static_cast<int>(i) < limit; ++i) to_proto(r[i], *state_.roster, resp->add_runs());
    if (static_cast<int>(r.size()) > limit) resp->set_next_page_token(std::to_string(r[limit - 1].id));
    return Status::ok();
  });
  return to_grpc(s);
}

grpc::Status RunServiceImpl::CancelRun(grpc::ServerContext* ctx, const v1::CancelRunRequest* req, v1::Run* resp) {
  if (auto a = check_role(ctx, *state_.db, {Role::kUser}); !a.ok()) return a;
  auto r = state_.queue->cancel(req->run_id());
  if (!r.is_ok()) return to_grpc(r.status());
  to_proto(*r, *state_.roster, resp);
  return grpc::Status::OK;
}

grpc::Status RunServiceImpl::GetSummary(grpc::ServerContext* ctx, const v1::GetSummaryRequest* req,
                                        v1::GetSummaryResponse* resp) {
  if (auto a = check_role(ctx, *state_.db, {Role::kUser}); !a.ok()) return a;
  Status s = state_.db->read([&](Connection& c) {
    ASSIGN_OR_RETURN(auto run, load_run(c, req->run_id()));
    ASSIGN_OR_RETURN(auto sum, load_summary(c, req->run_id()));
    resp->set_run_id(run.id);
    resp->set_state(static_cast<v1::RunState>(static_cast<int>(run.state)));
    resp->set_summary_json(sum);
    return Status::ok();
  });
  return to_grpc(s);
}

grpc::Status RunServiceImpl::GetLog(grpc::ServerContext* ctx, const v1::GetLogRequest* req, v1::GetLogResponse* resp) {
  if (auto a = check_role(ctx, *state_.db, {Role::kUser}); !a.ok()) return a;
  const int64_t limit = state_.config.limits.log_bytes;
  const int64_t max_bytes = req->max_bytes() > 0 ? std::min<int64_t>(req->max_bytes(), limit) : limit;
  Status s = state_.db->read([&](Connection& c) {
    ASSIGN_OR_RETURN(auto run, load_run(c, req->run_id()));
    ASSIGN_OR_RETURN(auto log, read_log(c, run.id, req->attempt(), req->from_offset(), max_bytes));
    resp->set_run_id(run.id);
    resp->set_attempt(log.attempt);
    resp->set_offset(log.offset);
    resp->set_next_offset(log.offset + static_cast<int64_t>(log.text.size()));
    resp->set_total_bytes(log.total_bytes);
    resp->set_text(std::move(log.text));
    resp->set_state(static_cast<v1::RunState>(static_cast<int>(run.state)));
    return Status::ok();
  });
  return to_grpc(s);
}

grpc::Status RunServiceImpl::CompareRuns(grpc::ServerContext* ctx, const v1::CompareRunsRequest* req,
                                         v1::CompareRunsResponse* resp) {
  if (auto a = check_role(ctx, *state_.db, {Role::kUser}); !a.ok()) return a;
  if (req->run_ids_size() == 0) return to_grpc(Status::invalid_argument("run_ids: at least one run"));
  if (req->run_ids_size() > state_.config.limits.study_runs) {
    return to_grpc(Status::resource_exhausted("limits.study_runs: " + std::to_string(req->run_ids_size()) + " runs"));
  }
  std::vector<TableInput> rows;
  Status s = state_.db->read([&](Connection& c) {
    for (int64_t id : req->run_ids()) {
      auto run = load_run(c, id);
      if (!run.is_ok()) return run.status();
      ASSIGN_OR_RETURN(auto sum, load_summary(c, id));
      to_proto(*run, *state_.roster, resp->add_runs());
      rows.push_back({id, "run " + std::to_string(id) + " (" + run->model + ")", run->state, sum});
    }
    return Status::ok();
  });
  if (!s.is_ok()) return to_grpc(s);
  build_metric_table(rows, state_.config.limits.table_metrics, resp->mutable_table());
  return grpc::Status::OK;
}

grpc::Status RunServiceImpl::GetStudy(grpc::ServerContext* ctx, const v1::GetStudyRequest* req,
                                      v1::GetStudyResponse* resp) {
  if (auto a = check_role(ctx, *state_.db, {Role::kUser}); !a.ok()) return a;
  return to_grpc(
      load_study_report(*state_.db, *state_.roster, state_.config.limits.table_metrics, req->study_id(), resp));
}

}  // namespace seaprop::server
