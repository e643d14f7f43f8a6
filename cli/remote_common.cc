#if defined(SEAPROP_WITH_CLIENT)
#include "cli/remote_common.h"

#include <google/protobuf/util/json_util.h>

#include <algorithm>
#include <ctime>
#include <iostream>

#include "cli/command_registry.h"
#include "client/grpc_channel.h"
#include "engine/case/case_loader.h"
#include "engine/case/case_validation.h"

namespace seaprop::cli {

void add_remote_options(CLI::App& command, RemoteOptions& options, bool with_json) {
  command.add_option("--server", options.server, "server host:port (else $SEAPROP_SERVER, config file, 127.0.0.1:50051)");
  command.add_option("--token", options.token, "bearer token (else $SEAPROP_TOKEN, config file)");
  command.add_option("--config", options.config_file, "client config (default ~/.config/seaprop/config.yaml)");
  if (with_json) command.add_flag("--json", options.json, "machine-readable JSON on stdout");
}

std::unique_ptr<client::SeapropClient> connect(const RemoteOptions& options) {
  client::ClientConfigFlags flags;
  if (!options.server.empty()) flags.server = options.server;
  if (!options.token.empty()) flags.token = options.token;
  if (!options.config_file.empty()) flags.config_file = options.config_file;
  auto config = client::resolve_client_config(flags, client::process_env());
  if (!config.is_ok()) {
    std::cerr << "seaprop: " << config.status().message() << "\n";
    set_exit_code(kExitUsage);
    return nullptr;
  }
  return std::make_unique<client::SeapropClient>(config.value());
}

void report_failure(const std::string& what, const grpc::Status& status, bool case_input) {
  std::cerr << "seaprop " << what << ": " << client::describe(status) << "\n";
  switch (status.error_code()) {
    case grpc::UNAVAILABLE:
    case grpc::DEADLINE_EXCEEDED: set_exit_code(kExitUnavailable); break;
    case grpc::UNAUTHENTICATED:
    case grpc::PERMISSION_DENIED: set_exit_code(kExitAuth); break;
    case grpc::NOT_FOUND: set_exit_code(kExitNotFound); break;
    case grpc::INVALID_ARGUMENT: set_exit_code(case_input ? kExitInvalidCase : kExitUsage); break;
    default: set_exit_code(kExitFailure);
  }
}

std::int64_t resolve_case_id(client::SeapropClient& client, const std::string& id_or_name) {
  const bool numeric = !id_or_name.empty() && std::all_of(id_or_name.begin(), id_or_name.end(), ::isdigit);
  if (numeric) return std::stoll(id_or_name);
  v1::GetCaseRequest request;
  request.set_name(id_or_name);
  v1::Case found;
  const grpc::Status status = client.get_case(request, &found);
  if (!status.ok()) {
    report_failure("case " + id_or_name, status);
    return 0;
  }
  return found.id();
}

bool load_and_validate_case(const std::string& path, v1::CaseSpec* spec) {
  std::vector<FieldError> errors;
  const Status loaded = load_case_file(path, spec, &errors);
  if (loaded.is_ok()) errors = validate_case(*spec);
  if (loaded.is_ok() && errors.empty()) return true;
  if (!loaded.is_ok() && errors.empty()) std::cerr << path << ": " << loaded.message() << "\n";
  for (const auto& error : errors) std::cerr << path << ": " << error.to_string() << "\n";
  set_exit_code(loaded.code() == StatusCode::kNotFound ? kExitUsage : kExitInvalidCase);
  return false;
}

std::string state_name(v1::RunState state) {
  return state == v1::RUN_STATE_UNSPECIFIED ? "-" : v1::RunState_Name(state);
}

std::optional<v1::RunState> parse_state(const std::string& name) {
  std::string upper = name;
  std::transform(upper.begin(), upper.end(), upper.begin(), ::toupper);
  v1::RunState state;
  if (v1::RunState_Parse(upper, &state)) return state;
  return std::nullopt;
}

std::string format_time(const google::protobuf::Timestamp& at) {
  if (at.seconds() == 0) return "-";
  const std::time_t t = static_cast<std::time_t>(at.seconds());
  std::tm tm{};
  gmtime_r(&t, &tm);
  char buffer[32];
  std::strftime(buffer, sizeof buffer, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return buffer;
}

std::string to_json(const google::protobuf::Message& message) {
  google::protobuf::util::JsonPrintOptions options;
  options.preserve_proto_field_names = true;
  options.always_print_primitive_fields = true;
  std::string out;
  (void)google::protobuf::util::MessageToJsonString(message, &out, options);
  return out;
}

}  // namespace seaprop::cli
#endif  // SEAPROP_WITH_CLIENT
