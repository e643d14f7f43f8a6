#include "engine/propeller/open_water_curve.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "engine/common/bracketed_root.h"
#include "engine/common/constants.h"

namespace seaprop {
namespace {

// Grid used to bracket the thrust identity. KT(J) is smooth and, over the
// useful range, monotone; 400 intervals resolve any non-monotone excursion
// of a measured table or a B-series polynomial far below its point spacing.
constexpr int kThrustIdentityScanIntervals = 400;
// Target accuracy in J; far below any physical resolution, so the round trip
// J → KT → J is exact to plotting and statistics precision.
constexpr double kAdvanceRatioTolerance = 1e-13;
// A kt this close to the KT at an end of the range is that end point (the
// caller's kt was typically computed from that very end value).
constexpr double kEndKtTolerance = 1e-12;

// The grid of find_sign_change (bracketed_root.cc), point i.
double grid_point(double lo, double hi, int i) {
  return i == kThrustIdentityScanIntervals ? hi : lo + (hi - lo) * i / kThrustIdentityScanIntervals;
}

// find_sign_change over the stored KT values: the same comparisons on the
// same residuals KT_i − kt, so the same bracket.
std::optional<RootBracket> scan_stored_grid(const std::vector<double>& grid_kt, double kt, double lo, double hi,
                                            double& kt_min, double& kt_max) {
  if (!(lo <= hi)) return std::nullopt;
  double f_prev = 0;
  for (int i = 0; i <= kThrustIdentityScanIntervals; ++i) {
    kt_min = std::min(kt_min, grid_kt[i]);
    kt_max = std::max(kt_max, grid_kt[i]);
    const double fx = grid_kt[i] - kt;
    const double x = grid_point(lo, hi, i);
    if (fx == 0) return RootBracket{x, x};
    if (i > 0 && ((f_prev < 0 && fx > 0) || (f_prev > 0 && fx < 0))) return RootBracket{grid_point(lo, hi, i - 1), x};
    f_prev = fx;
  }
  return std::nullopt;
}

}  // namespace

void OpenWaterCurve::read_thrust_identity_grid() {
  const double lo = min_advance_ratio(), hi = max_advance_ratio();
  std::vector<double> values;
  for (int i = 0; i <= kThrustIdentityScanIntervals; ++i) {
    Result<OpenWaterPoint> p = at(grid_point(lo, hi, i));
    if (!p.is_ok()) return;  // a failure inside the range: left to the per-call path, which reports it
    values.push_back(p->kt);
  }
  grid_kt_ = std::move(values);
}

Result<double> OpenWaterCurve::advance_ratio_for_kt(double kt) const {
  if (!std::isfinite(kt)) {
    std::ostringstream msg;
    msg << "thrust coefficient kt: must be finite, got " << kt;
    return Status::invalid_argument(msg.str());
  }
  const double j_lo = min_advance_ratio();
  const double j_hi = max_advance_ratio();
  // The curve is evaluated only inside its own range, where at() cannot fail;
  // a failure there is recorded and reported instead of being folded into
  // the root search.
  Status failure;
  double kt_min = std::numeric_limits<double>::infinity();
  double kt_max = -kt_min;
  auto residual = [&](double j) {
    Result<OpenWaterPoint> p = at(j);
    if (!p.is_ok()) {
      if (failure.is_ok()) failure = p.status();
      return std::numeric_limits<double>::quiet_NaN();
    }
    kt_min = std::min(kt_min, p->kt);
    kt_max = std::max(kt_max, p->kt);
    return p->kt - kt;
  };
  const std::optional<RootBracket> bracket = grid_kt_.empty()
                                                 ? find_sign_change(residual, j_lo, j_hi, kThrustIdentityScanIntervals)
                                                 : scan_stored_grid(grid_kt_, kt, j_lo, j_hi, kt_min, kt_max);
  if (!failure.is_ok()) {
    return Status::internal("thrust identity on " + source() + ": " + failure.message());
  }
  if (!bracket) {
    for (double j_end : {j_lo, j_hi}) {
      if (std::abs(residual(j_end)) <= kEndKtTolerance && failure.is_ok()) return j_end;
    }
    std::ostringstream msg;
    msg << "thrust coefficient kt = " << kt << ": not attainable by " << source()
        << " (KT spans [" << kt_min << ", " << kt_max << "] for J in [" << j_lo << ", " << j_hi
        << "])";
    return Status::out_of_range(msg.str());
  }
  const double j = brent_root(residual, *bracket, kAdvanceRatioTolerance);
  if (!failure.is_ok()) {
    return Status::internal("thrust identity on " + source() + ": " + failure.message());
  }
  return j;
}

Result<double> OpenWaterCurve::efficiency(double advance_ratio) const {
  ASSIGN_OR_RETURN(auto p, at(advance_ratio));
  if (!(p.kq > 0)) {
    std::ostringstream msg;
    msg << "open-water efficiency at J = " << advance_ratio << ": KQ must be > 0, got " << p.kq
        << " (" << source() << ")";
    return Status::out_of_range(msg.str());
  }
  // η0 = J KT / (2π KQ) (thesis Eq. 46 with open-water KT, KQ).
  return advance_ratio * p.kt / (kTwoPi * p.kq);
}

}  // namespace seaprop
