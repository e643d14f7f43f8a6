// The backends compiled into the worker library.
#include "worker/builtin_backend.h"
#include "worker/engine_backend.h"
#include "worker/synthetic_backend.h"

namespace seaprop::worker {

void register_builtin_backends() {
  static const bool once = [] {
    EngineBackendRegistry::add({"builtin", {"ad", "blade"}, &BuiltinBackend::create});
    EngineBackendRegistry::add({"synthetic", {"synthetic"}, &SyntheticBackend::create});
    return true;
  }();
  (void)once;
}

}  // namespace seaprop::worker
