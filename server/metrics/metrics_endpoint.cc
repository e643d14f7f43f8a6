#include "server/metrics/metrics_endpoint.h"

#include <prometheus/exposer.h>

#include <stdexcept>
#include <vector>

namespace seaprop::server {

MetricsEndpoint::~MetricsEndpoint() = default;

Result<std::unique_ptr<MetricsEndpoint>> MetricsEndpoint::start(const std::string& listen,
                                                                const ServerMetrics& metrics) {
  std::unique_ptr<MetricsEndpoint> endpoint(new MetricsEndpoint());
  try {
    // A scrape is one short GET; a client that stalls mid-request gives its
    // thread back after request_timeout_ms.
    endpoint->exposer_ = std::make_unique<prometheus::Exposer>(
        std::vector<std::string>{"listening_ports", listen, "num_threads", "2", "request_timeout_ms", "10000"});
  } catch (const std::exception& e) {
    // civetweb says only "null context ... Possible problem binding to port".
    return Status::unavailable("metrics.listen: cannot listen on " + listen +
                               " (in use, or not an address of this host): " + e.what());
  }
  for (const auto& c : metrics.collectables()) endpoint->exposer_->RegisterCollectable(c);
  const std::vector<int> ports = endpoint->exposer_->GetListeningPorts();
  endpoint->port_ = ports.empty() ? 0 : ports.front();
  return endpoint;
}

}  // namespace seaprop::server
