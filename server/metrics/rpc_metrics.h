// RpcMetrics: latency and outcome of every gRPC call the server handles,
// taken by a server interceptor (grpc::experimental, in Debian's libgrpc++
// 1.51 as in current gRPC) so that no service method has to time itself and
// no early return is missed.
//
//   seaprop_rpc_duration_seconds{method}   histogram: unary calls from the
//       start of the call to its status; streaming calls (WatchRun,
//       PushSamples) to their first response message, or to the status when
//       there is none (a stream's whole length is the client's choice).
//   seaprop_rpc_handled_total{method,code} counter: calls ended, by status.
//
// `method` is "Service/Method" for the seaprop.v1 services named at
// construction (created up front, so they show 0 before their first call),
// "other" for anything else (health checks, reflection): the label's values
// are bounded whatever paths clients send.
#pragma once

#include <grpcpp/support/server_interceptor.h>
#include <prometheus/counter.h>
#include <prometheus/family.h>
#include <prometheus/histogram.h>
#include <prometheus/registry.h>

#include <array>
#include <atomic>
#include <map>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace seaprop::server {

class RpcMetrics {
 public:
  // The metrics of one method; its pointer is stable for the RpcMetrics' life.
  struct Method {
    std::string label;
    prometheus::Histogram* duration = nullptr;
    // By grpc::StatusCode (0..16), added to the family at the first call
    // that ends with that code (the family's Add is idempotent).
    std::array<std::atomic<prometheus::Counter*>, 17> handled{};
  };

  // `services`: full protobuf service names ("seaprop.v1.RunService"); their
  // methods are read from the generated descriptor pool.
  RpcMetrics(prometheus::Registry& registry, const std::vector<std::string>& services);

  // The metrics of a call to `path` ("/seaprop.v1.RunService/GetRun"), or
  // "other"'s. No lock, no allocation.
  Method& method(std::string_view path);
  void handled(Method& m, int grpc_code);

  // A factory list for grpc::ServerBuilder::experimental().SetInterceptorCreators.
  std::vector<std::unique_ptr<grpc::experimental::ServerInterceptorFactoryInterface>> interceptor_creators();

 private:
  Method& add(const std::string& label);

  prometheus::Family<prometheus::Histogram>& duration_;
  prometheus::Family<prometheus::Counter>& handled_;
  std::vector<std::unique_ptr<Method>> methods_;
  std::map<std::string, Method*, std::less<>> by_path_;  // read-only after construction
  Method* other_ = nullptr;
};

// "OK", "NOT_FOUND", ... as gRPC names the codes; "UNKNOWN" outside 0..16.
const char* grpc_code_name(int code);

}  // namespace seaprop::server
