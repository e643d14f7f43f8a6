// MetricsEndpoint: ServerMetrics served as Prometheus text on
// http://<metrics.listen>/metrics by prometheus-cpp's Exposer (civetweb,
// plain HTTP, 2 threads). The address is checked by check_config (a
// non-loopback one needs allow_insecure, as the gRPC listener does).
#pragma once

#include <memory>
#include <string>

#include "engine/common/status.h"
#include "server/metrics/server_metrics.h"

namespace prometheus {
class Exposer;
}

namespace seaprop::server {

class MetricsEndpoint {
 public:
  // Listens on `listen` (host:port, port 0 = any free one). UNAVAILABLE
  // naming the address when it cannot be bound. `metrics` must outlive the
  // endpoint.
  static Result<std::unique_ptr<MetricsEndpoint>> start(const std::string& listen, const ServerMetrics& metrics);
  ~MetricsEndpoint();

  int port() const { return port_; }

 private:
  MetricsEndpoint() = default;
  std::unique_ptr<prometheus::Exposer> exposer_;
  int port_ = 0;
};

}  // namespace seaprop::server
