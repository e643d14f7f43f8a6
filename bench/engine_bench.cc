// Engine run time for the two reference runs (one core, best of N),
// each with heave and pitch by strip theory (the examples' motions section)
// and, for comparison, held (no strip theory; the hull stays for the wake):
//   - a 60 s DTC regular-wave AD run with 100 Hz output (examples/dtc_waves_case3.yaml),
//   - a 6-minute full-scale irregular run with 200 wave components
//     (examples/teu14000_sea_state.yaml without its calm run-in);
// target: each under 0.5 s; and
//   - a 30 s DTC regular-wave run with the blade-resolved model at 2° per
//     step, 5 blades × 20 strips; target under 2 s.
// The frequency-domain model (strip theory at every component) is built in
// create() and timed with the run. Wall time and this thread's CPU time are
// printed: on a shared machine the CPU time is the steadier figure.
// Run with bench/run (Release build).
#include <chrono>
#include <ctime>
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
  double best_cpu_s = 1e9;
  double best_create_cpu_s = 1e9;  // of which create(): case model, strip theory at every component
  double first_cpu_s = 0;          // the first repeat: a cold heap (large buffers page-fault afresh)
  std::size_t samples = 0;
};

double thread_cpu_s() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

Figure time_case(const std::string& file, const std::vector<std::string>& overrides, int repeats,
                 bool held = false) {
  seaprop::v1::CaseSpec spec;
  std::vector<seaprop::FieldError> errors;
  if (!seaprop::load_case_file(std::string(SEAPROP_SOURCE_DIR) + "/examples/" + file, &spec, &errors).is_ok()) {
    std::fprintf(stderr, "cannot load %s\n", file.c_str());
    std::exit(1);
  }
  for (const auto& o : overrides) (void)seaprop::apply_override(&spec, o);
  if (held) {  // no strip theory; the geometry stays for the hull boundary-layer wake
    spec.mutable_motions()->set_mode(seaprop::v1::MOTIONS_HELD);
    spec.mutable_motions()->set_added_resistance(seaprop::v1::ADDED_RESISTANCE_NONE);
  }
  seaprop::SimulationOptions options;
  options.ship_response_context.case_directory = std::string(SEAPROP_SOURCE_DIR) + "/examples";
  Figure figure;
  for (int r = 0; r < repeats; ++r) {
    const auto start = std::chrono::steady_clock::now();
    const double cpu_start = thread_cpu_s();
    auto sim = seaprop::Simulation::create(spec, options);
    if (!sim.is_ok()) {
      std::fprintf(stderr, "%s: %s\n", file.c_str(), sim.status().message().c_str());
      std::exit(1);
    }
    figure.best_create_cpu_s = std::min(figure.best_create_cpu_s, thread_cpu_s() - cpu_start);
    CountingSink sink;
    while (!(*sim)->finished()) (void)(*sim)->advance(4096, sink);
    auto summary = (*sim)->summary_json();
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    figure.best_s = std::min(figure.best_s, seconds);
    figure.best_cpu_s = std::min(figure.best_cpu_s, thread_cpu_s() - cpu_start);
    if (r == 0) figure.first_cpu_s = thread_cpu_s() - cpu_start;
    figure.samples = sink.samples;
    if (!summary.is_ok()) std::exit(1);
  }
  return figure;
}

}  // namespace

// Verdicts on the cpu time: of the whole run (create + loop, the issue 4 bar
// for the regular-wave run with motions) and of the time loop alone (the
// frequency-domain analysis in create() has its own bar, seakeeping bench).
void print(const char* label, const Figure& f, double target_s) {
  const double loop = f.best_cpu_s - f.best_create_cpu_s;
  std::printf("  %-60s %6.3f s wall %6.3f s cpu (first %6.3f) = create %6.3f + loop %6.3f s (%zu samples); "
              "run < %.1f s: %s, loop: %s\n",
              label, f.best_s, f.best_cpu_s, f.first_cpu_s, f.best_create_cpu_s, loop, f.samples, target_s,
              f.first_cpu_s < target_s ? "met" : "NOT met", loop < target_s ? "met" : "NOT met");
}

int main(int argc, char** argv) {
  const int repeats = argc > 1 ? std::atoi(argv[1]) : 5;
  const std::vector<std::string> regular_run = {"numerics.duration_s=60"};
  const std::vector<std::string> irregular_run = {"numerics.duration_s=360", "numerics.calm_run_in_s=0"};
  const Figure regular = time_case("dtc_waves_case3.yaml", regular_run, repeats);
  const Figure regular_held = time_case("dtc_waves_case3.yaml", regular_run, repeats, true);
  const Figure irregular = time_case("teu14000_sea_state.yaml", irregular_run, repeats);
  const Figure irregular_held = time_case("teu14000_sea_state.yaml", irregular_run, repeats, true);
  const Figure blade = time_case("dtc_waves_case3.yaml",
                                 {"model.kind=blade", "numerics.angle_increment_deg=2", "numerics.duration_s=30",
                                  "model.blade_resolved.strips_per_blade=20"},
                                 repeats);
  std::printf("engine_bench (best of %d, create + run + summary, one thread; targets on the cpu time, the whole-run "
              "verdict on the first repeat)\n",
              repeats);
  print("DTC regular waves, AD, 60 s at 100 Hz, heave+pitch (strip theory)", regular, 0.5);
  print("DTC regular waves, AD, 60 s at 100 Hz, held", regular_held, 0.5);
  print("14 000 TEU irregular, AD, 6 min, 200 comp., heave+pitch", irregular, 0.5);
  print("14 000 TEU irregular, AD, 6 min, 200 comp., held", irregular_held, 0.5);
  print("DTC regular waves, blade-resolved 5 x 20, 2 deg/step, 30 s, motions", blade, 2.0);
  return 0;
}
