#include "engine/report/verification_section.h"

#include <cmath>

#include "engine/analysis/verification.h"

namespace seaprop::report::internal {
namespace {

struct Quantity {
  const char* name;
  RunValue value;
};

std::vector<Quantity> key_quantities() {
  return {{"mean thrust T, N", stat_of("thrust", "mean")},
          {"mean torque Q, N·m", stat_of("torque", "mean")},
          {"mean KT", stat_of("KT", "mean")},
          {"mean KQ", stat_of("KQ", "mean")},
          {"KT first harmonic", harmonic_of("KT")},
          {"KQ first harmonic", harmonic_of("KQ")}};
}

std::string gci_row(const std::string& label, const RefinementTriple& triple) {
  auto g = grid_convergence(triple);
  if (!g.is_ok()) return "| " + label + " | " + g.status().message() + " |||||||||\n";
  std::string row = "| " + label + " | " + format_number(triple.fine, 8) + " | " + format_number(triple.medium, 8) +
                    " | " + format_number(triple.coarse, 8) + " | " + format_number(g->convergence_ratio, 4) + " | " +
                    convergence_type_name(g->type) + " | ";
  if (g->richardson) {
    const RichardsonEstimate& r = *g->richardson;
    row += format_number(r.observed_order, 3) + " | " + format_number(r.extrapolated, 8) + " | " +
           format_number(100 * r.gci21, 3) + " % | " + format_number(r.asymptotic_ratio, 4) + " | ";
  } else {
    row += "– | – | – | – | ";
  }
  return row + format_number(g->range_uncertainty, 3) + " |\n";
}

const char* kGciHeader =
    "| quantity | S1 fine | S2 medium | S3 coarse | R | convergence | p (Eq. 51) | extrapolated | GCI fine | "
    "asymptotic ratio (Eq. 54) | U range (Eq. 56) |\n|---|---|---|---|---|---|---|---|---|---|---|\n";

std::string study_markdown(const RefinementRuns& s) {
  const double r = s.values[1] / s.values[0];
  std::string md = "**" + s.model + ", " + s.parameter + " = " + format_number(s.values[0], 4) + ", " +
                   format_number(s.values[1], 4) + ", " + format_number(s.values[2], 4) + " (r = " + format_number(r, 4) +
                   "), DTC case 3, surge fixed**\n\n" + kGciHeader;
  for (const auto& q : key_quantities())
    md += gci_row(q.name, {q.value(*s.runs[0]), q.value(*s.runs[1]), q.value(*s.runs[2]), r});
  return md + "\n";
}

ReportFigure study_figure(const std::vector<RefinementRuns>& studies) {
  ReportFigure f{"verification_study.svg", "Verification: key outputs against the refined parameter (DTC case 3)", {}};
  for (const auto& s : studies)
    for (const auto& q : key_quantities()) {
      const std::string name = q.name;
      if (name != "mean KT" && name != "KT first harmonic") continue;
      FigurePanel panel{s.model + ": " + name, s.parameter, "-", {{"runs", {}, {}}}, true};
      for (int i = 0; i < 3; ++i) {
        panel.lines[0].x.push_back(s.values[i]);
        panel.lines[0].y.push_back(q.value(*s.runs[i]));
      }
      f.panels.push_back(std::move(panel));
    }
  return f;
}

// Thesis Table 2 (open-water verification point, J = 0.7, cells 7.19e6,
// 2.65e6, 0.96e6, r = √2) through the helper; issue 5's bar: the reported
// asymptotic ratios 0.979 (KT) and 0.964 (KQ) within ±0.005.
ReportTable table2_rows() {
  ReportTable t{"thesis Table 2 through the GCI helper", {}};
  struct Item { const char* name; RefinementTriple triple; double reported; };
  for (const Item& item : {Item{"Eq. 54 asymptotic ratio, KT", {0.1708, 0.1743, 0.18257, std::sqrt(2.0)}, 0.979},
                           Item{"Eq. 54 asymptotic ratio, KQ", {0.0286, 0.0296, 0.0318, std::sqrt(2.0)}, 0.964}}) {
    ReportRow row;
    row.quantity = item.name;
    row.reference = Reference::value(item.reported, "thesis Section 4 (Table 2 verification)");
    auto g = grid_convergence(item.triple);
    row.ad = g.is_ok() && g->richardson ? g->richardson->asymptotic_ratio : kNoValue;
    row.model_independent = true;
    row.tolerance = 0.005;
    row.tolerance_absolute = true;
    row.tolerance_source = "issue 5 bar: ±0.005";
    t.rows.push_back(std::move(row));
  }
  return t;
}

}  // namespace

void add_verification_section(const std::vector<RefinementRuns>& studies, ValidationReport& report) {
  ReportSection s{"verification", "Verification study (thesis Table 2, Eqs. 51-56)",
                  "GCI by Roache's form with Stern's correction factor (engine/analysis/verification.h). The engine's "
                  "own discretisation: three runs of DTC case 3 (surge fixed) differing only in one parameter.",
                  {table2_rows()},
                  {"Engine GCIs are fractions of the fine solution shown in %; 'U range' is ½·3·(max − min) over the "
                   "three runs (Eq. 56), in the quantity's unit."},
                  {"verification_study.svg"},
                  ""};
  s.markdown = "**Thesis Table 2 (J = 0.7; fine, medium, coarse grid; r = √2) through the helper**\n\n" +
               std::string(kGciHeader) + gci_row("KT", {0.1708, 0.1743, 0.18257, std::sqrt(2.0)}) +
               gci_row("KQ", {0.0286, 0.0296, 0.0318, std::sqrt(2.0)}) + "\n";
  for (const auto& study : studies) s.markdown += study_markdown(study);
  report.sections.push_back(std::move(s));
  report.figures.push_back(study_figure(studies));
}

}  // namespace seaprop::report::internal
