// /api/runs/ID/stream: a run's samples, events and final state as
// Server-Sent Events (https://html.spec.whatwg.org/multipage/server-sent-events.html).
//
//   event: header    the run (API JSON) and the charted channels
//   event: samples   id: the next step; {"first_step", "next_step", "t", "v"}
//                    (ChartFeed: decimated, covering its steps whole)
//   event: run_event a state change (RunEvent JSON)
//   event: final     the run in its final state; the stream then ends
//
// The stream starts at ?from=STEP or at the Last-Event-ID a reconnecting
// EventSource sends (the id of the last samples event = the next step), so
// a page that reconnects (server restart, network) sees each step once. It
// is a fan-out watcher like WatchRun: limits.watchers_per_run applies per
// run, limits.http_sse_clients over all runs (each stream holds a thread).
// SampleFanout::shutdown() ends it at once; the browser then reconnects.
#include <spdlog/spdlog.h>

#include <nlohmann/json.hpp>

#include "server/http/chart_feed.h"
#include "server/http/web_context.h"
#include "server/service/proto_convert.h"

namespace seaprop::server::web {
namespace {

// The channels a run page charts, when the run has them.
const std::vector<std::string>& charted_channels() {
  static const std::vector<std::string> names = {"thrust", "torque", "KT", "KQ", "speed", "heave", "pitch"};
  return names;
}

// A comment line now and then: a client that went away is noticed at the
// next write, not only at the next sample.
constexpr auto kKeepAlive = std::chrono::seconds(10);

struct Stream {
  Context* ctx = nullptr;
  int64_t run_id = 0;
  std::unique_ptr<Watcher> watcher;
  std::unique_ptr<ChartFeed> feed;
  std::vector<std::string> channels;  // the charted ones, in feed order
  std::string header;                 // the first event, sent on the first call
  bool finished = false;
  bool described = false;  // the header named the run's channels
  std::chrono::steady_clock::time_point last_write = std::chrono::steady_clock::now();
  ~Stream() { ctx->streams.fetch_sub(1); }
};

std::string event(const char* name, const std::string& data, int64_t id = -1) {
  std::string out = std::string("event: ") + name + "\n";
  if (id >= 0) out += "id: " + std::to_string(id) + "\n";
  return out + "data: " + data + "\n\n";
}

std::string samples_event(const ChartUpdate& u) {
  nlohmann::json j = {{"first_step", u.first_step}, {"next_step", u.next_step}, {"t", u.times_s}, {"v", u.values}};
  return event("samples", j.dump(), u.next_step);
}

Result<int64_t> start_step(const httplib::Request& req) {
  std::string text = req.get_param_value("from");
  const char* field = "from";
  if (req.has_header("Last-Event-ID")) {
    text = req.get_header_value("Last-Event-ID");
    field = "Last-Event-ID";
  }
  if (text.empty()) return int64_t{0};
  if (text == "0") return int64_t{0};
  return parse_id(text, field);
}

// Reads the run again and sets up the charted channels and the feed; returns
// the header event. A run without samples has no channel list yet: its
// stream describes it again at its first samples.
Result<std::string> describe(Stream& s, int64_t from_step) {
  ASSIGN_OR_RETURN(RunRow row, load_run_row(*s.ctx, s.run_id));
  std::vector<int> indices;
  nlohmann::json units = nlohmann::json::object();
  s.channels.clear();
  for (const std::string& name : charted_channels()) {
    for (int i = 0; i < row.run.channels_size(); ++i) {
      if (row.run.channels(i).name() != name) continue;
      indices.push_back(i);
      s.channels.push_back(name);
      units[name] = row.run.channels(i).unit();
    }
  }
  s.described = row.run.channels_size() > 0;
  s.feed = std::make_unique<ChartFeed>(indices, row.run.stored_steps());
  nlohmann::json header = {{"run", nlohmann::json::parse(to_json(row.run))},
                           {"channels", s.channels},
                           {"units", units},
                           {"from_step", from_step},
                           {"case_name", row.case_name},
                           {"duration_s", row.duration_s}};
  return event("header", header.dump());
}

// One call of the chunked content provider: writes what is ready, waiting up
// to a ChartFeed interval for it. False ends the response.
bool pump(Stream& s, httplib::DataSink& sink) {
  const auto write = [&](const std::string& text) {
    s.last_write = std::chrono::steady_clock::now();
    return sink.write(text.data(), text.size());
  };
  if (s.finished) {
    sink.done();
    return true;
  }
  if (!s.header.empty()) {
    const std::string header = std::move(s.header);
    s.header.clear();
    return write(header);
  }
  auto now = std::chrono::steady_clock::now();
  auto item = s.watcher->next(s.feed->wait_hint(now, std::chrono::milliseconds(1000)));
  now = std::chrono::steady_clock::now();
  if (!item.is_ok()) {
    spdlog::warn("event=http_stream_failed run={} error=\"{}\"", s.run_id, item.status().message());
    return false;
  }
  std::string out;
  switch (item->kind) {
    case WatchItem::Kind::kSamples:
      if (!s.described) {
        auto header = describe(s, item->rows->first_step);
        if (!header.is_ok()) return false;
        out += *header;
      }
      s.feed->add(*item->rows, now);
      break;
    case WatchItem::Kind::kEvent: {
      v1::RunEvent e;
      to_proto(item->event, &e);
      out += event("run_event", to_json(e));
      break;
    }
    case WatchItem::Kind::kFinal: {
      while (auto u = s.feed->take(now, true)) out += samples_event(*u);
      auto row = load_run_row(*s.ctx, s.run_id);
      if (row.is_ok()) out += event("final", to_json(row->run));
      s.finished = true;
      return write(out);
    }
    case WatchItem::Kind::kShutdown:
      // Ends the response; the EventSource reconnects with Last-Event-ID.
      sink.done();
      return true;
    case WatchItem::Kind::kCancelled:
    case WatchItem::Kind::kTimeout:
      break;
  }
  if (auto u = s.feed->take(now)) out += samples_event(*u);
  if (out.empty() && now - s.last_write > kKeepAlive) out = ": keep-alive\n\n";
  if (out.empty()) return sink.is_writable();
  return write(out);
}

}  // namespace

void run_stream(Context& ctx, const httplib::Request& req, int64_t run_id, httplib::Response& res) {
  auto from = start_step(req);
  if (!from.is_ok()) return send_error_json(res, from.status());
  const int limit = ctx.state.config.limits.http_sse_clients;
  if (ctx.streams.fetch_add(1) >= limit) {
    ctx.streams.fetch_sub(1);
    return send_error_json(res, Status::unavailable("limits.http_sse_clients: " + std::to_string(limit) +
                                                    " live streams are open; try again later"));
  }
  auto s = std::make_shared<Stream>();
  s->ctx = &ctx;  // from here ~Stream gives the slot back
  s->run_id = run_id;
  auto row = load_run_row(ctx, run_id);
  if (!row.is_ok()) return send_error_json(res, row.status());
  // Subscribe before anything is read from storage (see SampleFanout).
  auto watcher = ctx.state.fanout->subscribe(run_id, *from, row->run.stored_steps());
  if (!watcher.is_ok()) return send_error_json(res, watcher.status());
  s->watcher = std::move(*watcher);
  auto header = describe(*s, *from);
  if (!header.is_ok()) return send_error_json(res, header.status());
  // retry: how long the EventSource waits before it reconnects.
  s->header = "retry: 1000\n\n" + *header;
  res.set_header("Cache-Control", "no-cache");
  res.set_header("X-Accel-Buffering", "no");
  res.set_chunked_content_provider(
      "text/event-stream", [s](size_t, httplib::DataSink& sink) { return pump(*s, sink); },
      [s](bool) { s->watcher->cancel(); });
}

}  // namespace seaprop::server::web
