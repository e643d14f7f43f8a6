// gRPC plumbing shared by the CLI's client and the worker: the channel to the
// server (TLS or plain text) and the bearer-token metadata.
#pragma once

#include <grpcpp/grpcpp.h>

#include <memory>
#include <string>

#include "client/client_config.h"
#include "engine/common/status.h"

namespace seaprop::client {

// A channel to config.server. Plain text unless config.tls; large messages
// allowed (sample batches and series pages are up to tens of MB).
std::shared_ptr<grpc::Channel> make_channel(const ClientConfig& config);

// Adds "authorization: Bearer <token>" (when the token is set) and a deadline
// `timeout_ms` from now (when > 0).
void prepare_context(grpc::ClientContext& context, const std::string& token, int timeout_ms);

// "UNAVAILABLE: connection refused" style text of a gRPC status.
std::string describe(const grpc::Status& status);

// Whether a failed call may be retried without changing anything twice.
bool is_transient(const grpc::Status& status);

// Whether a failed call was refused because the server's storage is full
// (RESOURCE_EXHAUSTED with the trailing metadata seaprop-retry-reason:
// storage-full, set by server/service/server_state.h): unlike a limit the
// request broke, it succeeds once space is freed, so it is retried later.
bool is_storage_full(const grpc::ClientContext& context, const grpc::Status& status);

}  // namespace seaprop::client
