// RunService's data-heavy calls: WatchRun (replay then live) and GetSeries.
#include <algorithm>

#include "server/series/series_query.h"
#include "server/service/proto_convert.h"
#include "server/service/run_service_impl.h"
#include "server/storage/run_store.h"

namespace seaprop::server {
namespace {

// Rows per WatchRun samples message. A watcher holds one message being
// serialized and sent at a time; a pushed batch of 10 000 rows is 1.7 MB as
// one message, 100 watchers of it 340 MB of server memory (bench/
// worker_service_bench.cc memory100). Slices of 1024 rows keep a watcher's
// share near 0.35 MB; the client sees the same rows, in order.
constexpr int64_t kWatchMessageRows = 1024;

// Writes rows as messages of at most kWatchMessageRows; false when the
// client went away.
bool write_samples(const SampleRows& rows, int64_t run_id, grpc::ServerWriter<v1::WatchRunResponse>* writer) {
  const int64_t n = rows.channel_count;
  for (int64_t begin = 0; begin < rows.rows(); begin += kWatchMessageRows) {
    const int64_t end = std::min(rows.rows(), begin + kWatchMessageRows);
    v1::WatchRunResponse msg;
    v1::SampleBatch* b = msg.mutable_samples();
    b->set_run_id(run_id);
    b->set_first_step(rows.first_step + begin);
    b->set_channel_count(rows.channel_count);
    b->mutable_times_s()->Add(rows.times_s.begin() + begin, rows.times_s.begin() + end);
    b->mutable_values()->Add(rows.values.begin() + begin * n, rows.values.begin() + end * n);
    if (!writer->Write(msg)) return false;
  }
  return true;
}

}  // namespace

grpc::Status RunServiceImpl::WatchRun(grpc::ServerContext* ctx, const v1::WatchRunRequest* req,
                                      grpc::ServerWriter<v1::WatchRunResponse>* writer) {
  if (auto a = check_role(ctx, *state_.db, {Role::kUser}); !a.ok()) return a;
  if (req->from_step() < 0) return to_grpc(Status::invalid_argument("from_step: must be >= 0"));
  auto run = load(req->run_id());
  if (!run.is_ok()) return to_grpc(run.status());
  // Subscribe before anything is read from storage (see SampleFanout).
  auto watcher = state_.fanout->subscribe(req->run_id(), req->from_step(), run->stored_steps);
  if (!watcher.is_ok()) return to_grpc(watcher.status());
  bool header_sent = false;
  auto send_header = [&]() -> bool {
    auto fresh = load(req->run_id());
    if (!fresh.is_ok()) return false;
    v1::WatchRunResponse msg;
    to_proto(*fresh, *state_.roster, msg.mutable_header());
    header_sent = true;
    return writer->Write(msg);
  };
  if (!run->channels.empty() && !send_header()) return grpc::Status::OK;
  for (;;) {
    auto item = (*watcher)->next(std::chrono::milliseconds(500));
    if (!item.is_ok()) return to_grpc(item.status());
    v1::WatchRunResponse msg;
    switch (item->kind) {
      case WatchItem::Kind::kTimeout:
        if (ctx->IsCancelled()) return grpc::Status::CANCELLED;
        continue;
      case WatchItem::Kind::kCancelled:
        return grpc::Status::CANCELLED;
      case WatchItem::Kind::kShutdown:
        // Retryable: the client watches again from the step after the last
        // one it received when the server is back.
        return grpc::Status(grpc::UNAVAILABLE, "server shutting down: the watch resumes from step " +
                                                   std::to_string((*watcher)->next_step()) + " when it is back");
      case WatchItem::Kind::kSamples:
        if (!header_sent && !send_header()) return grpc::Status::OK;
        if (!write_samples(*item->rows, req->run_id(), writer)) return grpc::Status::OK;  // the client went away
        continue;
      case WatchItem::Kind::kEvent:
        to_proto(item->event, msg.mutable_event());
        break;
      case WatchItem::Kind::kFinal: {
        if (!header_sent && !send_header()) return grpc::Status::OK;
        auto fin = load(req->run_id());
        if (!fin.is_ok()) return to_grpc(fin.status());
        to_proto(*fin, msg.mutable_final());
        writer->Write(msg);
        return grpc::Status::OK;
      }
    }
    if (!writer->Write(msg)) return grpc::Status::OK;  // the client went away
  }
}

grpc::Status RunServiceImpl::GetSeries(grpc::ServerContext* ctx, const v1::GetSeriesRequest* req,
                                       v1::GetSeriesResponse* resp) {
  if (auto a = check_role(ctx, *state_.db, {Role::kUser}); !a.ok()) return a;
  const Limits& lim = state_.config.limits;
  if (req->max_points() < 0 || req->max_points() > lim.series_points) {
    return to_grpc(Status::resource_exhausted("limits.series_points: max_points must be 0.." +
                                              std::to_string(lim.series_points) + ", got " +
                                              std::to_string(req->max_points())));
  }
  if (req->max_points() == 1) return to_grpc(Status::invalid_argument("max_points: must be 0 or >= 2"));
  auto run = load(req->run_id());
  if (!run.is_ok()) return to_grpc(run.status());
  SeriesQuery q;
  q.run_id = req->run_id();
  for (const auto& name : req->channels()) {
    int index = -1;
    for (size_t i = 0; i < run->channels.size(); ++i) {
      if (run->channels[i].name == name) index = static_cast<int>(i);
    }
    if (index < 0) return to_grpc(Status::invalid_argument("channels: unknown channel '" + name + "' of run " +
                                                           std::to_string(q.run_id)));
    q.channels.push_back(index);
    *resp->add_channels() = v1::Channel();
    resp->mutable_channels()->rbegin()->set_name(name);
    resp->mutable_channels()->rbegin()->set_unit(run->channels[index].unit);
    resp->mutable_channels()->rbegin()->set_description(run->channels[index].description);
  }
  if (req->channels().empty()) {
    v1::Run tmp;
    to_proto(*run, &tmp);
    *resp->mutable_channels() = tmp.channels();
  }
  if (req->has_t_start_s()) q.t_start_s = req->t_start_s();
  if (req->has_t_end_s()) q.t_end_s = req->t_end_s();
  if (q.t_start_s > q.t_end_s) return to_grpc(Status::invalid_argument("t_start_s: must be <= t_end_s"));
  q.max_points = req->max_points();
  q.from_step = std::max<int64_t>(0, req->from_step());
  q.max_rows = lim.series_points;
  SeriesResult out;
  Status s = state_.db->read([&](Connection& c) {
    ASSIGN_OR_RETURN(auto r, query_series(c, q, static_cast<int>(run->channels.size())));
    out = std::move(r);
    return Status::ok();
  });
  if (!s.is_ok()) return to_grpc(s);
  resp->mutable_times_s()->Add(out.times_s.begin(), out.times_s.end());
  resp->mutable_values()->Add(out.values.begin(), out.values.end());
  resp->set_decimated(out.decimated);
  resp->set_first_step(out.first_step);
  resp->set_next_step(out.next_step);
  resp->set_source_rows(out.source_rows);
  return grpc::Status::OK;
}

}  // namespace seaprop::server
