#include "server/metrics/rpc_metrics.h"

#include <google/protobuf/descriptor.h>

#include <chrono>

namespace seaprop::server {
namespace {

// Unary calls take milliseconds; AcquireJob long-polls up to
// limits.acquire_wait_ms (30 s by default), a stream's first response may
// wait for the run to start.
const prometheus::Histogram::BucketBoundaries kDurationBuckets = {0.001, 0.0025, 0.005, 0.01, 0.025, 0.05, 0.1,
                                                                  0.25,  0.5,    1,     2.5,  5,     10,   30};

using Clock = std::chrono::steady_clock;
namespace gx = grpc::experimental;

// One per call, made by gRPC through the factory and deleted with the call.
class RpcMetricsInterceptor final : public gx::Interceptor {
 public:
  RpcMetricsInterceptor(RpcMetrics& metrics, RpcMetrics::Method& method, bool streaming)
      : metrics_(metrics), method_(method), streaming_(streaming), start_(Clock::now()) {}

  void Intercept(gx::InterceptorBatchMethods* methods) override {
    if (streaming_ && methods->QueryInterceptionHookPoint(gx::InterceptionHookPoints::PRE_SEND_MESSAGE)) observe();
    if (methods->QueryInterceptionHookPoint(gx::InterceptionHookPoints::PRE_SEND_STATUS)) {
      observe();  // no-op when a stream's first message was timed
      metrics_.handled(method_, static_cast<int>(methods->GetSendStatus().error_code()));
    }
    methods->Proceed();
  }

 private:
  // The first call only: a bidirectional stream may read and write from
  // two threads.
  void observe() {
    if (observed_.exchange(true, std::memory_order_relaxed)) return;
    method_.duration->Observe(std::chrono::duration<double>(Clock::now() - start_).count());
  }

  RpcMetrics& metrics_;
  RpcMetrics::Method& method_;
  const bool streaming_;
  const Clock::time_point start_;
  std::atomic<bool> observed_{false};
};

class RpcMetricsInterceptorFactory final : public gx::ServerInterceptorFactoryInterface {
 public:
  explicit RpcMetricsInterceptorFactory(RpcMetrics& metrics) : metrics_(metrics) {}
  gx::Interceptor* CreateServerInterceptor(gx::ServerRpcInfo* info) override {
    const bool streaming = info->type() != gx::ServerRpcInfo::Type::UNARY;
    return new RpcMetricsInterceptor(metrics_, metrics_.method(info->method() ? info->method() : ""), streaming);
  }

 private:
  RpcMetrics& metrics_;
};

}  // namespace

RpcMetrics::RpcMetrics(prometheus::Registry& registry, const std::vector<std::string>& services)
    : duration_(prometheus::BuildHistogram()
                    .Name("seaprop_rpc_duration_seconds")
                    .Help("gRPC calls handled: unary calls to their status, streaming calls (WatchRun, "
                          "PushSamples) to their first response message (or their status when there is none)")
                    .Register(registry)),
      handled_(prometheus::BuildCounter()
                   .Name("seaprop_rpc_handled_total")
                   .Help("gRPC calls ended, by method and status code")
                   .Register(registry)) {
  const google::protobuf::DescriptorPool* pool = google::protobuf::DescriptorPool::generated_pool();
  for (const std::string& name : services) {
    const google::protobuf::ServiceDescriptor* service = pool->FindServiceByName(name);
    if (service == nullptr) continue;  // not linked in: its calls count as "other"
    for (int i = 0; i < service->method_count(); ++i) {
      const std::string label = service->name() + "/" + service->method(i)->name();
      by_path_["/" + service->full_name() + "/" + service->method(i)->name()] = &add(label);
    }
  }
  other_ = &add("other");
}

RpcMetrics::Method& RpcMetrics::add(const std::string& label) {
  auto m = std::make_unique<Method>();
  m->label = label;
  m->duration = &duration_.Add({{"method", label}}, kDurationBuckets);
  methods_.push_back(std::move(m));
  return *methods_.back();
}

RpcMetrics::Method& RpcMetrics::method(std::string_view path) {
  auto it = by_path_.find(path);
  return it == by_path_.end() ? *other_ : *it->second;
}

void RpcMetrics::handled(Method& m, int code) {
  if (code < 0 || code >= static_cast<int>(m.handled.size())) code = 2;  // UNKNOWN
  prometheus::Counter* counter = m.handled[code].load(std::memory_order_acquire);
  if (counter == nullptr) {
    counter = &handled_.Add({{"method", m.label}, {"code", grpc_code_name(code)}});
    m.handled[code].store(counter, std::memory_order_release);
  }
  counter->Increment();
}

std::vector<std::unique_ptr<gx::ServerInterceptorFactoryInterface>> RpcMetrics::interceptor_creators() {
  std::vector<std::unique_ptr<gx::ServerInterceptorFactoryInterface>> out;
  out.push_back(std::make_unique<RpcMetricsInterceptorFactory>(*this));
  return out;
}

const char* grpc_code_name(int code) {
  static const char* const kNames[] = {
      "OK",        "CANCELLED",      "UNKNOWN",           "INVALID_ARGUMENT",   "DEADLINE_EXCEEDED",
      "NOT_FOUND", "ALREADY_EXISTS", "PERMISSION_DENIED", "RESOURCE_EXHAUSTED", "FAILED_PRECONDITION",
      "ABORTED",   "OUT_OF_RANGE",   "UNIMPLEMENTED",     "INTERNAL",           "UNAVAILABLE",
      "DATA_LOSS", "UNAUTHENTICATED"};
  return code >= 0 && code < 17 ? kNames[code] : "UNKNOWN";
}

}  // namespace seaprop::server
