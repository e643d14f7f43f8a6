#include "engine/propeller/wake_field.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "engine/common/constants.h"

namespace seaprop {

NominalWakeField NominalWakeField::uniform() { return NominalWakeField(); }

NominalWakeField NominalWakeField::single_screw(std::vector<double> cosine_harmonics, double radial_decay) {
  NominalWakeField field;
  field.kind_ = Shape::kSingleScrew;
  field.harmonics_ = std::move(cosine_harmonics);
  field.radial_decay_ = radial_decay;
  return field;
}

Result<NominalWakeField> NominalWakeField::table(std::vector<double> radius_ratio, std::vector<double> angle_deg,
                                                 std::vector<double> wake_fraction) {
  if (radius_ratio.size() < 2 || angle_deg.size() < 2)
    return Status::invalid_argument("propeller.wake.table: needs >= 2 radii and >= 2 angles");
  if (wake_fraction.size() != radius_ratio.size() * angle_deg.size())
    return Status::invalid_argument("propeller.wake.table.wake_fraction: must have radius_ratio × angle_deg values, got " +
                                    std::to_string(wake_fraction.size()));
  NominalWakeField field;
  field.kind_ = Shape::kTable;
  field.table_r_ = std::move(radius_ratio);
  for (double a : angle_deg) field.table_theta_rad_.push_back(a * kPi / 180.0);
  field.table_w_ = std::move(wake_fraction);
  field.detect_even_axes();
  return field;
}

// An axis counts as even when every node is within 1e-12 of a step of its
// index (angles from 0 over the full turn), so that division finds the
// same cell as bisection.
void NominalWakeField::detect_even_axes() {
  const auto& rs = table_r_;
  const auto& ts = table_theta_rad_;
  const double dr = (rs.back() - rs.front()) / static_cast<double>(rs.size() - 1);
  bool even_r = rs.size() >= 2 && dr > 0;
  for (std::size_t i = 0; even_r && i < rs.size(); ++i) even_r = std::abs(rs[i] - (rs.front() + dr * i)) <= 1e-12;
  radius_step_ = even_r ? dr : 0.0;
  const double dt = kTwoPi / static_cast<double>(ts.size());
  bool even_t = !ts.empty();
  for (std::size_t j = 0; even_t && j < ts.size(); ++j) even_t = std::abs(ts[j] - dt * j) <= 1e-12;
  angle_step_ = even_t ? dt : 0.0;
}

double NominalWakeField::circumferential(double theta_rad) const {
  double sum = 1.0;
  for (std::size_t k = 0; k < harmonics_.size(); ++k) sum += harmonics_[k] * std::cos(static_cast<double>(k + 1) * theta_rad);
  return sum;
}

double NominalWakeField::radial_factor(double radius_ratio) const {
  return std::pow(std::max(radius_ratio, 1e-6), -radial_decay_);
}

double NominalWakeField::shape(double radius_ratio, double theta_rad) const {
  switch (kind_) {
    case Shape::kUniform:
      return 1.0;
    case Shape::kSingleScrew:
      return radial_factor(radius_ratio) * circumferential(theta_rad);
    case Shape::kTable:
      break;
  }
  return table_shape(radius_ratio, theta_rad);
}

NominalWakeField::RadialCells NominalWakeField::radial_cells(const std::vector<double>& radius_ratio) const {
  RadialCells cells;
  for (double r : radius_ratio) {
    if (kind_ == Shape::kSingleScrew) cells.factor.push_back(radial_factor(r));
    if (kind_ != Shape::kTable) continue;
    const RadiusCell c = radius_cell(r);
    cells.lower.push_back(c.lower);
    cells.upper.push_back(c.upper);
    cells.fraction.push_back(c.fraction);
  }
  if (kind_ == Shape::kUniform) cells.factor.assign(radius_ratio.size(), 1.0);
  return cells;
}

void NominalWakeField::wake_fractions(const RadialCells& cells, double theta_rad, double* out) const {
  switch (kind_) {
    case Shape::kUniform:
      for (std::size_t j = 0; j < cells.factor.size(); ++j) out[j] = scale_ * 1.0;
      return;
    case Shape::kSingleScrew: {
      const double around = circumferential(theta_rad);
      for (std::size_t j = 0; j < cells.factor.size(); ++j) out[j] = scale_ * (cells.factor[j] * around);
      return;
    }
    case Shape::kTable:
      break;
  }
  const AngleCell a = angle_cell(theta_rad);
  for (std::size_t j = 0; j < cells.lower.size(); ++j)
    out[j] = scale_ * table_blend({cells.lower[j], cells.upper[j], cells.fraction[j]}, a);
}

// Bilinear: clamped in radius, periodic in angle. On evenly spaced axes (the
// hull boundary-layer wake's) the cell is found by division, else by
// bisection; both give the same cell.
double NominalWakeField::table_shape(double radius_ratio, double theta_rad) const {
  return table_blend(radius_cell(radius_ratio), angle_cell(theta_rad));
}

NominalWakeField::RadiusCell NominalWakeField::radius_cell(double radius_ratio) const {
  const auto& rs = table_r_;
  const double r = std::clamp(radius_ratio, rs.front(), rs.back());
  std::size_t i;
  if (radius_step_ > 0) {
    i = std::min<std::size_t>(static_cast<std::size_t>((r - rs.front()) / radius_step_), rs.size() - 2);
    if (i > 0 && r < rs[i]) --i;  // the division's round-off at a node
  } else {
    i = std::min<std::size_t>(std::upper_bound(rs.begin(), rs.end(), r) - rs.begin(), rs.size() - 1);
    i = i == 0 ? 0 : i - 1;
  }
  const std::size_t i1 = std::min(i + 1, rs.size() - 1);
  return {i, i1, i1 == i ? 0.0 : (r - rs[i]) / (rs[i1] - rs[i])};
}

NominalWakeField::AngleCell NominalWakeField::angle_cell(double theta_rad) const {
  const auto& ts = table_theta_rad_;
  double theta = theta_rad;
  if (theta < 0 || theta >= kTwoPi) {
    theta = std::fmod(theta, kTwoPi);
    if (theta < 0) theta += kTwoPi;
  }
  const std::size_t nt = ts.size();
  std::size_t j;  // first angle above theta (nt: none)
  if (angle_step_ > 0) {
    j = std::min<std::size_t>(static_cast<std::size_t>(theta / angle_step_) + 1, nt);
    if (j > 0 && theta < ts[j - 1]) --j;  // the division's round-off at a node
    if (j < nt && theta >= ts[j]) ++j;
  } else {
    j = std::upper_bound(ts.begin(), ts.end(), theta) - ts.begin();
  }
  std::size_t j0 = (j == 0) ? nt - 1 : j - 1;
  std::size_t j1 = (j == nt) ? 0 : j;
  double t0 = ts[j0], t1 = ts[j1];
  if (t1 <= t0) t1 += kTwoPi;
  double th = theta;
  if (th < t0) th += kTwoPi;
  return {j0, j1, (th - t0) / (t1 - t0)};
}

double NominalWakeField::table_blend(const RadiusCell& r, const AngleCell& a) const {
  const std::size_t nt = table_theta_rad_.size();
  auto w = [&](std::size_t ri, std::size_t ti) { return table_w_[ri * nt + ti]; };
  const double ft = a.fraction, fr = r.fraction;
  const double lo = w(r.lower, a.lower) * (1 - ft) + w(r.lower, a.upper) * ft;
  const double hi = w(r.upper, a.lower) * (1 - ft) + w(r.upper, a.upper) * ft;
  return lo * (1 - fr) + hi * fr;
}

void NominalWakeField::scale_to_mean(double mean_wake_fraction, const std::vector<double>& radius_ratio,
                                     const std::vector<double>& theta_rad, const std::vector<double>& weight) {
  double weighted = 0, total = 0;
  for (std::size_t i = 0; i < weight.size(); ++i) {
    weighted += weight[i] * shape(radius_ratio[i], theta_rad[i]);
    total += weight[i];
  }
  const double mean_shape = weighted / total;
  scale_ = std::abs(mean_shape) > 1e-12 ? mean_wake_fraction / mean_shape : 0.0;
}

}  // namespace seaprop
