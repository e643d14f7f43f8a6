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

}  // namespace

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
  const std::optional<RootBracket> bracket = find_sign_change(residual, j_lo, j_hi, kThrustIdentityScanIntervals);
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
