#include "engine/report/case_runner.h"

#include <atomic>
#include <chrono>
#include <filesystem>
#include <ctime>
#include <thread>

#include "engine/case/case_loader.h"
#include "engine/case/case_overrides.h"
#include "engine/simulation/ship_response_cache.h"
#include "engine/simulation/simulation.h"

namespace seaprop::report {
namespace {

// Keeps the chosen channels of every batch as a Series.
class ChannelCollector final : public SampleSink {
 public:
  ChannelCollector(const std::vector<ChannelInfo>& all, const std::vector<std::string>& keep) {
    for (const auto& name : keep)
      for (std::size_t c = 0; c < all.size(); ++c)
        if (all[c].name == name) {
          source_.push_back(c);
          series_.channels.push_back(all[c]);
        }
  }
  Status write(const SampleBatch& batch) override {
    if (source_.empty()) return Status::ok();
    for (std::size_t r = 0; r < batch.size(); ++r) {
      series_.times_s.push_back(batch.times_s[r]);
      for (std::size_t c : source_) series_.values.push_back(batch.value(r, c));
    }
    return Status::ok();
  }
  Series take() { return std::move(series_); }

 private:
  std::vector<std::size_t> source_;
  Series series_;
};

// The same kind of error with `context` in front of its message.
Status with_context(const std::string& context, const Status& s) {
  const std::string m = context + ": " + s.message();
  switch (s.code()) {
    case StatusCode::kInvalidArgument: return Status::invalid_argument(m);
    case StatusCode::kOutOfRange: return Status::out_of_range(m);
    case StatusCode::kFailedPrecondition: return Status::failed_precondition(m);
    case StatusCode::kNotFound: return Status::not_found(m);
    default: return Status::internal(m);
  }
}

// CPU time of the calling thread: what a run costs, whatever else shares the cores.
double thread_cpu_seconds() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

Result<CaseRunResult> run_one(const CaseRunRequest& request, ShipResponseCache* cache) {
  const auto start = std::chrono::steady_clock::now();
  const double cpu_start = thread_cpu_seconds();
  SimulationOptions options;
  if (cache != nullptr) {
    ShipResponseContext context;
    auto surface = cache->hull_surface(request.spec, context);
    if (!surface.is_ok()) return with_context(request.label, surface.status());
    context.hull_surface = *surface;
    options = cache->options(context);
  }
  auto sim = Simulation::create(request.spec, options);
  if (!sim.is_ok()) return with_context(request.label, sim.status());
  Simulation& s = **sim;
  ChannelCollector sink(s.channels(), request.keep_channels);
  while (!s.finished())
    if (Status status = s.advance(8192, sink); !status.is_ok())
      return with_context(request.label + ": at t = " + std::to_string(s.time_s()) + " s", status);
  auto text = s.summary_json();
  if (!text.is_ok()) return with_context(request.label, text.status());
  CaseRunResult out;
  out.label = request.label;
  out.summary = nlohmann::json::parse(*text);
  out.series = sink.take();
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  out.cpu_seconds = thread_cpu_seconds() - cpu_start;
  return out;
}

}  // namespace

Result<v1::CaseSpec> load_example_case(const std::string& examples_dir, const std::string& file,
                                       const std::vector<std::string>& overrides) {
  v1::CaseSpec spec;
  std::vector<FieldError> errors;
  const std::string path = examples_dir + "/" + file;
  Status status = load_case_file(path, &spec, &errors);
  if (!status.is_ok()) return with_context(path, status);
  if (!errors.empty()) return Status::invalid_argument(path + ": " + errors.front().to_string());
  for (const auto& o : overrides)
    if (Status s = apply_override(&spec, o); !s.is_ok()) return with_context(path + ": --set " + o, s);
  // A relative hull STL path is from the case file's directory (case.proto):
  // make it absolute so the run does not depend on the working directory.
  if (spec.has_motions() && spec.motions().geometry().has_stl() && spec.motions().geometry().stl().has_path()) {
    const std::filesystem::path stl = spec.motions().geometry().stl().path();
    if (stl.is_relative())
      spec.mutable_motions()->mutable_geometry()->mutable_stl()->set_path((std::filesystem::path(examples_dir) / stl).string());
  }
  return spec;
}

Result<std::vector<CaseRunResult>> run_cases(const std::vector<CaseRunRequest>& requests, int threads,
                                             bool share_seakeeping) {
  ShipResponseCache cache;
  ShipResponseCache* shared = share_seakeeping ? &cache : nullptr;
  if (threads <= 0) threads = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  std::vector<Result<CaseRunResult>> results(requests.size(), Status::internal("not run"));
  std::vector<std::size_t> order;  // long runs first, then request order
  for (int pass = 0; pass < 2; ++pass)
    for (std::size_t i = 0; i < requests.size(); ++i)
      if (requests[i].long_running == (pass == 0)) order.push_back(i);
  std::atomic<std::size_t> next{0};
  auto worker = [&] {
    for (std::size_t k = next++; k < order.size(); k = next++) results[order[k]] = run_one(requests[order[k]], shared);
  };
  std::vector<std::thread> pool;
  for (int t = 1; t < threads && static_cast<std::size_t>(t) < requests.size(); ++t) pool.emplace_back(worker);
  worker();
  for (auto& t : pool) t.join();
  std::vector<CaseRunResult> out;
  out.reserve(requests.size());
  for (auto& r : results) {
    if (!r.is_ok()) return r.status();
    out.push_back(std::move(*r));
  }
  return out;
}

}  // namespace seaprop::report
