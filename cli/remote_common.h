// What the remote sub-commands of `seaprop` share: the connection options
// (--server, --token, --config), the client, the mapping of gRPC failures to
// exit codes (command_registry.h) and small formatting helpers.
//
// Diagnostics go to stderr, data to stdout.
#pragma once

#if defined(SEAPROP_WITH_CLIENT)

#include <CLI/CLI.hpp>

#include <memory>
#include <optional>
#include <string>

#include "client/seaprop_client.h"

namespace seaprop::cli {

struct RemoteOptions {
  std::string server, token, config_file;
  bool json = false;
};

// Adds --server, --token, --config (and --json when `with_json`).
void add_remote_options(CLI::App& command, RemoteOptions& options, bool with_json = true);

// The client for `options` (flags, env, config file); nullptr after printing
// the error and setting the exit code.
std::unique_ptr<client::SeapropClient> connect(const RemoteOptions& options);

// Prints "seaprop <what>: <CODE>: <message>" to stderr and sets the exit
// code: UNAVAILABLE → 4, UNAUTHENTICATED/PERMISSION_DENIED → 5, NOT_FOUND → 6,
// INVALID_ARGUMENT → 3 for cases else 2, anything else → 1.
void report_failure(const std::string& what, const grpc::Status& status, bool case_input = false);

// Resolves a case given by id ("12") or by name; 0 after reporting failure.
std::int64_t resolve_case_id(client::SeapropClient& client, const std::string& id_or_name);

// Loads and validates a case file; false after printing every field error
// (exit code 3).
bool load_and_validate_case(const std::string& path, v1::CaseSpec* spec);

std::string state_name(v1::RunState state);
std::optional<v1::RunState> parse_state(const std::string& name);
std::string format_time(const google::protobuf::Timestamp& at);
// Protobuf message as JSON (proto field names), for --json.
std::string to_json(const google::protobuf::Message& message);

}  // namespace seaprop::cli

#endif  // SEAPROP_WITH_CLIENT
