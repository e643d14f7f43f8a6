// ShipResponseCache: the hull surface and the frequency-domain seakeeping
// (strip theory + added resistance) of a hull computed once and shared by
// every Simulation created through it. The validation report runs one hull
// (the DTC) 18 times at one speed: each run would otherwise read the STL,
// cut its sections and solve the strip theory again.
//
// A cached model is the one build_ship_response_model() returns for the
// first spec with its key, and its response at a list of frequencies is the
// one that model returned the first time: results are exactly those of an
// uncached run. The key is everything FrequencyDomainAnalysis::build() and
// load_case_hull_surface() read: spec.fluid, spec.hull, spec.motions, the
// operation's speed, and the context's case directory. The artifact resolver
// is not part of the key, so one cache serves one artifact store.
//
// Thread-safe: runs on several threads share one cache; two threads asking
// for the same key build it once (the second waits).
//
// Usage:
//   ShipResponseCache cache;
//   auto sim = Simulation::create(spec, cache.options(context));   // per run
#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <mutex>
#include <string>

#include "engine/simulation/simulation_options.h"

namespace seaprop {

class ShipResponseCache {
 public:
  ShipResponseCache();
  ~ShipResponseCache();
  ShipResponseCache(const ShipResponseCache&) = delete;
  ShipResponseCache& operator=(const ShipResponseCache&) = delete;

  // Options whose ship-response factory is this cache's (which must outlive
  // every Simulation created with them); `context` resolves the geometry.
  SimulationOptions options(const ShipResponseContext& context = {});

  // The spec's hull surface (motions.geometry stl or offsets), read once per
  // key; null when the spec has neither (a parametric hull or no motions).
  Result<std::shared_ptr<const CaseHullSurface>> hull_surface(const v1::CaseSpec& spec,
                                                              const ShipResponseContext& context);

  // As build_ship_response_model(), shared between specs of one key.
  Result<std::unique_ptr<ShipResponseModel>> model(const v1::CaseSpec& spec, const ShipResponseContext& context);

  struct Counts {
    std::int64_t models_built = 0, models_reused = 0;         // per model() call
    std::int64_t responses_solved = 0, responses_reused = 0;  // per response() call on a cached model
  };
  Counts counts() const;

  struct Entry;  // one key's model and responses (ship_response_cache.cc)

 private:
  std::shared_ptr<Entry> entry(const std::string& key, bool* created);

  mutable std::mutex mutex_;
  std::map<std::string, std::shared_ptr<Entry>> entries_;
  std::map<std::string, std::shared_ptr<const CaseHullSurface>> surfaces_;
  std::mutex surfaces_mutex_;  // held while a surface is read (one read per key)
  Counts counts_;
};

}  // namespace seaprop
