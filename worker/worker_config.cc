#include "worker/worker_config.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <functional>
#include <map>

#include "engine/common/file_reader.h"
#include "engine/common/version.h"

namespace seaprop::worker {
namespace {

using Setter = std::function<void(const YAML::Node&, WorkerConfig&)>;

template <typename T>
Setter set(T WorkerConfig::*member) {
  return [member](const YAML::Node& node, WorkerConfig& config) { config.*member = node.as<T>(); };
}

const std::map<std::string, Setter>& setters() {
  static const std::map<std::string, Setter> table = {
      {"server", set(&WorkerConfig::server)},
      {"token", set(&WorkerConfig::token)},
      {"token_file", set(&WorkerConfig::token_file)},
      {"tls", set(&WorkerConfig::tls)},
      {"ca_file", set(&WorkerConfig::ca_file)},
      {"name", set(&WorkerConfig::name)},
      {"concurrency", set(&WorkerConfig::concurrency)},
      {"models", set(&WorkerConfig::models)},
      {"batch_samples", set(&WorkerConfig::batch_samples)},
      {"batch_max_ms", set(&WorkerConfig::batch_max_ms)},
      {"heartbeat_ms", set(&WorkerConfig::heartbeat_ms)},
      {"checkpoint_interval_s", set(&WorkerConfig::checkpoint_interval_s)},
      {"checkpoint_samples", set(&WorkerConfig::checkpoint_samples)},
      {"acquire_wait_ms", set(&WorkerConfig::acquire_wait_ms)},
      {"backoff_initial_ms", set(&WorkerConfig::backoff_initial_ms)},
      {"backoff_max_ms", set(&WorkerConfig::backoff_max_ms)},
      {"max_in_flight_batches", set(&WorkerConfig::max_in_flight_batches)},
      {"max_samples_per_s", set(&WorkerConfig::max_samples_per_s)},
      {"log_level", set(&WorkerConfig::log_level)},
      {"artifact_cache_dir", set(&WorkerConfig::artifact_cache_dir)},
      {"run_model_as", set(&WorkerConfig::run_model_as)},
      {"backends", set(&WorkerConfig::backends)},
      {"openfoam_dir", set(&WorkerConfig::openfoam_dir)},
      {"openfoam_max_ranks", set(&WorkerConfig::openfoam_max_ranks)},
      {"openfoam_mpirun_args", set(&WorkerConfig::openfoam_mpirun_args)},
      {"openfoam_scratch_dir", set(&WorkerConfig::openfoam_scratch_dir)},
      {"openfoam_keep_cases", set(&WorkerConfig::openfoam_keep_cases)},
      {"openfoam_plugin", set(&WorkerConfig::openfoam_plugin)},
      {"openfoam_checkpoint_max_bytes", set(&WorkerConfig::openfoam_checkpoint_max_bytes)},
      {"openfoam_checkpoint_dir", set(&WorkerConfig::openfoam_checkpoint_dir)},
  };
  return table;
}

Status check(bool ok, const std::string& option, const std::string& value, const std::string& rule) {
  return ok ? Status::ok() : Status::invalid_argument(option + ": " + rule + ", got " + value);
}

}  // namespace

Status load_worker_config_file(const std::string& path, WorkerConfig* config) {
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const YAML::Exception& e) {
    return Status::invalid_argument(path + ": cannot read as YAML: " + e.what());
  }
  if (root.IsNull()) return Status::ok();
  if (!root.IsMap()) return Status::invalid_argument(path + ": must be a mapping of option: value");
  for (const auto& item : root) {
    const auto key = item.first.as<std::string>();
    const auto it = setters().find(key);
    if (it == setters().end()) return Status::invalid_argument(path + ": unknown option \"" + key + "\"");
    try {
      it->second(item.second, *config);
    } catch (const YAML::Exception& e) {
      return Status::invalid_argument(path + ": " + key + ": wrong type: " + e.what());
    }
  }
  return Status::ok();
}

Status load_worker_files(WorkerConfig& config) {
  if (config.token.empty() && !config.token_file.empty()) {
    Result<std::string> token = read_first_line(config.token_file);
    if (!token.is_ok()) return Status::invalid_argument("token_file: " + token.status().message());
    if (token->empty()) return Status::invalid_argument("token_file: " + config.token_file + " holds no token");
    config.token = std::move(*token);
  }
  if (!config.ca_file.empty()) {
    ASSIGN_OR_RETURN(config.ca_pem, read_setting_file("ca_file", config.ca_file));
  }
  return Status::ok();
}

Status validate_worker_config(const WorkerConfig& c) {
  for (const Status& s : {
           check(!c.server.empty(), "server", "\"\"", "must be host:port"),
           check(c.concurrency >= 1 && c.concurrency <= 256, "concurrency", std::to_string(c.concurrency), "must be 1..256"),
           check(c.batch_samples >= 1 && c.batch_samples <= 1000000, "batch_samples", std::to_string(c.batch_samples), "must be 1..1000000"),
           check(c.batch_max_ms >= 1 && c.batch_max_ms <= 60000, "batch_max_ms", std::to_string(c.batch_max_ms), "must be 1..60000"),
           check(c.heartbeat_ms >= 0 && c.heartbeat_ms <= 600000, "heartbeat_ms", std::to_string(c.heartbeat_ms), "must be 0..600000"),
           check(c.checkpoint_interval_s > 0, "checkpoint_interval_s", std::to_string(c.checkpoint_interval_s), "must be > 0"),
           check(c.checkpoint_samples >= 0, "checkpoint_samples", std::to_string(c.checkpoint_samples), "must be >= 0"),
           check(c.acquire_wait_ms >= 0, "acquire_wait_ms", std::to_string(c.acquire_wait_ms), "must be >= 0"),
           check(c.backoff_initial_ms >= 1 && c.backoff_max_ms >= c.backoff_initial_ms, "backoff_max_ms",
                 std::to_string(c.backoff_max_ms), "must be >= backoff_initial_ms >= 1"),
           check(c.max_in_flight_batches >= 1, "max_in_flight_batches", std::to_string(c.max_in_flight_batches), "must be >= 1"),
           check(std::all_of(c.run_model_as.begin(), c.run_model_as.end(),
                             [](const std::string& p) { return p.find('=') != std::string::npos; }),
                 "run_model_as", "(see config)", "entries must be served=runs_as"),
           check(c.max_samples_per_s >= 0, "max_samples_per_s", std::to_string(c.max_samples_per_s), "must be >= 0"),
           check(std::all_of(c.backends.begin(), c.backends.end(),
                             [](const std::string& b) { return b == "builtin" || b == "openfoam"; }),
                 "backends", "(see config)", "entries must be builtin or openfoam"),
           check(c.openfoam_max_ranks >= 1 && c.openfoam_max_ranks <= 1024, "openfoam_max_ranks",
                 std::to_string(c.openfoam_max_ranks), "must be 1..1024"),
           check(c.openfoam_checkpoint_max_bytes >= 0, "openfoam_checkpoint_max_bytes",
                 std::to_string(c.openfoam_checkpoint_max_bytes), "must be >= 0 (0: never sent to the server)"),
       })
    if (!s.is_ok()) return s;
  return Status::ok();
}

std::string advertised_engine_version(const WorkerConfig& config) {
  std::string text = engine_version_text();
  if (config.run_model_as.empty()) return text;
  text += "; NOT the engine's results: models substituted";
  for (const auto& pair : config.run_model_as) text += " " + pair;
  return text;
}

std::string effective_model(const WorkerConfig& config, const std::string& model) {
  for (const auto& pair : config.run_model_as)
    if (pair.substr(0, pair.find('=')) == model) return pair.substr(pair.find('=') + 1);
  return model;
}

}  // namespace seaprop::worker
