// `seaprop hydrostatics CASE [--set field=value ...] [--equilibrium] [--json]`:
// the hydrostatics of a case's hull at its draughts (docs/engine.md §3) and the
// check of the displacement and LCB against the case's mass and LCG, with the
// geometry, mass and CG rules of the frequency-domain build
// (seakeeping/frequency_domain_analysis.h). --equilibrium adds the draughts
// at which the hull floats at rest (free sinkage and trim) and the
// hydrostatics there. Lengths from the AP (x) and the keel (z); trim + bow
// down as everywhere in the engine.
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <nlohmann/json.hpp>

#include "cli/case_input.h"
#include "cli/command_help.h"
#include "cli/command_registry.h"
#include "engine/seakeeping/frequency_domain_analysis.h"

namespace seaprop::cli {
namespace {

struct HydrostaticsOptions {
  std::string case_path;
  std::vector<std::string> overrides;
  bool equilibrium = false;
  bool json = false;
};

nlohmann::ordered_json hydrostatics_json(const Hydrostatics& h, const Draughts& d) {
  return {{"draught_aft_m", d.aft_m},
          {"draught_fore_m", d.fore_m},
          {"volume_m3", h.volume_m3},
          {"displacement_kg", h.displacement_kg},
          {"lcb_m", h.centre_of_buoyancy_m.x()},
          {"tcb_m", h.centre_of_buoyancy_m.y()},
          {"vcb_m", h.centre_of_buoyancy_m.z()},
          {"waterplane_area_m2", h.waterplane_area_m2},
          {"lcf_m", h.lcf_m},
          {"bm_transverse_m", h.bm_transverse_m},
          {"bm_longitudinal_m", h.bm_longitudinal_m},
          {"gm_transverse_m", h.gm_transverse_m},
          {"gm_longitudinal_m", h.gm_longitudinal_m},
          {"wetted_surface_m2", h.wetted_surface_m2},
          {"waterline_beam_m", h.waterline_beam_m},
          {"c33_npm", h.c33_npm},
          {"c35_n", h.c35_n},
          {"c55_nm", h.c55_nm}};
}

nlohmann::ordered_json check_json(const EquilibriumCheck& c) {
  return {{"displacement_kg", c.displacement_kg},   {"mass_kg", c.mass_kg},
          {"imbalance_kg", c.imbalance_kg},         {"imbalance_fraction", c.imbalance_fraction},
          {"lcb_m", c.lcb_m},                       {"lcg_m", c.lcg_m},
          {"lever_m", c.lever_m},                   {"trimming_moment_nm", c.trimming_moment_nm}};
}

nlohmann::ordered_json to_json(const std::string& name, const CaseHydrostatics& r) {
  nlohmann::ordered_json doc;
  doc["case"] = name;
  doc["lpp_m"] = r.lpp_m;
  doc["density_kgpm3"] = r.density_kgpm3;
  doc["gravity_mps2"] = r.gravity_mps2;
  doc["mass_kg"] = r.mass_kg;
  doc["centre_of_gravity_m"] = {r.centre_of_gravity_m.x(), r.centre_of_gravity_m.y(), r.centre_of_gravity_m.z()};
  doc["conventions"] =
      "keel frame: x from the AP, z from the keel; imbalance = displacement - mass (+: the hull would rise); "
      "lever = LCB - LCG horizontally; trimming moment and trim + bow down; C35, C55 about the CG";
  doc["at_case_draughts"] = hydrostatics_json(r.hydrostatics, r.draughts);
  doc["at_case_draughts"]["check"] = check_json(r.check);
  if (r.equilibrium) {
    const CaseEquilibrium& e = *r.equilibrium;
    doc["equilibrium"] = hydrostatics_json(e.hydrostatics, e.draughts);
    doc["equilibrium"]["sinkage_m"] = e.sinkage_m;
    doc["equilibrium"]["trim_change_m"] = e.trim_change_m;
    doc["equilibrium"]["trim_change_rad"] = e.trim_change_rad;
    doc["equilibrium"]["check"] = check_json(e.check);
  }
  doc["notes"] = r.notes;
  return doc;
}

// printf pads by bytes; the labels hold UTF-8 symbols (∇, ρ, ²), so pad by
// code points.
std::string padded(const std::string& text, std::size_t width) {
  std::size_t points = 0;
  for (unsigned char c : text) points += (c & 0xC0) != 0x80;
  return text + std::string(points < width ? width - points : 0, ' ');
}

void print_table(const std::string& name, const CaseHydrostatics& r) {
  const CaseEquilibrium* e = r.equilibrium ? &*r.equilibrium : nullptr;
  std::printf("hydrostatics of %s (ρ %.6g kg/m³, g %.6g m/s², Lpp %.6g m)\n", name.c_str(), r.density_kgpm3,
              r.gravity_mps2, r.lpp_m);
  std::printf("%s%16s%s\n", padded("", 34).c_str(), "case draughts", e ? "     equilibrium" : "");
  const auto row = [&](const char* label, const char* unit, double at_case, double at_equilibrium) {
    std::printf("%s%s%16.6g", padded(label, 26).c_str(), padded(unit, 8).c_str(), at_case + 0.0);  // no "-0"
    if (e) std::printf("%16.6g", at_equilibrium + 0.0);
    std::printf("\n");
  };
  const Hydrostatics& h = r.hydrostatics;
  const Hydrostatics& q = e ? e->hydrostatics : h;
  const Draughts& d = e ? e->draughts : r.draughts;
  row("draught aft TA", "m", r.draughts.aft_m, d.aft_m);
  row("draught fore TF", "m", r.draughts.fore_m, d.fore_m);
  row("volume ∇", "m³", h.volume_m3, q.volume_m3);
  row("displacement ρ∇", "kg", h.displacement_kg, q.displacement_kg);
  row("LCB (from AP)", "m", h.centre_of_buoyancy_m.x(), q.centre_of_buoyancy_m.x());
  row("VCB = KB", "m", h.centre_of_buoyancy_m.z(), q.centre_of_buoyancy_m.z());
  row("waterplane area Awp", "m²", h.waterplane_area_m2, q.waterplane_area_m2);
  row("LCF (from AP)", "m", h.lcf_m, q.lcf_m);
  row("BM_L", "m", h.bm_longitudinal_m, q.bm_longitudinal_m);
  row("GM_L", "m", h.gm_longitudinal_m, q.gm_longitudinal_m);
  row("BM_T", "m", h.bm_transverse_m, q.bm_transverse_m);
  row("GM_T", "m", h.gm_transverse_m, q.gm_transverse_m);
  row("wetted surface S", "m²", h.wetted_surface_m2, q.wetted_surface_m2);
  row("C33 = ρg Awp", "N/m", h.c33_npm, q.c33_npm);
  row("C35 (about the CG)", "N", h.c35_n, q.c35_n);
  row("C55 (about the CG)", "N·m", h.c55_nm, q.c55_nm);
  std::printf("check against mass %.6g kg, LCG %.6g m, VCG %.6g m:\n", r.mass_kg, r.centre_of_gravity_m.x(),
              r.centre_of_gravity_m.z());
  const EquilibriumCheck& c = r.check;
  const EquilibriumCheck& ce = e ? e->check : c;
  row("imbalance ρ∇ − m", "kg", c.imbalance_kg, ce.imbalance_kg);
  row("imbalance / m", "%", 100 * c.imbalance_fraction, 100 * ce.imbalance_fraction);
  row("lever LCB − LCG", "m", c.lever_m, ce.lever_m);
  row("trim moment (+ bow down)", "N·m", c.trimming_moment_nm, ce.trimming_moment_nm);
  if (e) {
    std::printf("floating at rest: sinkage %+.5g m (mean draught, + deeper), trim change %+.5g m (TF − TA, + bow "
                "down) = %+.5g rad\n",
                e->sinkage_m, e->trim_change_m, e->trim_change_rad);
  }
  for (const std::string& n : r.notes) std::printf("note: %s\n", n.c_str());
}

int hydrostatics(const HydrostaticsOptions& options) {
  v1::CaseSpec spec;
  if (!load_case_with_overrides("hydrostatics", options.case_path, options.overrides, &spec)) return kExitInvalidCase;
  ShipResponseContext context;
  context.case_directory = std::filesystem::path(options.case_path).parent_path();
  Result<CaseHydrostatics> result = case_hydrostatics(spec, context, options.equilibrium);
  if (!result.is_ok()) {
    std::cerr << "seaprop hydrostatics: " << options.case_path << ": " << result.status().message() << "\n";
    if (!spec.motions().geometry().has_stl() && !spec.motions().geometry().has_offsets())
      std::cerr << "  (no motions.geometry: the hull is the parametric one from hull.lpp_m, beam_m, draughts, "
                   "block_coefficient, midship_coefficient, waterplane_coefficient, lcb_percent_lpp)\n";
    return result.status().code() == StatusCode::kInvalidArgument ? kExitInvalidCase : kExitFailure;
  }
  if (options.json)
    std::cout << to_json(spec.name(), *result).dump(2) << "\n";
  else
    print_table(spec.name(), *result);
  return kExitOk;
}

const bool registered = CommandRegistry::add("hydrostatics", [](CLI::App& app) {
  auto options = std::make_shared<HydrostaticsOptions>();
  auto* cmd = app.add_subcommand(
      "hydrostatics", "Hydrostatics of a case's hull at its draughts, checked against its mass and LCG");
  cmd->add_option("case", options->case_path, "Case file (YAML or JSON)")->required();
  cmd->add_option("--set", options->overrides, "Override a case field: field.path=value (repeatable)");
  cmd->add_flag("--equilibrium", options->equilibrium,
                "Also solve for the draughts at which the hull floats its mass at rest (free sinkage and trim)");
  cmd->add_flag("--json", options->json, "Print the results as JSON instead of a table");
  set_examples(*cmd, {"seaprop hydrostatics examples/dtc_waves_case1.yaml --equilibrium",
                      "seaprop hydrostatics examples/dtc_calm.yaml --json"});
  cmd->callback([options] { set_exit_code(hydrostatics(*options)); });
});

}  // namespace
}  // namespace seaprop::cli
