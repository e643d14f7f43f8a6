#include "engine/propeller/open_water_table.h"

#include <cmath>
#include <sstream>

namespace seaprop {
namespace {

constexpr std::size_t kMinPoints = 4;  // PCHIP's end slopes need 3; one more to be a curve

Status column_error(const char* field, std::size_t i, const std::string& rule) {
  std::ostringstream msg;
  msg << field << "[" << i << "]: " << rule;
  return Status::invalid_argument(msg.str());
}

Status validate_column_finite(const char* field, const std::vector<double>& v) {
  for (std::size_t i = 0; i < v.size(); ++i) {
    if (!std::isfinite(v[i])) {
      std::ostringstream rule;
      rule << "must be finite, got " << v[i];
      return column_error(field, i, rule.str());
    }
  }
  return Status::ok();
}

Status validate(const std::vector<double>& j, const std::vector<double>& kt,
                const std::vector<double>& kq) {
  if (kt.size() != j.size() || kq.size() != j.size()) {
    std::ostringstream msg;
    msg << "open-water table: advance_ratio, kt and kq must have the same length, got "
        << j.size() << ", " << kt.size() << ", " << kq.size();
    return Status::invalid_argument(msg.str());
  }
  if (j.size() < kMinPoints) {
    std::ostringstream msg;
    msg << "open-water table: advance_ratio needs at least " << kMinPoints << " points, got "
        << j.size();
    return Status::invalid_argument(msg.str());
  }
  RETURN_IF_ERROR(validate_column_finite("advance_ratio", j));
  RETURN_IF_ERROR(validate_column_finite("kt", kt));
  RETURN_IF_ERROR(validate_column_finite("kq", kq));
  if (j[0] < 0) {
    std::ostringstream rule;
    rule << "must be >= 0, got " << j[0];
    return column_error("advance_ratio", 0, rule.str());
  }
  for (std::size_t i = 1; i < j.size(); ++i) {
    if (!(j[i] > j[i - 1])) {
      std::ostringstream rule;
      rule << "must be strictly increasing, got " << j[i] << " after " << j[i - 1];
      return column_error("advance_ratio", i, rule.str());
    }
  }
  for (std::size_t i = 0; i < j.size(); ++i) {
    if (kt[i] > 0 && !(kq[i] > 0)) {
      std::ostringstream rule;
      rule << "must be > 0 where kt > 0 (kt = " << kt[i] << " at J = " << j[i] << "), got "
           << kq[i];
      return column_error("kq", i, rule.str());
    }
  }
  return Status::ok();
}

// Value of the interpolant continued along its end tangent beyond [x0, x1].
double extrapolate_linear(const Pchip& p, double x) {
  const double edge = x < p.front() ? p.front() : p.back();
  return p(edge) + p.derivative(edge) * (x - edge);
}

}  // namespace

Result<std::unique_ptr<OpenWaterTable>> OpenWaterTable::create(std::vector<double> advance_ratio,
                                                               std::vector<double> kt,
                                                               std::vector<double> kq,
                                                               OutOfRange policy,
                                                               std::string label) {
  if (Status s = validate(advance_ratio, kt, kq); !s.is_ok()) {
    return Status::invalid_argument(label + ": " + s.message());
  }
  Pchip kt_curve(advance_ratio, std::move(kt));
  Pchip kq_curve(std::move(advance_ratio), std::move(kq));
  std::unique_ptr<OpenWaterTable> table(
      new OpenWaterTable(std::move(kt_curve), std::move(kq_curve), policy, std::move(label)));
  table->read_thrust_identity_grid();
  return table;
}

Result<OpenWaterPoint> OpenWaterTable::at(double advance_ratio) const {
  const double j = advance_ratio;
  if (!std::isfinite(j)) {
    std::ostringstream msg;
    msg << source() << ": advance ratio J must be finite, got " << j;
    return Status::invalid_argument(msg.str());
  }
  if (j >= min_advance_ratio() && j <= max_advance_ratio()) {
    const std::size_t i = kt_.interval(j);  // KT and KQ share the J column: one interval, one basis
    const Pchip::Basis b = kt_.basis(i, j);
    return OpenWaterPoint{kt_.at_interval(i, b), kq_.at_interval(i, b)};
  }
  if (policy_ == OutOfRange::kLinear) {
    return OpenWaterPoint{extrapolate_linear(kt_, j), extrapolate_linear(kq_, j)};
  }
  std::ostringstream msg;
  msg << source() << ": advance ratio J = " << j << " is outside the table range ["
      << min_advance_ratio() << ", " << max_advance_ratio() << "] (policy: error)";
  return Status::out_of_range(msg.str());
}

std::string OpenWaterTable::source() const {
  std::ostringstream s;
  s << label_ << " (" << size() << " points, PCHIP)";
  return s.str();
}

}  // namespace seaprop
