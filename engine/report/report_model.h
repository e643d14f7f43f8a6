// The validation report's content as data: sections of comparison rows
// (quantity, reference value and source, the actuator disk's and the
// blade-resolved model's values, the tolerance where the sources state one),
// measured trend statements and figures. `seaprop report` renders it as
// Markdown + SVG (docs/validation/); tests/validation/validation_report_test.cc
// checks the same rows' tolerances.
#pragma once

#include <cmath>
#include <limits>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace seaprop::report {

inline constexpr double kNoValue = std::numeric_limits<double>::quiet_NaN();

// A reference value, or a range read from the thesis's text ("CSM 0.30–0.32").
struct Reference {
  double low = kNoValue, high = kNoValue;
  std::string source;
  static Reference value(double v, std::string source) { return {v, v, std::move(source)}; }
  static Reference range(double lo, double hi, std::string source) { return {lo, hi, std::move(source)}; }
  bool is_range() const { return low != high; }
  double centre() const { return 0.5 * (low + high); }
};

// Relative difference of `engine` from a reference: from the value, or from
// the nearest end of a range (0 inside it). NaN when either is missing.
inline double relative_difference(double engine, const Reference& ref) {
  if (!std::isfinite(engine) || !std::isfinite(ref.low)) return kNoValue;
  if (!ref.is_range()) return ref.low == 0 ? kNoValue : (engine - ref.low) / std::abs(ref.low);
  if (engine < ref.low) return (engine - ref.low) / std::abs(ref.low);
  if (engine > ref.high) return (engine - ref.high) / std::abs(ref.high);
  return 0.0;
}

enum class ModelKind { kActuatorDisk, kBladeResolved };
inline const char* model_label(ModelKind m) { return m == ModelKind::kActuatorDisk ? "AD" : "blade-resolved"; }

// One line of a case table. A tolerance (a fraction of the reference value)
// is set only where docs/validation/cases.md or issue 5 states one; rows without it
// are reported, never passed or failed.
struct ReportRow {
  std::string quantity;
  Reference reference;
  double ad = kNoValue;
  double blade = kNoValue;
  std::optional<double> tolerance;  // fraction of the reference, or absolute (below)
  bool tolerance_absolute = false;
  std::string tolerance_source;
  // A value that does not depend on the propeller model (e.g. the GCI helper
  // on the thesis's own numbers): held in `ad`, checked once.
  bool model_independent = false;

  double value(ModelKind m) const {
    if (model_independent) return m == ModelKind::kActuatorDisk ? ad : kNoValue;
    return m == ModelKind::kActuatorDisk ? ad : blade;
  }
  double difference(ModelKind m) const { return relative_difference(value(m), reference); }
  // True/false when a tolerance applies; nullopt for report-only rows. A
  // missing value fails a toleranced row.
  std::optional<bool> passes(ModelKind m) const {
    if (!tolerance || (model_independent && m == ModelKind::kBladeResolved)) return std::nullopt;
    const double v = value(m);
    if (tolerance_absolute) return std::isfinite(v) && std::abs(v - reference.low) <= *tolerance;
    const double d = difference(m);
    return std::isfinite(d) && std::abs(d) <= *tolerance;
  }
};

struct ReportTable {
  std::string title;  // e.g. "case 3, λ/Lpp 0.451, surge fixed"
  std::vector<ReportRow> rows;
};

struct ReportSection {
  std::string id;     // e.g. "dtc-calm"
  std::string title;  // e.g. "DTC calm water (thesis Table 11)"
  std::string intro;
  std::vector<ReportTable> tables;
  std::vector<std::string> notes;
  std::vector<std::string> figures;  // file names of ReportFigure
  std::string markdown;              // extra content after the tables (e.g. a GCI table)
};

// A thesis observation, and whether the engine's runs reproduce it.
struct TrendStatement {
  std::string trend;      // the thesis's observation
  std::string criterion;  // how the runs decide it
  bool reproduced = false;
  std::string evidence;   // the measured numbers
};

struct FigureLine {
  std::string label;
  std::vector<double> x, y;
};
struct FigurePanel {
  std::string title, x_label, y_label;
  std::vector<FigureLine> lines;
  bool markers = false;
};
struct ReportFigure {
  std::string file;  // e.g. "dtc_case3_thrust.svg"
  std::string title;
  std::vector<FigurePanel> panels;
};

struct ToleranceCheck {
  std::string section, table, quantity;
  ModelKind model;
  double value, reference, difference, tolerance;
  bool tolerance_absolute;
  bool passed;
};

struct ValidationReport {
  std::string command;  // the command line that generated it
  std::string commit;   // git commit (and working-tree note), as given
  std::vector<ReportSection> sections;
  std::vector<TrendStatement> trends;
  std::vector<ReportFigure> figures;
  int runs = 0;
  int threads = 1;
  double run_seconds = 0;      // wall time of the engine runs
  double run_cpu_seconds = 0;  // sum of the runs' own wall times
  double run_thread_cpu_seconds = 0;  // sum of the runs' CPU times (their threads')
  std::vector<std::pair<std::string, double>> run_times;  // (run label, seconds), in plan order
  std::vector<double> run_cpu_times;                      // each run's CPU seconds, in plan order

  // Every (row, model) with a tolerance, in report order.
  std::vector<ToleranceCheck> tolerance_checks() const {
    std::vector<ToleranceCheck> out;
    for (const auto& s : sections)
      for (const auto& t : s.tables)
        for (const auto& r : t.rows)
          for (ModelKind m : {ModelKind::kActuatorDisk, ModelKind::kBladeResolved})
            if (auto ok = r.passes(m))
              out.push_back({s.title, t.title, r.quantity, m, r.value(m), r.reference.low, r.difference(m),
                             *r.tolerance, r.tolerance_absolute, *ok});
    return out;
  }
};

}  // namespace seaprop::report
