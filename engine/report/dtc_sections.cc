#include "engine/report/dtc_sections.h"

#include <cmath>

#include "engine/common/constants.h"

namespace seaprop::report::internal {
namespace {

constexpr double kLambdaOverLpp[kWaveCases] = {0.187, 0.303, 0.451};  // thesis Table 10
constexpr const char* kSurgeName[2] = {"surge fixed (as the thesis's CFD)", "surge free (as the experiment)"};
constexpr const char* kText = "thesis Section 6.3.2 text (Figs. 41-42)";
const double kNaN = kNoValue;

// Values stated in docs/validation/cases.md B2-B4 (read from the thesis's text);
// NaN where the thesis states none for that case.
constexpr double kExperimentMeanKt[kWaveCases] = {0.27, kNoValue, 0.35};
constexpr double kExperimentMeanKq[kWaveCases] = {0.044, kNoValue, 0.055};

// Wave-frequency motions only: the engine's motions are linear about the
// calm-water position, so there is no mean sinkage or trim to compare (the
// calm section says so instead of printing a row of zeros).
void add_motion_rows(const ModelPair& pair, ReportTable& table) {
  const json& s = pair.ad->summary;
  if (auto heave = present_channel(s, {"heave", "heave_m"}))
    table.rows.push_back(make_row("heave first harmonic, m", {}, pair, harmonic_of(*heave)));
  if (auto pitch = present_channel(s, {"pitch", "pitch_rad"})) {
    const double deg = to_degrees(s, *pitch);
    table.rows.push_back(make_row("pitch first harmonic, deg", {}, pair,
                                  [=](const CaseRunResult& r) { return deg * first_harmonic(r.summary, *pitch); }));
  }
}

double blade_rate_radps(const DtcRuns& runs) { return kTwoPi * runs.blades * runs.rps; }

RunValue relative_amplitude(const std::string& channel, double omega) {
  return [=](const CaseRunResult& r) { return amplitude_at(r, channel, omega) / channel_stat(r.summary, channel, "mean"); };
}

ReportTable wave_table(const DtcRuns& runs, int c, Surge surge) {
  const ModelPair& p = runs.waves[c][surge];
  ReportTable t{kSurgeName[surge], {}};
  t.rows.push_back(make_row("mean thrust T, N", {}, p, stat_of("thrust", "mean")));
  t.rows.push_back(make_row("mean torque Q, N·m", {}, p, stat_of("torque", "mean")));
  t.rows.push_back(make_row("mean speed, m/s", {}, p, stat_of("speed", "mean")));
  if (std::isfinite(kExperimentMeanKt[c]))
    t.rows.push_back(make_row("mean KT", Reference::value(kExperimentMeanKt[c], std::string("experiment, ") + kText), p,
                              stat_of("KT", "mean")));
  t.rows.push_back(make_row("mean KT", Reference::range(0.30, 0.32, std::string("thesis CSM, cases 1-3, ") + kText), p,
                            stat_of("KT", "mean")));
  t.rows.push_back(make_row("mean KT", Reference::range(0.29, 0.30, std::string("thesis AD, cases 1-3, ") + kText), p,
                            stat_of("KT", "mean")));
  if (std::isfinite(kExperimentMeanKq[c]))
    t.rows.push_back(make_row("mean KQ", Reference::value(kExperimentMeanKq[c], std::string("experiment, ") + kText), p,
                              stat_of("KQ", "mean")));
  t.rows.push_back(make_row("mean KQ", Reference::range(0.045, 0.048, std::string("thesis CFD, cases 1-3, ") + kText),
                            p, stat_of("KQ", "mean")));
  if (c == 2)
    t.rows.push_back(make_row("KT first harmonic", Reference::value(0.042, std::string("thesis CSM, ") + kText), p,
                              harmonic_of("KT")));
  t.rows.push_back(make_row("KT first harmonic",
                            Reference::range(0.004, 0.042, std::string("all models and cases, ") + kText), p,
                            harmonic_of("KT")));
  if (c == 0)
    t.rows.push_back(make_row("KQ first harmonic", Reference::value(0.0007, std::string("all models, ") + kText), p,
                              harmonic_of("KQ")));
  if (c == 2) {
    t.rows.push_back(make_row("KQ first harmonic", Reference::value(0.0038, std::string("experiment, ") + kText), p,
                              harmonic_of("KQ")));
    t.rows.push_back(make_row("KQ first harmonic", Reference::value(0.0047, std::string("thesis CSM, ") + kText), p,
                              harmonic_of("KQ")));
    t.rows.push_back(make_row("KQ first harmonic", Reference::value(0.0032, std::string("thesis AD, ") + kText), p,
                              harmonic_of("KQ")));
  }
  t.rows.push_back(make_row("thrust amplitude at blade rate z·n / mean thrust", {}, p,
                            relative_amplitude("thrust", blade_rate_radps(runs))));
  t.rows.push_back(make_row("torque amplitude at shaft rate n / mean torque", {}, p,
                            relative_amplitude("torque", kTwoPi * runs.rps)));
  add_motion_rows(p, t);
  return t;
}

std::string case_file(int c, const char* what) { return "dtc_case" + std::to_string(c + 1) + "_" + what + ".svg"; }

void add_case_figures(const DtcRuns& runs, int c, ValidationReport& report) {
  const ModelPair& p = runs.waves[c][kSurgeFixed];
  const double te = number_at(p.ad->summary, {"environment", "encounter_period_s"});
  ReportFigure time{case_file(c, "time"), "DTC case " + std::to_string(c + 1) + ", surge fixed: last 3 encounter periods", {}};
  ReportFigure spectra{case_file(c, "spectra"), "DTC case " + std::to_string(c + 1) + ", surge fixed: Welch PSD", {}};
  const double f_max = 1.2 * runs.blades * runs.rps;
  for (const char* channel : {"thrust", "torque"}) {
    const std::string unit = channel == std::string("thrust") ? "N" : "N·m";
    FigurePanel tp{channel, "t [s]", unit, {}, false};
    FigurePanel sp{std::string(channel) + " (blade rate " + format_number(runs.blades * runs.rps, 3) + " Hz, shaft rate " +
                       format_number(runs.rps, 3) + " Hz)",
                   "f [Hz]", "log10 S [" + unit + "²/Hz]", {}, false};
    for (ModelKind m : {ModelKind::kActuatorDisk, ModelKind::kBladeResolved}) {
      tp.lines.push_back(tail_line(p.get(m), channel, 3 * te, model_label(m)));
      sp.lines.push_back(log_psd_line(p.get(m), channel, 4.0, f_max, model_label(m)));
    }
    time.panels.push_back(std::move(tp));
    spectra.panels.push_back(std::move(sp));
  }
  report.figures.push_back(std::move(time));
  report.figures.push_back(std::move(spectra));
}

// One line per model and surge mode of a summary value against λ/Lpp.
std::vector<FigureLine> engine_lines(const DtcRuns& runs, const RunValue& value) {
  std::vector<FigureLine> lines;
  for (Surge s : {kSurgeFixed, kSurgeFree})
    for (ModelKind m : {ModelKind::kActuatorDisk, ModelKind::kBladeResolved}) {
      FigureLine line{std::string("engine ") + model_label(m) + (s == kSurgeFixed ? ", surge fixed" : ", surge free"), {}, {}};
      for (int c = 0; c < kWaveCases; ++c) {
        line.x.push_back(kLambdaOverLpp[c]);
        line.y.push_back(value(runs.waves[c][s].get(m)));
      }
      lines.push_back(std::move(line));
    }
  return lines;
}

FigurePanel wavelength_panel(const DtcRuns& runs, std::string title, const RunValue& value,
                             std::vector<FigureLine> thesis) {
  FigurePanel panel{std::move(title), "λ/Lpp", "-", std::move(thesis), true};
  for (auto& line : engine_lines(runs, value)) panel.lines.push_back(std::move(line));
  return panel;
}

void add_wavelength_figures(const DtcRuns& runs, ValidationReport& report) {
  const std::vector<double> x = {0.187, 0.303, 0.451};
  ReportFigure harmonics{"dtc_first_harmonics_vs_wavelength.svg",
                         "First harmonics of KT and KQ at the encounter frequency (thesis Figure 41 layout)", {}};
  harmonics.panels.push_back(wavelength_panel(runs, "KT first harmonic", harmonic_of("KT"),
                                              {{"thesis CSM (stated at 0.451)", x, {kNaN, kNaN, 0.042}}}));
  harmonics.panels.push_back(wavelength_panel(runs, "KQ first harmonic", harmonic_of("KQ"),
                                              {{"experiment (stated)", x, {0.0007, kNaN, 0.0038}},
                                               {"thesis CSM (stated)", x, {0.0007, kNaN, 0.0047}},
                                               {"thesis AD (stated)", x, {0.0007, kNaN, 0.0032}}}));
  ReportFigure means{"dtc_means_vs_wavelength.svg", "Mean KT and KQ (thesis Figure 42 layout)", {}};
  means.panels.push_back(wavelength_panel(runs, "mean KT", stat_of("KT", "mean"),
                                          {{"experiment (stated)", x, {0.27, kNaN, 0.35}},
                                           {"thesis CSM (range 0.30-0.32, centre)", x, {0.31, 0.31, 0.31}},
                                           {"thesis AD (range 0.29-0.30, centre)", x, {0.295, 0.295, 0.295}}}));
  means.panels.push_back(wavelength_panel(runs, "mean KQ", stat_of("KQ", "mean"),
                                          {{"experiment (stated)", x, {0.044, kNaN, 0.055}},
                                           {"thesis CFD (range 0.045-0.048, centre)", x, {0.0465, 0.0465, 0.0465}}}));
  report.sections.push_back({"dtc-wavelength", "DTC: first harmonics and means against λ/Lpp (thesis Figures 41-42)",
                             "Thesis values are those docs/validation/cases.md states (read from the thesis's text); ranges are "
                             "drawn at their centre. Engine values from the runs above.",
                             {}, {}, {harmonics.file, means.file}, ""});
  report.figures.push_back(std::move(harmonics));
  report.figures.push_back(std::move(means));
}

}  // namespace

ReportSection dtc_calm_section(const DtcRuns& runs) {
  ReportSection s{"dtc-calm", "DTC calm water, self-propulsion at Fn 0.139, n = 11.5 rev/s (thesis Table 11)",
                  "Inputs: examples/dtc_calm.yaml (its header states every rule). Surge and propeller rate fixed, as in "
                  "the thesis's CFD.",
                  {}, {}, {}, ""};
  ReportTable t{"", {}};
  const ModelPair& p = runs.calm;
  const double rho_n2 = runs.water_density_kgpm3 * runs.rps * runs.rps;
  ReportRow thrust = make_row("thrust T, N", Reference::value(14.126, "experiment, thesis Table 11"), p, stat_of("thrust", "mean"));
  ReportRow torque = make_row("torque Q, N·m", Reference::value(0.323, "experiment, thesis Table 11"), p, stat_of("torque", "mean"));
  for (ReportRow* r : {&thrust, &torque}) {
    r->tolerance = 0.06;
    r->tolerance_source = "docs/validation/cases.md B1 / issue 5: the thesis's CFD is within 6 %";
    t.rows.push_back(*r);
  }
  t.rows.push_back(make_row("thrust T, N", Reference::value(14.321, "thesis CSM fine, Table 11"), p, stat_of("thrust", "mean")));
  t.rows.push_back(make_row("thrust T, N", Reference::value(14.116, "thesis AD fine, Table 11"), p, stat_of("thrust", "mean")));
  t.rows.push_back(make_row("torque Q, N·m", Reference::value(0.311, "thesis CSM fine, Table 11"), p, stat_of("torque", "mean")));
  t.rows.push_back(make_row("torque Q, N·m", Reference::value(0.3073, "thesis AD fine, Table 11"), p, stat_of("torque", "mean")));
  t.rows.push_back(make_row("KT", Reference::value(14.126 / (rho_n2 * std::pow(runs.diameter_m, 4)),
                                                   "Table 11 thrust / (ρ n² D⁴)"), p, stat_of("KT", "mean")));
  t.rows.push_back(make_row("KQ", Reference::value(0.323 / (rho_n2 * std::pow(runs.diameter_m, 5)),
                                                   "Table 11 torque / (ρ n² D⁵)"), p, stat_of("KQ", "mean")));
  auto factor = [](const char* key) {
    return [=](const CaseRunResult& r) { return number_at(r.summary, {"propulsive_factors", key}); };
  };
  t.rows.push_back(make_row("resistance with propeller, N", Reference::value(14.697, "thesis CSM fine, Table 11"), p,
                            factor("resistance_with_propeller_N")));
  t.rows.push_back(make_row("resistance with propeller, N", Reference::value(14.043, "thesis AD fine, Table 11"), p,
                            factor("resistance_with_propeller_N")));
  t.rows.push_back(make_row("ηR (thrust identity)", {}, p, factor("etaR")));
  s.tables.push_back(std::move(t));
  s.notes.push_back(
      "Sinkage −0.0029 m and trim −0.019° (+ bow up) measured (Table 11) are not compared: the engine has no "
      "steady squat model; its heave and pitch are linear wave responses about the calm-water position.");
  s.notes.push_back(
      "KQ from Table 11's torque is 0.0455; docs/validation/cases.md notes the thesis's quoted calm KQ of 0.032 does not match "
      "its own Table 11.");
  s.notes.push_back(
      "The resistance table of the DTC benchmark starts at Fn 0.174 and is extrapolated to Fn 0.139 on the ITTC-57 "
      "line with Prohaska's form factor fitted to its low-speed points (docs/engine.md §4); T and Q do not depend on "
      "it (fixed n and speed).");
  return s;
}

void add_dtc_wave_sections(const DtcRuns& runs, ValidationReport& report) {
  for (int c = 0; c < kWaveCases; ++c) {
    const json& env = runs.waves[c][kSurgeFixed].ad->summary["environment"];
    ReportSection s{"dtc-waves-case" + std::to_string(c + 1),
                    "DTC regular head waves, case " + std::to_string(c + 1) + ": λ/Lpp " +
                        format_number(number_at(env, {"wavelength_over_lpp"}), 3) + ", H " +
                        format_number(number_at(env, {"height_m"}), 3) + " m (thesis Table 10)",
                    "Inputs: examples/dtc_waves_case" + std::to_string(c + 1) +
                        ".yaml; free surge by --set operation.surge=SURGE_FREE (balanced in calm water by a towing "
                        "force, 160 s, analysed from 125 s: 5 time constants after the waves; the blade-resolved model "
                        "there steps 4°, the verification study's coarse step, instead of 2°). Encounter period " +
                        format_number(number_at(env, {"encounter_period_s"}), 4) + " s.",
                    {wave_table(runs, c, kSurgeFixed), wave_table(runs, c, kSurgeFree)},
                    {},
                    {case_file(c, "time"), case_file(c, "spectra")},
                    ""};
    const ModelPair& free = runs.waves[c][kSurgeFree];
    const double v0 = channel_stat(runs.waves[c][kSurgeFixed].ad->summary, "speed", "mean");
    auto change = [&](const CaseRunResult& r) { return format_number(100 * (channel_stat(r.summary, "speed", "mean") / v0 - 1), 3); };
    const json& surge = free.ad->summary["surge"];
    s.notes.push_back("Free surge, balanced at the case speed by the towing force F_B = " +
                      format_number(number_at(surge, {"balance_force_N"}), 4) +
                      " N (AD; the model's thrust at 11.5 rev/s exceeds its resistance), settles where T(1 − t) + F_B = "
                      "R + R_aw: mean speed " + change(*free.ad) + " % (AD), " + change(*free.blade) +
                      " % (blade-resolved) from the case speed " + format_number(v0, 4) + " m/s; mean R_aw " +
                      format_number(number_at(surge, {"added_resistance_mean_N"}), 4) + " N, time constant " +
                      format_number(number_at(surge, {"time_constant_s"}), 3) + " s, linear estimate of the loss " +
                      format_number(number_at(surge, {"steady_speed_loss_estimate_percent"}), 3) + " %.");
    if (c == 2)
      s.notes.push_back("The thesis's CFD held speed constant and gives that as the reason for its under-prediction at "
                        "λ/Lpp 0.45 against the free-running experiment; the free-surge rows test that explanation.");
    report.sections.push_back(std::move(s));
    add_case_figures(runs, c, report);
  }
  add_wavelength_figures(runs, report);
}

}  // namespace seaprop::report::internal
