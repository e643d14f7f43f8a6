#include "engine/report/validation_report.h"

#include <chrono>
#include <thread>

#include "engine/common/constants.h"
#include "engine/report/case_runner.h"
#include "engine/common/file_reader.h"
#include "engine/report/dtc_sections.h"
#include "engine/report/openfoam_section.h"
#include "engine/report/teu_sections.h"
#include "engine/report/verification_section.h"
#include "engine/simulation/case_model.h"

namespace seaprop::report {
namespace {

constexpr std::size_t kMaxOpenFoamSummaryBytes = 16 << 20;  // a summary is ~10 kB

using internal::DtcRuns;
using internal::kWaveCases;
using internal::ModelPair;
using internal::RefinementRuns;
using internal::TeuRuns;

// Channels kept from the wave runs: loads for the spectra and harmonics,
// speed for the free-surge runs, and the motions when the engine has them.
const std::vector<std::string> kWaveChannels = {"thrust", "torque", "KT",     "KQ",     "speed",
                                                "n",      "heave",  "heave_m", "pitch", "pitch_rad"};

// The blade-resolved sea state at the default 2° and 20 strips costs ~6.6 s
// on one core (200 wave components advanced along every blade; ~30 s when
// they were evaluated at every strip point); the report runs it at 5° and
// 10 strips (the verification study bounds the effect of the angle
// increment) to stay within its time budget.
const std::vector<std::string> kSeaStateBladeNumerics = {"numerics.angle_increment_deg=5",
                                                         "model.blade_resolved.strips_per_blade=10"};

class Planner {
 public:
  explicit Planner(std::string examples_dir) : dir_(std::move(examples_dir)) {}

  // Adds the AD and blade-resolved runs of a case; returns the AD run's index
  // (the blade run is the next one).
  Result<std::size_t> add_pair(const std::string& label, const std::string& file, std::vector<std::string> overrides,
                               const std::vector<std::string>& keep, bool every_step,
                               const std::vector<std::string>& blade_extra = {}) {
    const std::size_t first = requests_.size();
    for (const char* model : {"ad", "blade"}) {
      auto o = overrides;
      o.insert(o.begin(), std::string("model.kind=") + model);
      if (model == std::string("blade")) o.insert(o.end(), blade_extra.begin(), blade_extra.end());
      RETURN_IF_ERROR(add(label + " " + model, file, o, keep, every_step));
    }
    return first;
  }

  Status add(const std::string& label, const std::string& file, const std::vector<std::string>& overrides,
             const std::vector<std::string>& keep, bool every_step) {
    auto spec = load_example_case(dir_, file, overrides);
    if (!spec.is_ok()) return spec.status();
    // Spectra up to the blade rate need every step, not the example's output rate.
    if (every_step) spec->mutable_numerics()->clear_output_rate_hz();
    requests_.push_back({label, *spec, keep});
    return Status::ok();
  }

  const v1::CaseSpec& spec(std::size_t i) const { return requests_[i].spec; }
  std::vector<CaseRunRequest>& requests() { return requests_; }

 private:
  std::string dir_;
  std::vector<CaseRunRequest> requests_;
};

struct PlannedIndices {
  std::size_t calm = 0, waves[kWaveCases][2] = {}, trial = 0, trial_87 = 0, sea_state = 0;
  std::size_t blade_fine = 0, blade_coarse = 0, ad_fine = 0, ad_coarse = 0;
  double encounter_period_case3_s = 0;
};

constexpr const char* kFreeSurgeDuration = "numerics.duration_s=160";
// The free-surge blade-resolved runs (160 s each) step 4° instead of the
// default 2°, halving the report's three longest runs. The verification
// study in this report bounds the effect: on DTC case 3 (surge fixed) the 2°
// and 4° runs' mean KT and KT first harmonic differ by under 1e-5 of their
// values, and 4° still samples the blade rate (57.5 Hz) at 1 035 Hz. Measured
// on the free runs when this was changed: mean speed, KT and KQ moved by
// under 5e-5 of their values, the blade-rate thrust amplitude by 0.8 %, the
// shaft-rate torque amplitude (6e-5 of the mean) by 4 %; no trend or
// toleranced check reads the free runs' spectra.
const std::vector<std::string> kFreeSurgeBladeNumerics = {"numerics.angle_increment_deg=4"};
constexpr const char* kFreeSurgeAnalysisStart = "numerics.analysis_start_s=125";

std::string wave_file(int c) { return "dtc_waves_case" + std::to_string(c + 1) + ".yaml"; }

Result<PlannedIndices> plan(Planner& p) {
  PlannedIndices at;
  auto check = [](const Result<std::size_t>& r, std::size_t& into) {
    if (r.is_ok()) into = *r;
    return r.status();
  };
  RETURN_IF_ERROR(check(p.add_pair("dtc_calm", "dtc_calm.yaml", {}, {}, false), at.calm));
  for (int c = 0; c < kWaveCases; ++c)
    for (int surge = 0; surge < 2; ++surge) {
      // Free surge runs long enough for the speed to settle (τ ≈ 23 s for the
      // DTC model: 5 τ after the waves, then a 35 s window).
      const std::vector<std::string> o =
          surge ? std::vector<std::string>{"operation.surge=SURGE_FREE", kFreeSurgeDuration, kFreeSurgeAnalysisStart}
                : std::vector<std::string>{"operation.surge=SURGE_FIXED"};
      auto r = p.add_pair("dtc_waves_case" + std::to_string(c + 1) + (surge ? " free" : " fixed"), wave_file(c), o,
                          kWaveChannels, true, surge ? kFreeSurgeBladeNumerics : std::vector<std::string>{});
      RETURN_IF_ERROR(check(r, at.waves[c][surge]));
      // The free-surge blade runs (160 s at 4° per step) are the longest:
      // started first, they do not trail the others at the end.
      if (surge) p.requests()[at.waves[c][surge] + 1].long_running = true;
    }
  RETURN_IF_ERROR(check(p.add_pair("teu_trial", "teu14000_sea_trial.yaml", {}, {}, false), at.trial));
  auto r87 = p.add_pair("teu_trial_87rpm", "teu14000_sea_trial.yaml", {"operation.propeller_speed.fixed_rpm=87"}, {}, false);
  RETURN_IF_ERROR(check(r87, at.trial_87));
  auto rss = p.add_pair("teu_sea_state", "teu14000_sea_state.yaml", {}, {"power"}, false, kSeaStateBladeNumerics);
  RETURN_IF_ERROR(check(rss, at.sea_state));
  p.requests()[at.sea_state + 1].long_running = true;
  // Verification: DTC case 3, surge fixed. The medium runs are the main
  // ones (default 2° per step; AD step Te/100, docs/engine.md §6).
  auto model = build_case_model(p.spec(at.waves[2][0]));
  if (!model.is_ok()) return model.status();
  at.encounter_period_case3_s = kTwoPi / (*model)->encounter_frequency_radps;
  const std::vector<std::string> fixed = {"operation.surge=SURGE_FIXED"};
  auto add_one = [&](const std::string& label, const std::string& setting, const char* kind, std::size_t& into) {
    into = p.requests().size();
    auto o = fixed;
    o.push_back(std::string("model.kind=") + kind);
    o.push_back(setting);
    return p.add(label, wave_file(2), o, kWaveChannels, true);
  };
  const double te = at.encounter_period_case3_s;
  for (Status s : {add_one("verification blade 1deg", "numerics.angle_increment_deg=1", "blade", at.blade_fine),
                   add_one("verification blade 4deg", "numerics.angle_increment_deg=4", "blade", at.blade_coarse),
                   add_one("verification ad Te/200", "numerics.time_step_s=" + std::to_string(te / 200), "ad", at.ad_fine),
                   add_one("verification ad Te/50", "numerics.time_step_s=" + std::to_string(te / 50), "ad", at.ad_coarse)})
    if (!s.is_ok()) return s;
  p.requests()[at.blade_fine].long_running = true;
  return at;
}

ModelPair pair_at(const std::vector<CaseRunResult>& runs, std::size_t ad) { return {&runs[ad], &runs[ad + 1]}; }

void assemble(const Planner& planner, const PlannedIndices& at, const std::vector<CaseRunResult>& runs,
              ValidationReport& report) {
  DtcRuns dtc;
  dtc.calm = pair_at(runs, at.calm);
  for (int c = 0; c < kWaveCases; ++c)
    for (int s = 0; s < 2; ++s) dtc.waves[c][s] = pair_at(runs, at.waves[c][s]);
  const v1::CaseSpec& calm = planner.spec(at.calm);
  dtc.water_density_kgpm3 = calm.fluid().water_density_kgpm3();
  dtc.rps = calm.operation().propeller_speed().fixed_rps();
  dtc.diameter_m = calm.propeller().diameter_m();
  dtc.blades = calm.propeller().blade_count();
  report.sections.push_back(internal::dtc_calm_section(dtc));
  internal::add_dtc_wave_sections(dtc, report);
  report.trends = internal::dtc_trends(dtc);

  TeuRuns teu{pair_at(runs, at.trial), pair_at(runs, at.trial_87), pair_at(runs, at.sea_state),
              "The blade-resolved run uses 5° per step and 10 strips per blade (cost: 200 wave components at every "
              "strip point; the AD run and the wave cases use the defaults)."};
  internal::add_teu_sections(teu, report);

  const double te = at.encounter_period_case3_s;
  RefinementRuns blade{"numerics.angle_increment_deg", "blade-resolved", {1, 2, 4},
                       {&runs[at.blade_fine], &runs[at.waves[2][0] + 1], &runs[at.blade_coarse]}};
  RefinementRuns ad{"numerics.time_step_s", "AD", {te / 200, te / 100, te / 50},
                    {&runs[at.ad_fine], &runs[at.waves[2][0]], &runs[at.ad_coarse]}};
  internal::add_verification_section({blade, ad}, report);
}

}  // namespace

Result<ValidationReport> build_validation_report(const ReportOptions& options) {
  Planner planner(options.examples_dir);
  ASSIGN_OR_RETURN(auto at, plan(planner));
  const auto start = std::chrono::steady_clock::now();
  ASSIGN_OR_RETURN(auto runs, run_cases(planner.requests(), options.threads));
  ValidationReport report;
  report.command = options.command;
  report.commit = options.commit;
  report.runs = static_cast<int>(runs.size());
  report.threads = options.threads > 0 ? options.threads : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  report.run_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  for (const auto& r : runs) {
    report.run_cpu_seconds += r.seconds;
    report.run_thread_cpu_seconds += r.cpu_seconds;
    report.run_times.emplace_back(r.label, r.seconds);
    report.run_cpu_times.push_back(r.cpu_seconds);
  }
  assemble(planner, at, runs, report);
  for (const auto& dir : options.openfoam_runs) {
    ASSIGN_OR_RETURN(std::string text, read_file(dir + "/summary.json", kMaxOpenFoamSummaryBytes));
    ASSIGN_OR_RETURN(ReportSection section, openfoam_below_waves_section(text, dir));
    report.sections.push_back(std::move(section));
  }
  return report;
}

}  // namespace seaprop::report
