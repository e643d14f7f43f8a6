// `seaprop rao CASE [--omega a:b:n] [--out DIR]`: the frequency-domain
// seakeeping of a case (strip theory and added resistance, docs/engine.md §3.2,
// §3.3) written as DIR/rao.csv and DIR/rao.json, for comparison with other
// seakeeping codes. Motions are computed even when the case holds them
// (the note says so). Phases are those of ship_response.h: e^{+iωe t},
// relative to the wave elevation at the CG; pitch + bow down.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "cli/case_input.h"
#include "cli/command_help.h"
#include "cli/command_registry.h"
#include "engine/common/constants.h"
#include "engine/seakeeping/frequency_domain_analysis.h"
#include "engine/waves/dispersion.h"

namespace seaprop::cli {
namespace {

struct RaoOptions {
  std::string case_path;
  std::string omega;  // "a:b:n", rad/s
  std::vector<std::string> overrides;
  std::string out_dir = "out";
};

// ω grid: --omega a:b:n, else λ/Lpp from 3 down to 0.15 in 100 points
// (equally spaced in ω).
Result<std::vector<double>> omega_grid(const RaoOptions& o, const FrequencyDomainAnalysis& a) {
  double lo = 0, hi = 0;
  int n = 100;
  if (o.omega.empty()) {
    const double g = a.gravity_mps2();
    lo = omega_for_wavenumber_radps(kTwoPi / (3.0 * a.lpp_m()), g, a.water_depth_m());
    hi = omega_for_wavenumber_radps(kTwoPi / (0.15 * a.lpp_m()), g, a.water_depth_m());
  } else {
    char c1 = 0, c2 = 0;
    std::istringstream in(o.omega);
    if (!(in >> lo >> c1 >> hi >> c2 >> n) || c1 != ':' || c2 != ':' || !(lo > 0) || !(hi > lo) || n < 2 ||
        n > 100000) {
      return Status::invalid_argument("--omega " + o.omega + ": expected a:b:n with 0 < a < b and 2 <= n <= 100000");
    }
  }
  std::vector<double> w(n);
  for (int i = 0; i < n; ++i) w[i] = lo + (hi - lo) * i / (n - 1);
  return w;
}

double deg(std::complex<double> z) { return std::arg(z) * 180.0 / kPi; }

nlohmann::ordered_json row_json(const FrequencyDomainRow& r, double lpp_m) {
  const StripTheoryResponse& s = r.strip;
  const double k = s.wavenumber_radpm;
  return {{"omega_radps", s.wave_frequency_radps},
          {"omega_e_radps", s.encounter_frequency_radps},
          {"wavenumber_radpm", k},
          {"lambda_over_lpp", r.wavelength_m / lpp_m},
          {"heave_amplitude_m_per_m", std::abs(s.heave_per_amplitude)},
          {"heave_phase_deg", deg(s.heave_per_amplitude)},
          {"pitch_amplitude_rad_per_m", std::abs(s.pitch_per_amplitude)},
          {"pitch_phase_deg", deg(s.pitch_per_amplitude)},
          {"heave_rao_eq66", std::abs(s.heave_per_amplitude)},
          {"pitch_rao_eq67", std::abs(s.pitch_per_amplitude) / k},
          {"A33_kg", s.added_mass(0, 0)},
          {"A35_kgm", s.added_mass(0, 1)},
          {"A53_kgm", s.added_mass(1, 0)},
          {"A55_kgm2", s.added_mass(1, 1)},
          {"B33_kgps", s.damping(0, 0)},
          {"B35_kgmps", s.damping(0, 1)},
          {"B53_kgmps", s.damping(1, 0)},
          {"B55_kgm2ps", s.damping(1, 1)},
          {"F3_amplitude_n_per_m", std::abs(s.heave_force_per_amplitude)},
          {"F3_phase_deg", deg(s.heave_force_per_amplitude)},
          {"F5_amplitude_n", std::abs(s.pitch_moment_per_amplitude)},
          {"F5_phase_deg", deg(s.pitch_moment_per_amplitude)},
          {"raw_n_per_m2", r.added_resistance_n_per_m2},
          {"raw_liu_papanikolaou_n_per_m2", r.liu_papanikolaou.total_n_per_m2()},
          {"raw_gerritsma_beukelman_n_per_m2", r.gerritsma_beukelman_n_per_m2},
          {"raw_faltinsen_short_wave_n_per_m2", r.faltinsen_short_wave_n_per_m2},
          {"irregular_sections", s.irregular_sections}};
}

Status write_outputs(const std::string& dir, const nlohmann::ordered_json& doc) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  std::ofstream json(dir + "/rao.json");
  json << doc.dump(2) << "\n";
  std::ofstream csv(dir + "/rao.csv");
  const nlohmann::ordered_json& rows = doc["frequencies"];
  if (rows.empty()) return Status::ok();
  bool first = true;
  for (const auto& [key, value] : rows[0].items()) csv << (first ? "" : ",") << key, first = false;
  csv << "\n";
  for (const auto& row : rows) {
    first = true;
    for (const auto& [key, value] : row.items()) csv << (first ? "" : ",") << value.dump(), first = false;
    csv << "\n";
  }
  if (!json || !csv) return Status::internal("cannot write " + dir + "/rao.json or rao.csv");
  return Status::ok();
}

int rao(const RaoOptions& options) {
  v1::CaseSpec spec;
  if (!load_case_with_overrides("rao", options.case_path, options.overrides, &spec)) return kExitInvalidCase;
  std::vector<std::string> extra_notes;
  if (spec.motions().mode() != v1::MOTIONS_STRIP_THEORY) {
    spec.mutable_motions()->set_mode(v1::MOTIONS_STRIP_THEORY);
    extra_notes.push_back("motions.mode set to MOTIONS_STRIP_THEORY for the RAOs (the case holds them)");
  }
  ShipResponseContext context;
  context.case_directory = std::filesystem::path(options.case_path).parent_path();
  Result<std::unique_ptr<FrequencyDomainAnalysis>> analysis = FrequencyDomainAnalysis::build(spec, context);
  if (!analysis.is_ok()) {
    std::cerr << "seaprop rao: " << analysis.status().message() << "\n";
    return analysis.status().code() == StatusCode::kInvalidArgument ? kExitInvalidCase : kExitFailure;
  }
  const FrequencyDomainAnalysis& a = **analysis;
  Result<std::vector<double>> grid = omega_grid(options, a);
  if (!grid.is_ok()) {
    std::cerr << "seaprop rao: " << grid.status().message() << "\n";
    return kExitUsage;
  }
  nlohmann::ordered_json doc;
  doc["case"] = spec.name();
  doc["speed_mps"] = a.speed_mps();
  doc["centre_of_gravity_m"] = {a.centre_of_gravity_m().x(), a.centre_of_gravity_m().y(), a.centre_of_gravity_m().z()};
  doc["conventions"] =
      "e^{+i omega_e t}; phases relative to the wave elevation at the CG; heave + up, pitch + bow down; "
      "heave_rao_eq66 = |eta3|/zeta_a, pitch_rao_eq67 = |eta5|/(k zeta_a)";
  Result<NaturalPeriods> tn = a.natural_periods();
  if (tn.is_ok()) doc["natural_periods_s"] = {{"heave", tn->heave_s}, {"pitch", tn->pitch_s}};
  std::vector<std::string> notes = a.notes();
  notes.insert(notes.end(), extra_notes.begin(), extra_notes.end());
  doc["notes"] = notes;
  doc["frequencies"] = nlohmann::ordered_json::array();
  std::printf("%8s %8s %8s %8s %8s %8s %8s %10s\n", "ω rad/s", "ωe", "λ/Lpp", "η3/ζ", "η5/kζ", "ph3 °", "ph5 °",
              "Raw/ζ² N/m²");
  for (std::size_t i = 0; i < grid->size(); ++i) {
    Result<FrequencyDomainRow> row = a.at((*grid)[i]);
    if (!row.is_ok()) {
      std::cerr << "seaprop rao: ω = " << (*grid)[i] << ": " << row.status().message() << "\n";
      return kExitFailure;
    }
    doc["frequencies"].push_back(row_json(*row, a.lpp_m()));
    const StripTheoryResponse& s = row->strip;
    if (i % 10 == 0 || i + 1 == grid->size()) {
      std::printf("%8.4f %8.4f %8.3f %8.4f %8.4f %8.1f %8.1f %10.4g\n", s.wave_frequency_radps,
                  s.encounter_frequency_radps, row->wavelength_m / a.lpp_m(), std::abs(s.heave_per_amplitude),
                  std::abs(s.pitch_per_amplitude) / s.wavenumber_radpm, deg(s.heave_per_amplitude),
                  deg(s.pitch_per_amplitude), row->added_resistance_n_per_m2);
    }
  }
  if (tn.is_ok()) std::printf("natural periods: heave %.3f s, pitch %.3f s\n", tn->heave_s, tn->pitch_s);
  for (const std::string& n : notes) std::printf("note: %s\n", n.c_str());
  if (Status s = write_outputs(options.out_dir, doc); !s.is_ok()) {
    std::cerr << "seaprop rao: " << s.message() << "\n";
    return kExitFailure;
  }
  std::cerr << "wrote " << options.out_dir << "/rao.csv and " << options.out_dir << "/rao.json\n";
  return kExitOk;
}

const bool registered = CommandRegistry::add("rao", [](CLI::App& app) {
  auto options = std::make_shared<RaoOptions>();
  auto* cmd = app.add_subcommand("rao", "Frequency-domain seakeeping of a case: RAOs, coefficients, added resistance");
  cmd->add_option("case", options->case_path, "Case file (YAML or JSON)")->required();
  cmd->add_option("--omega", options->omega, "Wave frequencies a:b:n in rad/s (default λ/Lpp 3 to 0.15, 100 points)");
  cmd->add_option("--set", options->overrides, "Override a case field: field.path=value (repeatable)");
  cmd->add_option("--out", options->out_dir, "Output directory for rao.csv and rao.json")->capture_default_str();
  set_examples(*cmd, {"seaprop rao examples/dtc_waves_case3.yaml --out out/rao",
                      "seaprop rao examples/teu14000_sea_state.yaml --omega 0.2:1.6:50"});
  cmd->callback([options] { set_exit_code(rao(*options)); });
});

}  // namespace
}  // namespace seaprop::cli
