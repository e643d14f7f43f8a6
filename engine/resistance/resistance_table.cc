#include "engine/resistance/resistance_table.h"

#include <cmath>
#include <string>
#include <utility>

#include "engine/resistance/checks.h"

namespace seaprop {
namespace {

using resistance_checks::format_value;

std::string indexed(const char* name, std::size_t i) { return std::string(name) + "[" + std::to_string(i) + "]"; }

Status validate_points(const ResistanceTableSpec& spec) {
  const std::string ctx = "resistance table";
  const auto& v = spec.speeds_mps;
  const auto& r = spec.resistances_n;
  if (v.size() < 2) {
    return Status::invalid_argument(ctx + ": speeds_mps has " + std::to_string(v.size()) +
                                    " points; at least 2 are needed");
  }
  if (r.size() != v.size()) {
    return Status::invalid_argument(ctx + ": resistances_n has " + std::to_string(r.size()) +
                                    " points but speeds_mps has " + std::to_string(v.size()) +
                                    "; they must be the same size");
  }
  for (std::size_t i = 0; i < v.size(); ++i) {
    SEAPROP_RETURN_IF_ERROR(resistance_checks::require_positive(ctx, indexed("speeds_mps", i).c_str(), v[i]));
    SEAPROP_RETURN_IF_ERROR(resistance_checks::require_positive(ctx, indexed("resistances_n", i).c_str(), r[i]));
    if (i > 0 && !(v[i] > v[i - 1])) {
      return Status::invalid_argument(ctx + ": " + indexed("speeds_mps", i) + " = " + format_value(v[i]) +
                                      " must be > " + indexed("speeds_mps", i - 1) + " = " + format_value(v[i - 1]) +
                                      " (speeds strictly increasing)");
    }
  }
  return Status::ok();
}

}  // namespace

Result<ResistanceTable> ResistanceTable::create(ResistanceTableSpec spec) {
  SEAPROP_RETURN_IF_ERROR(validate_points(spec));
  if (spec.scaling) {
    SEAPROP_RETURN_IF_ERROR(validate_scale_pair(spec.scaling->table, spec.scaling->hull));
    // A dry run at the first point checks the options (k, roughness, AT) once.
    Result<ScaledResistance> probe = scale_resistance_ittc78(
        spec.speeds_mps[0], spec.resistances_n[0], spec.scaling->table, spec.scaling->hull, spec.scaling->options);
    if (!probe.is_ok()) return probe.status();
  }
  std::optional<ProhaskaFit> fit;
  if (spec.extrapolate_below) {
    if (!spec.scaling && !spec.conditions)
      return Status::invalid_argument("resistance table: extrapolate_below needs the table's conditions (length, "
                                      "wetted surface, density, viscosity) for its ITTC-57 line");
    const ScaleConditions& at = spec.scaling ? spec.scaling->table : *spec.conditions;
    if (!spec.scaling) SEAPROP_RETURN_IF_ERROR(validate_scale(at, "table"));
    ASSIGN_OR_RETURN(fit, fit_prohaska(spec.speeds_mps, spec.resistances_n, at, spec.gravity_mps2));
  }
  ResistanceTable table(std::move(spec));
  table.low_speed_fit_ = fit;
  return table;
}

ResistanceTable::ResistanceTable(ResistanceTableSpec spec)
    : spec_(std::move(spec)), curve_(spec_.speeds_mps, spec_.resistances_n) {}

double ResistanceTable::to_table_speed(double hull_speed_mps) const {
  if (!spec_.scaling) return hull_speed_mps;
  return froude_scaled_speed_mps(hull_speed_mps, spec_.scaling->hull, spec_.scaling->table);
}

double ResistanceTable::min_speed_mps() const {
  if (!spec_.scaling) return curve_.front();
  return froude_scaled_speed_mps(curve_.front(), spec_.scaling->table, spec_.scaling->hull);
}

double ResistanceTable::max_speed_mps() const {
  if (!spec_.scaling) return curve_.back();
  return froude_scaled_speed_mps(curve_.back(), spec_.scaling->table, spec_.scaling->hull);
}

Result<double> ResistanceTable::table_resistance_n(double table_speed_mps) const {
  if (table_speed_mps >= curve_.front()) return curve_(table_speed_mps);
  return prohaska_resistance_below_n(*low_speed_fit_, spec_.speeds_mps.front(), spec_.resistances_n.front(),
                                     table_conditions(), table_speed_mps, spec_.gravity_mps2);
}

Result<double> ResistanceTable::towed_resistance_n(double speed_mps) const {
  if (speed_mps == 0.0) return 0.0;  // at rest (resistance_model.h), whatever the table's first speed
  if (!std::isfinite(speed_mps) || speed_mps < 0) {
    return Status::invalid_argument("resistance table: speed_mps = " + format_value(speed_mps) +
                                    " must be finite and >= 0");
  }
  // Formatted only for an error: this runs at every time step.
  auto range = [this] { return "[" + format_value(min_speed_mps()) + ", " + format_value(max_speed_mps()) + "] m/s"; };
  const double vt = to_table_speed(speed_mps);
  // Relative slack so that a table speed mapped to the hull and back is inside.
  const double slack = 1e-12 * curve_.back();
  if (vt > curve_.back() + slack) {
    return Status::out_of_range("resistance table (" + spec_.source + "): speed_mps = " + format_value(speed_mps) +
                                " is above the table's range " + range());
  }
  if (vt < curve_.front() - slack && !spec_.extrapolate_below) {
    return Status::out_of_range("resistance table (" + spec_.source + "): speed_mps = " + format_value(speed_mps) +
                                " is below the table's range " + range() + " and extrapolate_below is off");
  }
  ASSIGN_OR_RETURN(const double r_table, table_resistance_n(vt));
  if (!spec_.scaling) return r_table;
  Result<ScaledResistance> scaled =
      scale_resistance_ittc78(vt, r_table, spec_.scaling->table, spec_.scaling->hull, spec_.scaling->options);
  if (!scaled.is_ok()) return scaled.status();
  return scaled->resistance_n;
}

std::string ResistanceTable::source() const {
  std::string s = "resistance table (" + std::to_string(spec_.speeds_mps.size()) +
                  " points, PCHIP): " + (spec_.source.empty() ? std::string("unnamed") : spec_.source);
  if (spec_.scaling) {
    s += "; ITTC-78 scaled from 1:" + format_value(spec_.scaling->table.scale_ratio) +
         " to 1:" + format_value(spec_.scaling->hull.scale_ratio) +
         " with k = " + format_value(spec_.scaling->options.form_factor_k);
  }
  if (low_speed_fit_)
    s += "; below the first speed the ITTC-57 line with Prohaska's form factor (ITTC 7.5-02-02-01 §3.6.2: " +
         low_speed_fit_->describe() + ")";
  return s;
}

}  // namespace seaprop
