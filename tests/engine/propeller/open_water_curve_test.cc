// The two non-virtual helpers of OpenWaterCurve (thrust identity, η0) on
// analytic curves whose answers are known in closed form.
#include <cmath>
#include <functional>

#include <gtest/gtest.h>

#include "engine/common/constants.h"
#include "engine/propeller/open_water_curve.h"

namespace seaprop {
namespace {

// KT, KQ given as functions on [lo, hi]; at() fails outside, or at J in
// (fail_lo, fail_hi) to imitate a broken curve.
class AnalyticCurve final : public OpenWaterCurve {
 public:
  AnalyticCurve(std::function<double(double)> kt, std::function<double(double)> kq, double lo,
                double hi)
      : kt_(std::move(kt)), kq_(std::move(kq)), lo_(lo), hi_(hi) {}
  void fail_between(double a, double b) { fail_lo_ = a, fail_hi_ = b; }
  void store_grid() { read_thrust_identity_grid(); }

  Result<OpenWaterPoint> at(double j) const override {
    if (j < lo_ || j > hi_) return Status::out_of_range("analytic curve: J outside range");
    if (j > fail_lo_ && j < fail_hi_) return Status::internal("analytic curve: broken here");
    return OpenWaterPoint{kt_(j), kq_(j)};
  }
  double min_advance_ratio() const override { return lo_; }
  double max_advance_ratio() const override { return hi_; }
  std::string source() const override { return "analytic curve"; }

 private:
  std::function<double(double)> kt_, kq_;
  double lo_, hi_;
  double fail_lo_ = 1, fail_hi_ = 0;  // empty
};

TEST(OpenWaterCurve, ThrustIdentityInvertsALinearCurveExactly) {
  // KT = 0.5 − 0.5 J on [0, 1.2]: J(KT) = 1 − 2 KT.
  AnalyticCurve c([](double j) { return 0.5 - 0.5 * j; }, [](double) { return 0.05; }, 0, 1.2);
  for (double kt : {0.5, 0.37, 0.2, 0.0, -0.1}) {
    Result<double> j = c.advance_ratio_for_kt(kt);
    ASSERT_TRUE(j.is_ok()) << j.status().message();
    EXPECT_NEAR(*j, 1 - 2 * kt, 1e-12) << "kt = " << kt;
  }
}

TEST(OpenWaterCurve, ThrustIdentityOnANonMonotoneCurveReturnsTheLowestJCrossing) {
  // KT = 0.3 − (J − 0.3)² + 0.1 rises to 0.4 at J 0.3 then falls: KT = 0.35 is
  // reached at J = 0.3 ± sqrt(0.05); the search returns the lower root rather
  // than failing or landing between the two.
  AnalyticCurve c([](double j) { return 0.4 - (j - 0.3) * (j - 0.3); },
                  [](double) { return 0.05; }, 0, 1.0);
  Result<double> j = c.advance_ratio_for_kt(0.35);
  ASSERT_TRUE(j.is_ok()) << j.status().message();
  EXPECT_NEAR(*j, 0.3 - std::sqrt(0.05), 1e-12);
}

TEST(OpenWaterCurve, ThrustIdentityOutsideAttainableThrustNamesKtAndRange) {
  AnalyticCurve c([](double j) { return 0.5 - 0.5 * j; }, [](double) { return 0.05; }, 0, 1.0);
  Result<double> j = c.advance_ratio_for_kt(0.7);
  ASSERT_FALSE(j.is_ok());
  EXPECT_EQ(j.status().code(), StatusCode::kOutOfRange);
  EXPECT_NE(j.status().message().find("kt = 0.7"), std::string::npos) << j.status().message();
  EXPECT_NE(j.status().message().find("KT spans [0, 0.5]"), std::string::npos)
      << j.status().message();
  EXPECT_EQ(c.advance_ratio_for_kt(std::nan("")).status().code(), StatusCode::kInvalidArgument);
}

TEST(OpenWaterCurve, ThrustIdentityReportsACurveFailingInsideItsOwnRange) {
  AnalyticCurve c([](double j) { return 0.5 - 0.5 * j; }, [](double) { return 0.05; }, 0, 1.0);
  c.fail_between(0.4, 0.6);
  Result<double> j = c.advance_ratio_for_kt(0.1);
  ASSERT_FALSE(j.is_ok());
  EXPECT_EQ(j.status().code(), StatusCode::kInternal);
  EXPECT_NE(j.status().message().find("broken here"), std::string::npos);
}

TEST(OpenWaterCurve, EfficiencyIsJKtOver2PiKq) {
  // Thesis Eq. 46 in open water: η0 = J KT / (2π KQ). At J 0.6 with KT 0.2,
  // KQ 0.03: 0.6·0.2/(2π·0.03) = 0.636620.
  AnalyticCurve c([](double) { return 0.2; }, [](double) { return 0.03; }, 0, 1.0);
  Result<double> eta = c.efficiency(0.6);
  ASSERT_TRUE(eta.is_ok()) << eta.status().message();
  EXPECT_NEAR(*eta, 0.636620, 1e-6);
  EXPECT_EQ(c.efficiency(1.5).status().code(), StatusCode::kOutOfRange);
}

TEST(OpenWaterCurve, EfficiencyWithNonPositiveTorqueIsAnError) {
  AnalyticCurve c([](double) { return 0.01; }, [](double j) { return 0.02 - 0.04 * j; }, 0, 1.0);
  EXPECT_TRUE(c.efficiency(0.4).is_ok());
  for (double j : {0.5, 0.8}) {  // KQ = 0 and KQ < 0
    Result<double> eta = c.efficiency(j);
    ASSERT_FALSE(eta.is_ok());
    EXPECT_NE(eta.status().message().find("KQ must be > 0"), std::string::npos)
        << eta.status().message();
  }
}

// The thrust identity scans KT at a fixed grid; read once and stored, the
// grid gives the same bracket, so the same J bit for bit, and the same
// error for a KT out of reach, as evaluating the curve at every call.
TEST(OpenWaterCurve, StoredBracketingGridGivesTheSameAnswers) {
  auto kt = [](double j) { return 0.3 - (j - 0.3) * (j - 0.3) + 0.1 - 0.2 * j; };
  AnalyticCurve direct(kt, [](double) { return 0.05; }, 0, 1.2), stored(kt, [](double) { return 0.05; }, 0, 1.2);
  stored.store_grid();
  for (int i = -20; i <= 120; ++i) {
    const double target = 0.45 - 0.005 * i;
    Result<double> a = direct.advance_ratio_for_kt(target), b = stored.advance_ratio_for_kt(target);
    ASSERT_EQ(a.is_ok(), b.is_ok()) << target;
    if (a.is_ok()) {
      EXPECT_EQ(*a, *b) << target;
    } else {
      EXPECT_EQ(a.status().message(), b.status().message());
    }
  }
  // A grid point exactly on the curve's value (a zero residual) brackets at that point.
  const double at_grid = kt(1.2 * 100 / 400);
  EXPECT_EQ(*direct.advance_ratio_for_kt(at_grid), *stored.advance_ratio_for_kt(at_grid));
}

}  // namespace
}  // namespace seaprop
