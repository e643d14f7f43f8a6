// Engine run time for the two reference runs (one core, best of N):
//   - a 60 s DTC regular-wave AD run with 100 Hz output (examples/dtc_waves_case3.yaml),
//   - a 6-minute full-scale irregular run with 200 wave components
//     (examples/teu14000_sea_state.yaml without its calm run-in);
// target: each under 0.5 s; and
//   - a 30 s DTC regular-wave run with the blade-resolved model at 2° per
//     step, 5 blades × 20 strips; target under 2 s.
// Run with bench/run (Release build).
#include <chrono>
#include <cstdio>
#include <string>
#include <vector>

#include "engine/case/case_loader.h"
#include "engine/case/case_overrides.h"
#include "engine/simulation/simulation.h"

namespace {

class CountingSink final : public seaprop::SampleSink {
 public:
  seaprop::Status write(const seaprop::SampleBatch& batch) override {
    samples += batch.size();
    return seaprop::Status::ok();
  }
  std::size_t samples = 0;
};

struct Figure {
  double best_s = 1e9;
  std::size_t samples = 0;
};

Figure time_case(const std::string& file, const std::vector<std::string>& overrides, int repeats) {
  seaprop::v1::CaseSpec spec;
  std::vector<seaprop::FieldError> errors;
  if (!seaprop::load_case_file(std::string(SEAPROP_SOURCE_DIR) + "/examples/" + file, &spec, &errors).is_ok()) {
    std::fprintf(stderr, "cannot load %s\n", file.c_str());
    std::exit(1);
  }
  for (const auto& o : overrides) (void)seaprop::apply_override(&spec, o);
  Figure figure;
  for (int r = 0; r < repeats; ++r) {
    const auto start = std::chrono::steady_clock::now();
    auto sim = seaprop::Simulation::create(spec);
    if (!sim.is_ok()) {
      std::fprintf(stderr, "%s: %s\n", file.c_str(), sim.status().message().c_str());
      std::exit(1);
    }
    CountingSink sink;
    while (!(*sim)->finished()) (void)(*sim)->advance(4096, sink);
    auto summary = (*sim)->summary_json();
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    figure.best_s = std::min(figure.best_s, seconds);
    figure.samples = sink.samples;
    if (!summary.is_ok()) std::exit(1);
  }
  return figure;
}

}  // namespace

int main(int argc, char** argv) {
  const int repeats = argc > 1 ? std::atoi(argv[1]) : 5;
  const Figure regular = time_case("dtc_waves_case3.yaml", {"numerics.duration_s=60"}, repeats);
  const Figure irregular = time_case("teu14000_sea_state.yaml", {"numerics.duration_s=360", "numerics.calm_run_in_s=0"}, repeats);
  const Figure blade = time_case("dtc_waves_case3.yaml",
                                 {"model.kind=blade", "numerics.angle_increment_deg=2", "numerics.duration_s=30",
                                  "model.blade_resolved.strips_per_blade=20"},
                                 repeats);
  std::printf("engine_bench (best of %d, create + run + summary, one thread)\n", repeats);
  std::printf("  DTC regular waves, AD, 60 s at 100 Hz output     %7.3f s  (%zu samples)  target < 0.5 s: %s\n",
              regular.best_s, regular.samples, regular.best_s < 0.5 ? "met" : "NOT met");
  std::printf("  14 000 TEU irregular, AD, 6 min, 200 components %7.3f s  (%zu samples)  target < 0.5 s: %s\n",
              irregular.best_s, irregular.samples, irregular.best_s < 0.5 ? "met" : "NOT met");
  std::printf("  DTC regular waves, blade-resolved 5 x 20, 2 deg/step, 30 s %5.3f s  (%zu samples)  target < 2 s: %s\n",
              blade.best_s, blade.samples, blade.best_s < 2.0 ? "met" : "NOT met");
  return 0;
}
