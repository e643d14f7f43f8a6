// Open-water characteristics KT(J), KQ(J) of a propeller (thesis Eqs. 38–40).
//
// Implementations: OpenWaterTable (PCHIP through measured points, with an
// explicit out-of-range policy) and BSeriesOpenWater (Wageningen polynomials
// with the Reynolds correction).
#pragma once

#include <string>
#include <vector>

#include "engine/common/status.h"

namespace seaprop {

struct OpenWaterPoint {
  double kt = 0;
  double kq = 0;
};

class OpenWaterCurve {
 public:
  virtual ~OpenWaterCurve() = default;
  // KT and KQ at advance ratio J. Outside the valid range: an OutOfRange
  // error naming J and the range, unless the curve's policy extrapolates.
  virtual Result<OpenWaterPoint> at(double advance_ratio) const = 0;
  // The range over which the curve is defined (data or polynomial validity).
  virtual double min_advance_ratio() const = 0;
  virtual double max_advance_ratio() const = 0;
  virtual std::string source() const = 0;

  // Thrust identity: the J at which KT(J) = kt, searched over the curve's
  // range by bracketing and bisection/secant (KT is monotone decreasing over
  // the useful range). Error when kt is outside the attainable KT values.
  Result<double> advance_ratio_for_kt(double kt) const;
  // Open-water efficiency η0 = J KT / (2π KQ).
  Result<double> efficiency(double advance_ratio) const;

 protected:
  // Reads KT once at the bracketing grid of advance_ratio_for_kt (which
  // depends on the curve only), so that the thrust identity, solved at every
  // sample of a summary's window, scans stored values instead of ~300
  // evaluations per sample; the results are the same bits. Implementations
  // call it when they are complete (their create()); without it the grid is
  // evaluated per call.
  void read_thrust_identity_grid();

 private:
  std::vector<double> grid_kt_;  // KT at the grid's 401 points; empty: not read
};

}  // namespace seaprop
