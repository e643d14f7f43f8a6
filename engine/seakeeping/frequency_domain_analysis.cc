#include "engine/seakeeping/frequency_domain_analysis.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "engine/common/fluid.h"
#include "engine/common/format_number.h"
#include "engine/hull/hull_mesh.h"
#include "engine/hull/parametric_hull.h"
#include "engine/seakeeping/case_hull_surface.h"
#include "engine/hull/sections.h"
#include "seaprop/v1/case.pb.h"

namespace seaprop {
namespace {

Status with_field(const std::string& field, const Status& s) { return with_context(s, field); }

}  // namespace

// The steps of FrequencyDomainAnalysis::build(), in order; case_hydrostatics()
// shares fluid_and_speed(), geometry(), hydrostatics_mass_and_cg() and
// mass_kg().
struct FrequencyDomainBuilder {
  const v1::CaseSpec& spec;
  const ShipResponseContext& context;
  FrequencyDomainAnalysis& out;
  TriangleMesh keel_mesh;  // empty for the parametric hull until meshed
  std::optional<ParametricHull> parametric;
  WaterlinePlacement placement;
  HydrostaticsInput hydrostatics_input;  // at the case's draughts, about the CG

  static Result<CaseHydrostatics> case_at_rest(const v1::CaseSpec& spec, const ShipResponseContext& context,
                                               bool solve_equilibrium);

  void fluid_and_speed() {
    const v1::Fluid& f = spec.fluid();
    out.density_kgpm3_ = f.has_water_density_kgpm3() ? f.water_density_kgpm3() : FluidProperties{}.water_density_kgpm3;
    out.gravity_mps2_ = f.has_gravity_mps2() ? f.gravity_mps2() : kStandardGravity_mps2;
    if (f.has_water_depth_m()) out.water_depth_m_ = f.water_depth_m();
    const v1::Operation& op = spec.operation();
    out.lpp_m_ = spec.hull().lpp_m();
    if (op.has_speed_kn())
      out.speed_mps_ = op.speed_kn() * kKnot_mps;
    else if (op.has_froude_number())
      out.speed_mps_ = op.froude_number() * std::sqrt(out.gravity_mps2_ * out.lpp_m_);
    else
      out.speed_mps_ = op.speed_mps();
  }

  Status surface_geometry() {
    if (context.hull_surface) {
      keel_mesh = context.hull_surface->keel_mesh;
      out.notes_.push_back(context.hull_surface->note);
      return Status::ok();
    }
    ASSIGN_OR_RETURN(CaseHullSurface surface, load_case_hull_surface(spec, context));
    keel_mesh = std::move(surface.keel_mesh);
    out.notes_.push_back(std::move(surface.note));
    return Status::ok();
  }

  Status parametric_geometry() {
    const v1::Hull& h = spec.hull();
    MainParticulars mp;
    mp.lpp_m = h.lpp_m();
    mp.beam_m = h.beam_m();
    mp.draught_m = 0.5 * (h.draught_aft_m() + h.draught_fore_m());
    mp.block_coefficient = h.block_coefficient();
    mp.midship_coefficient = h.has_midship_coefficient() ? h.midship_coefficient() : 0.98;
    mp.waterplane_coefficient = h.has_waterplane_coefficient()
                                    ? h.waterplane_coefficient()
                                    : 0.18 + 0.86 * mp.block_coefficient / mp.midship_coefficient;
    mp.lcb_m = 0.5 * h.lpp_m() + 0.01 * h.lcb_percent_lpp() * h.lpp_m();
    ParametricHullOptions po;
    po.stations = spec.motions().has_station_count() ? spec.motions().station_count() : 40;
    Result<ParametricHull> ph = parametric_hull(mp, po);
    if (!ph.is_ok()) return with_field("hull", ph.status());
    parametric = std::move(*ph);
    keel_mesh = parametric->mesh();
    out.notes_.push_back("geometry: parametric hull from particulars (SAC + Lewis sections; CM " +
                         format_number("%.3f", mp.midship_coefficient) + ", CWP " + format_number("%.3f", mp.waterplane_coefficient) +
                         ", LCB " + format_number("%.4f", mp.lcb_m) + " m), even keel at the mean draught");
    return Status::ok();
  }

  Status geometry() {
    const v1::HullGeometry& g = spec.motions().geometry();
    return g.has_stl() || g.has_offsets() ? surface_geometry() : parametric_geometry();
  }

  Status hydrostatics_mass_and_cg() {
    const v1::Hull& h = spec.hull();
    const double t_mean = 0.5 * (h.draught_aft_m() + h.draught_fore_m());
    placement.lpp_m = h.lpp_m();
    placement.draughts = parametric ? Draughts{t_mean, t_mean} : Draughts{h.draught_aft_m(), h.draught_fore_m()};
    out.mean_draught_m_ = t_mean;
    HydrostaticsInput in;
    in.placement = placement;
    in.density_kgpm3 = out.density_kgpm3_;
    in.gravity_mps2 = out.gravity_mps2_;
    Result<Hydrostatics> first = compute_hydrostatics(keel_mesh, in);
    if (!first.is_ok()) return with_field("motions.geometry", first.status());
    const double lcg = h.has_lcg_m() ? h.lcg_m() : first->centre_of_buoyancy_m.x();
    const double vcg = h.has_vcg_m() ? h.vcg_m() : t_mean;
    if (!h.has_lcg_m()) out.notes_.push_back("hull.lcg_m estimated at the computed LCB, " + format_number("%.4f m", lcg));
    if (!h.has_vcg_m())
      out.notes_.push_back("hull.vcg_m estimated at the waterline (mean draught), " + format_number("%.4f m", vcg));
    in.reference_point_m = {lcg, 0, vcg};
    Result<Hydrostatics> hs = compute_hydrostatics(keel_mesh, in);
    if (!hs.is_ok()) return with_field("motions.geometry", hs.status());
    out.hydrostatics_ = *hs;
    out.cg_waterline_m_ = placement.to_waterline(in.reference_point_m);
    hydrostatics_input = in;
    return Status::ok();
  }

  double mass_kg() {
    const v1::Hull& h = spec.hull();
    const double displaced = out.hydrostatics_.displacement_kg;
    double m = displaced;
    if (h.has_mass_kg())
      m = h.mass_kg();
    else if (h.has_displacement_volume_m3())
      m = out.density_kgpm3_ * h.displacement_volume_m3();
    else
      out.notes_.push_back("mass: the displacement of the geometry at the given draughts, " + format_number("%.6g kg", m));
    const double imbalance = displaced / m - 1.0;
    out.notes_.push_back("hydrostatics: displacement " + format_number("%.6g kg", displaced) + " (" +
                         format_number("%+.2f", 100 * imbalance) + " % of the mass), LCB " +
                         format_number("%.4f m", out.hydrostatics_.centre_of_buoyancy_m.x()) + ", GM_L " +
                         format_number("%.4g m", out.hydrostatics_.gm_longitudinal_m));
    return m;
  }

  // A case whose draughts do not float its mass (or trim it) gets motions
  // about a state that is not at rest; the user would not notice otherwise.
  void imbalance_note(double mass) {
    const EquilibriumCheck c = check_equilibrium(out.hydrostatics_, hydrostatics_input, mass);
    if (std::abs(c.imbalance_fraction) <= 0.01 && std::abs(c.lever_m) <= 0.005 * placement.lpp_m) return;
    out.notes_.push_back("hydrostatics: displacement " + format_number("%.6g kg", c.displacement_kg) + " vs mass " +
                         format_number("%.6g kg", c.mass_kg) + " (" + format_number("%+.2f", 100 * c.imbalance_fraction) +
                         " %), LCB − LCG " + format_number("%+.4g m", c.lever_m) +
                         " at the case's draughts; `seaprop hydrostatics --equilibrium` gives the floating draughts");
  }

  Status sections_and_strip_theory() {
    const v1::Hull& h = spec.hull();
    const v1::Motions& mo = spec.motions();
    const int stations = mo.has_station_count() ? mo.station_count() : 40;
    const TriangleMesh waterline_mesh = to_waterline_frame(keel_mesh, placement);
    HullSections sections;
    if (parametric) {
      sections = parametric->sections;
    } else {
      Result<HullSections> cut = cut_sections(waterline_mesh, {.stations = stations});
      if (!cut.is_ok()) return with_field("motions.geometry", cut.status());
      sections = std::move(*cut);
    }
    StripSectionOptions so;
    so.solver =
        mo.section_method() == v1::LEWIS_URSELL_TASAI || (mo.section_method() != v1::FRANK_CLOSE_FIT && parametric)
            ? SectionSolver::kLewisUrsellTasai
            : SectionSolver::kCloseFit;
    so.density_kgpm3 = out.density_kgpm3_;
    so.gravity_mps2 = out.gravity_mps2_;
    Result<StripSections> strips = build_strip_sections(sections, so);
    if (!strips.is_ok()) return with_field("motions.geometry", strips.status());
    StripTheoryInput in;
    in.sections = strips->sections;
    if (!parametric) {
      Result<std::optional<HullSection>> transom = transom_section(
          waterline_mesh, sections, out.hydrostatics_.submerged_x_min_m, out.hydrostatics_.submerged_x_max_m);
      if (!transom.is_ok()) return with_field("motions.geometry", transom.status());
      if (*transom) {
        HullSections one;
        one.sections.push_back(**transom);
        Result<StripSections> t = build_strip_sections(one, so);
        if (!t.is_ok()) return with_field("motions.geometry (transom)", t.status());
        if (!t->sections.empty()) in.transom = t->sections.front();
      }
    }
    const double m = mass_kg();
    imbalance_note(m);
    const double kyy = h.has_radius_of_gyration_pitch_m() ? h.radius_of_gyration_pitch_m() : 0.25 * h.lpp_m();
    if (!h.has_radius_of_gyration_pitch_m())
      out.notes_.push_back("hull.radius_of_gyration_pitch_m estimated as 0.25 Lpp");
    in.centre_of_gravity_x_m = out.cg_waterline_m_.x();
    in.mass_kg = m;
    in.pitch_inertia_kgm2 = m * kyy * kyy;
    in.c33_npm = out.hydrostatics_.c33_npm;
    in.c35_n = out.hydrostatics_.c35_n;
    in.c55_nm = out.hydrostatics_.c55_nm;
    in.speed_mps = out.speed_mps_;
    in.density_kgpm3 = out.density_kgpm3_;
    in.gravity_mps2 = out.gravity_mps2_;
    in.water_depth_m = out.water_depth_m_;
    const bool transom = in.transom.has_value();
    Result<StripTheory> st = StripTheory::create(std::move(in));
    if (!st.is_ok()) return with_field("motions", st.status());
    out.strip_ = std::make_unique<StripTheory>(std::move(*st));
    strip_theory_notes(*strips, so.solver, transom);
    liu_papanikolaou_inputs(sections, kyy);
    return Status::ok();
  }

  // What the strip theory was built from, for the summary's notes.
  void strip_theory_notes(const StripSections& strips, SectionSolver solver, bool transom) {
    out.notes_.push_back(
        std::string("strip theory: Salvesen-Tuck-Faltinsen 1970, head seas, ") +
        std::to_string(strips.sections.size()) + " strips, sections by " +
        (solver == SectionSolver::kCloseFit ? "Frank close-fit (30 panels)" : "Lewis forms + Ursell-Tasai") +
        (transom ? ", transom terms from the immersed transom section" : ", no immersed transom (no transom terms)"));
    if (strips.submerged_sections_included > 0)
      out.notes_.push_back(std::to_string(strips.submerged_sections_included) +
                           " station(s) below the waterline (bulb) solved as submerged close-fit sections "
                           "(added mass, damping, wave excitation; no waterplane)");
    if (strips.submerged_sections_left_out > 0)
      out.notes_.push_back(std::to_string(strips.submerged_sections_left_out) +
                           " station(s) not piercing the waterline left out of the strips" +
                           (solver == SectionSolver::kCloseFit ? "" : " (Lewis forms need a waterline)"));
    if (strips.sigma_clamped > 0)
      out.notes_.push_back(std::to_string(strips.sigma_clamped) +
                           " Lewis section(s) with σ clamped to the admissible range");
    if (out.water_depth_m_)
      out.notes_.push_back(
          "finite depth: wavenumbers from the finite-depth dispersion; the 2-D sections are deep water");
  }

  // Liu & Papanikolaou's inputs (added resistance) from the hull and sections.
  void liu_papanikolaou_inputs(const HullSections& sections, double kyy) {
    const v1::Hull& h = spec.hull();
    out.liu_.lpp_m = h.lpp_m();
    out.liu_.beam_m = h.beam_m();
    out.liu_.draught_aft_m = placement.draughts.aft_m;
    out.liu_.draught_fore_m = placement.draughts.fore_m;
    out.liu_.block_coefficient = h.block_coefficient();
    out.liu_.pitch_gyradius_over_lpp = kyy / h.lpp_m();
    out.liu_.speed_mps = out.speed_mps_;
    out.liu_.entrance_length_m =
        parametric ? parametric->entrance_m : entrance_length_m(sections, out.hydrostatics_.waterline_x_max_m);
    out.liu_.density_kgpm3 = out.density_kgpm3_;
    out.liu_.gravity_mps2 = out.gravity_mps2_;
    out.bow_integral_m_ = bow_reflection_integral_m(out.strip_->input().sections);
    out.notes_.push_back("entrance length LE " + format_number("%.4f m", out.liu_.entrance_length_m) +
                         (parametric ? " (parametric hull)" : " (bow to 99 % of the largest beam)"));
  }

  Status methods() {
    const v1::Motions& mo = spec.motions();
    out.has_motions_ = mo.mode() == v1::MOTIONS_STRIP_THEORY;
    switch (mo.added_resistance()) {
      case v1::ADDED_RESISTANCE_NONE:
        out.added_resistance_ = AddedResistanceModel::kNone;
        break;
      case v1::GERRITSMA_BEUKELMAN_FALTINSEN:
        if (!out.has_motions_) {
          return Status::invalid_argument(
              "motions.added_resistance: GERRITSMA_BEUKELMAN_FALTINSEN needs MOTIONS_STRIP_THEORY");
        }
        out.added_resistance_ = AddedResistanceModel::kGerritsmaBeukelmanFaltinsen;
        break;
      default:
        out.added_resistance_ = AddedResistanceModel::kLiuPapanikolaou;
    }
    out.notes_.push_back(std::string("motions: ") + (out.has_motions_ ? "heave and pitch by strip theory" : "held"));
    const char* ar = out.added_resistance_ == AddedResistanceModel::kNone ? "none"
                     : out.added_resistance_ == AddedResistanceModel::kLiuPapanikolaou
                         ? "Liu & Papanikolaou 2020 (ITTC 2021), head seas"
                         : "Gerritsma-Beukelman radiated energy + Faltinsen short-wave term";
    out.notes_.push_back(std::string("added resistance: ") + ar);
    // Measured on the DTC (`seaprop rao`): in short waves, where the motions
    // vanish, the GB integrand b33·|Vz|² is the incident wave's velocity
    // "radiated" by every 2-D strip along the hull, a diffraction that strip
    // theory spreads over the length; Faltinsen's term adds the bow reflection
    // on top. σaw = Raw/(ρgζ²B²/L) comes out 4–7 at λ/L 0.17–0.45 against
    // Liu & Papanikolaou's 1.3–1.8: say so where it matters.
    if (out.added_resistance_ == AddedResistanceModel::kGerritsmaBeukelmanFaltinsen)
      out.notes_.push_back("added resistance: Gerritsma-Beukelman + Faltinsen counts the short-wave reflection twice "
                           "(strip diffraction + bow term): for λ/L < 0.5 it gives 3-4x Liu & Papanikolaou on the DTC; "
                           "unvalidated, prefer LIU_PAPANIKOLAOU there");
    if (mo.slowly_varying_drift())
      out.notes_.push_back("added resistance: slowly varying in the run, Newman's approximation "
                           "(wave-group content at the difference frequencies, mean unchanged)");
    return Status::ok();
  }
};

Result<std::unique_ptr<FrequencyDomainAnalysis>> FrequencyDomainAnalysis::build(const v1::CaseSpec& spec,
                                                                                const ShipResponseContext& context) {
  std::unique_ptr<FrequencyDomainAnalysis> analysis(new FrequencyDomainAnalysis());
  FrequencyDomainBuilder b{spec, context, *analysis, {}, std::nullopt, {}, {}};
  RETURN_IF_ERROR(b.methods());
  b.fluid_and_speed();
  Status s = b.geometry();
  if (!s.is_ok()) return s;
  if (s = b.hydrostatics_mass_and_cg(); !s.is_ok()) return s;
  if (s = b.sections_and_strip_theory(); !s.is_ok()) return s;
  return analysis;
}

Result<CaseHydrostatics> FrequencyDomainBuilder::case_at_rest(const v1::CaseSpec& spec,
                                                             const ShipResponseContext& context,
                                                             bool solve_equilibrium) {
  FrequencyDomainAnalysis scratch;  // receives the shared steps' results and notes
  FrequencyDomainBuilder b{spec, context, scratch, {}, std::nullopt, {}, {}};
  b.fluid_and_speed();
  RETURN_IF_ERROR(b.geometry());
  RETURN_IF_ERROR(b.hydrostatics_mass_and_cg());
  CaseHydrostatics r;
  r.mass_kg = b.mass_kg();
  r.lpp_m = b.placement.lpp_m;
  r.density_kgpm3 = scratch.density_kgpm3_;
  r.gravity_mps2 = scratch.gravity_mps2_;
  r.draughts = b.placement.draughts;
  r.centre_of_gravity_m = b.hydrostatics_input.reference_point_m;
  r.hydrostatics = scratch.hydrostatics_;
  r.check = check_equilibrium(r.hydrostatics, b.hydrostatics_input, r.mass_kg);
  r.notes = scratch.notes_;
  if (!solve_equilibrium) return r;

  HydrostaticsInput start = b.hydrostatics_input;
  if (b.parametric) {
    // Its deck is its waterplane: the solver's finite differences must start
    // below it, from the first-order rise (ρ∇ − m)/(ρ Awp), and it cannot sink.
    const double deck = r.draughts.aft_m;
    if (r.check.imbalance_kg <= 0) {
      return Status::failed_precondition(
          "equilibrium draughts: the mass " + format_number("%.6g kg", r.mass_kg) + " exceeds the displacement " +
          format_number("%.6g kg", r.check.displacement_kg) + " at the mean draught, and the parametric hull ends at its deck " +
          "there (z = " + format_number("%.4f m", deck) + "): it cannot sink; give motions.geometry (stl or offsets) " +
          "reaching above the water");
    }
    const double rise = r.check.imbalance_kg / (r.density_kgpm3 * r.hydrostatics.waterplane_area_m2);
    const double t0 = std::min(deck - rise, (1 - 1e-3) * deck);
    start.placement.draughts = {t0, t0};
  }
  Result<Draughts> floating = solve_equilibrium_draughts(b.keel_mesh, start, r.mass_kg);
  if (!floating.is_ok()) return with_context(floating.status(), "equilibrium draughts");
  // Above its top the geometry has no hull (the parametric hull's deck is at
  // z = T): a waterline there floats a lid, not the ship. The waterline's
  // height at the geometry's ends is its highest over the hull.
  const BoundingBox box = b.keel_mesh.bounds();
  const auto waterline_z = [&](double x) {
    return floating->aft_m + (floating->fore_m - floating->aft_m) * x / r.lpp_m;
  };
  const double highest = std::max(waterline_z(box.min.x()), waterline_z(box.max.x()));
  if (highest >= box.max.z()) {
    return Status::failed_precondition(
        "equilibrium draughts: TA " + format_number("%.4f m", floating->aft_m) + ", TF " + format_number("%.4f m", floating->fore_m) +
        " put the waterline at z = " + format_number("%.4f m", highest) + ", above the top of the geometry (z = " +
        format_number("%.4f m", box.max.z()) + ")" +
        (b.parametric ? "; the parametric hull ends at its deck at the mean draught, give motions.geometry "
                        "(stl or offsets) reaching above the water"
                      : ""));
  }
  HydrostaticsInput in = b.hydrostatics_input;
  in.placement.draughts = *floating;
  Result<Hydrostatics> h = compute_hydrostatics(b.keel_mesh, in);
  if (!h.is_ok()) return with_field("motions.geometry (at the equilibrium draughts)", h.status());
  CaseEquilibrium e;
  e.draughts = *floating;
  e.sinkage_m = 0.5 * (floating->aft_m + floating->fore_m) - 0.5 * (r.draughts.aft_m + r.draughts.fore_m);
  e.trim_change_m = (floating->fore_m - floating->aft_m) - (r.draughts.fore_m - r.draughts.aft_m);
  e.trim_change_rad = in.placement.trim_rad() - b.placement.trim_rad();
  e.hydrostatics = *h;
  e.check = check_equilibrium(*h, in, r.mass_kg);
  r.equilibrium = e;
  return r;
}

Result<CaseHydrostatics> case_hydrostatics(const v1::CaseSpec& spec, const ShipResponseContext& context,
                                           bool solve_equilibrium) {
  return FrequencyDomainBuilder::case_at_rest(spec, context, solve_equilibrium);
}

Result<FrequencyDomainRow> FrequencyDomainAnalysis::at(double omega) const {
  ASSIGN_OR_RETURN(auto strip, strip_->solve(omega));
  FrequencyDomainRow row;
  row.strip = std::move(strip);
  row.wavelength_m = 2.0 * kPi / row.strip.wavenumber_radpm;
  ASSIGN_OR_RETURN(auto lp, liu_papanikolaou(liu_, omega, row.wavelength_m));
  row.liu_papanikolaou = lp;
  const std::vector<StripSection>& sections = strip_->input().sections;
  row.gerritsma_beukelman_n_per_m2 = gerritsma_beukelman(row.strip, sections, speed_mps_);
  const double alpha_t = liu_papanikolaou_draught_factor(mean_draught_m_, row.wavelength_m, lpp_m_);
  row.faltinsen_short_wave_n_per_m2 =
      faltinsen_short_wave(bow_integral_m_, omega, speed_mps_, alpha_t, density_kgpm3_, gravity_mps2_);
  switch (added_resistance_) {
    case AddedResistanceModel::kNone:
      break;
    case AddedResistanceModel::kLiuPapanikolaou:
      row.added_resistance_n_per_m2 = lp.total_n_per_m2();
      break;
    case AddedResistanceModel::kGerritsmaBeukelmanFaltinsen:
      row.added_resistance_n_per_m2 = row.gerritsma_beukelman_n_per_m2 + row.faltinsen_short_wave_n_per_m2;
  }
  if (!has_motions_) {
    row.strip.heave_per_amplitude = 0.0;
    row.strip.pitch_per_amplitude = 0.0;
  }
  return row;
}

}  // namespace seaprop
