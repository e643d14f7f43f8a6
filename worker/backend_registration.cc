// The backends compiled into the worker library, and which of them a worker
// offers.
#include <spdlog/spdlog.h>

#include <algorithm>
#include <cstdlib>

#include "engine/openfoam/openfoam_runner.h"
#include "worker/builtin_backend.h"
#include "worker/engine_backend.h"
#include "worker/openfoam_backend.h"
#include "worker/synthetic_backend.h"
#include "worker/worker_config.h"

namespace seaprop::worker {
namespace {

bool listed(const std::vector<std::string>& names, const std::string& name) {
  return std::find(names.begin(), names.end(), name) != names.end();
}

OpenFoamWorkerSettings openfoam_settings(const WorkerConfig& config) {
  OpenFoamWorkerSettings settings;
  settings.max_ranks = config.openfoam_max_ranks;
  settings.mpirun_arguments = config.openfoam_mpirun_args;
  const char* tmp = std::getenv("TMPDIR");
  settings.scratch_directory = config.openfoam_scratch_dir.empty()
                                   ? std::filesystem::path(tmp && *tmp ? tmp : "/tmp") / "seaprop-worker-cases"
                                   : std::filesystem::path(config.openfoam_scratch_dir);
  settings.keep_case_directories = config.openfoam_keep_cases;
  settings.plugin_path = config.openfoam_plugin.empty()
                             ? default_openfoam_plugin_path()
                             : std::filesystem::absolute(config.openfoam_plugin).lexically_normal().string();
  settings.checkpoint_max_bytes = config.openfoam_checkpoint_max_bytes;
  settings.checkpoint_directory = config.openfoam_checkpoint_dir;
  return settings;
}

}  // namespace

void register_builtin_backends() {
  static const bool once = [] {
    EngineBackendRegistry::add(
        {"builtin", {"ad", "blade"}, [](const BackendJob& job) { return BuiltinBackend::create(job.model, job.spec); }});
    EngineBackendRegistry::add({"synthetic", {"synthetic"},
                                [](const BackendJob& job) { return SyntheticBackend::create(job.model, job.spec); }});
    return true;
  }();
  (void)once;
}

Result<std::vector<v1::BackendOffer>> configure_backends(const WorkerConfig& config) {
  register_builtin_backends();
  std::vector<v1::BackendOffer> offers;
  const bool all = config.backends.empty();
  if (all || listed(config.backends, "builtin")) {
    v1::BackendOffer builtin;
    builtin.set_name("builtin");
    builtin.set_max_ranks(1);
    // The built-in engines' models (stand-ins included, for run_model_as), or the configured ones.
    std::vector<std::string> models = config.models;
    if (models.empty())
      for (const auto& entry : EngineBackendRegistry::entries())
        if (entry.name != "openfoam") models.insert(models.end(), entry.models.begin(), entry.models.end());
    for (const auto& m : models) builtin.add_models(m);
    offers.push_back(builtin);
  }
  if (all || listed(config.backends, "openfoam")) {
    if (!config.openfoam_dir.empty()) ::setenv("WM_PROJECT_DIR", config.openfoam_dir.c_str(), 1);
    const OpenFoamWorkerSettings settings = openfoam_settings(config);
    const Status available = check_openfoam_backend(settings.max_ranks, settings.plugin_path);
    if (!available.is_ok() && !all)
      return Status::failed_precondition("backends: openfoam is listed but unavailable: " + available.message());
    if (!available.is_ok()) {
      spdlog::info("event=backend_off backend=openfoam reason=\"{}\"", available.message());
    } else {
      register_openfoam_backend(settings);
      v1::BackendOffer openfoam;
      openfoam.set_name("openfoam");
      openfoam.set_max_ranks(settings.max_ranks);
      if (config.models.empty() || listed(config.models, "ad")) openfoam.add_models("ad");
      offers.push_back(openfoam);
      spdlog::info("event=backend_on backend=openfoam max_ranks={} scratch={} plugin={}", settings.max_ranks,
                   settings.scratch_directory.string(), settings.plugin_path);
    }
  }
  return offers;
}

}  // namespace seaprop::worker
