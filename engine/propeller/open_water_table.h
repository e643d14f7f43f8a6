// OpenWaterTable: a propeller's measured open-water curve KT(J), KQ(J)
// (thesis Eqs. 38–40), interpolated by monotone piecewise-cubic Hermite
// splines (Fritsch–Carlson PCHIP, engine/common/pchip.h) so that a measured
// monotone curve stays monotone between its points.
//
// Outside the measured J range the policy decides: kError (the default in a
// case file) returns OutOfRange naming J and the range; kLinear continues KT
// and KQ along the end tangents of the interpolant. min/max_advance_ratio()
// are always the measured range, so the thrust identity never extrapolates.
//
// Usage:
//   auto table = OpenWaterTable::create({0.0, 0.1, ...}, {0.509, 0.472, ...},
//                                       {0.0713, 0.0667, ...},
//                                       OpenWaterTable::OutOfRange::kError);
//   if (!table.is_ok()) return table.status();
//   Result<OpenWaterPoint> p = (*table)->at(0.55);
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "engine/common/pchip.h"
#include "engine/propeller/open_water_curve.h"

namespace seaprop {

class OpenWaterTable final : public OpenWaterCurve {
 public:
  enum class OutOfRange { kError, kLinear };

  // Validates and builds the table. Rules (the error names the field and
  // index): the three columns have the same length, at least 4 points; all
  // values finite; advance_ratio strictly increasing and >= 0; KQ > 0 at
  // every point where KT > 0 (a thrusting propeller absorbs torque).
  // `label` names the data in source() and in error messages.
  static Result<std::unique_ptr<OpenWaterTable>> create(std::vector<double> advance_ratio,
                                                        std::vector<double> kt,
                                                        std::vector<double> kq,
                                                        OutOfRange policy,
                                                        std::string label = "open-water table");

  Result<OpenWaterPoint> at(double advance_ratio) const override;
  double min_advance_ratio() const override { return kt_.front(); }
  double max_advance_ratio() const override { return kt_.back(); }
  std::string source() const override;

  OutOfRange policy() const { return policy_; }
  std::size_t size() const { return kt_.x().size(); }

 private:
  OpenWaterTable(Pchip kt, Pchip kq, OutOfRange policy, std::string label)
      : kt_(std::move(kt)), kq_(std::move(kq)), policy_(policy), label_(std::move(label)) {}

  Pchip kt_;
  Pchip kq_;
  OutOfRange policy_;
  std::string label_;
};

}  // namespace seaprop
