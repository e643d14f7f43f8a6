// seapropPropellerCurves.H — the propeller's open-water table and Goldstein
// load shape, header-only and C++11-clean so that the OpenFOAM plugin
// (compiled with the v1912 flags) evaluates exactly what the built-in engine
// evaluates.
//
// It reproduces, operation for operation:
//   engine/common/pchip.cc               (Fritsch–Carlson PCHIP, Fritsch–Butland slopes)
//   engine/propeller/open_water_table.cc (KT, KQ by PCHIP; outside the measured
//                                         range: error, or linear along the end tangent)
//   engine/propeller/goldstein_distribution.cc (thesis Eqs. 41–43)
// openfoam/tests/propeller_curves_consistency_test.cc pins that equality
// against the engine's own sources. Until the engine includes this header
// itself (it cannot be edited in this change), the two are kept equal by that
// test, not by sharing.
//
// No OpenFOAM and no seaprop types: errors are reported by return value
// (OpenWaterTable::validate, OpenWaterTable::inRange) so each caller raises
// them its own way (FatalIOError in the plugin, Status in the engine).
#ifndef seapropPropellerCurves_H
#define seapropPropellerCurves_H

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <sstream>
#include <string>
#include <vector>

namespace seaprop
{
namespace curves
{

// Monotone piecewise-cubic Hermite interpolant through (x_i, y_i), x strictly
// increasing, at least 2 points (validated by the caller). Outside [x0, xN]
// operator() and derivative() clamp, as engine/common/pchip.cc does.
class Pchip
{
public:
    Pchip() {}

    Pchip(const std::vector<double>& x, const std::vector<double>& y)
    :
        x_(x), y_(y), slope_(x.size(), 0.0)
    {
        const std::size_t n = x_.size();
        std::vector<double> h(n - 1), delta(n - 1);
        for (std::size_t i = 0; i + 1 < n; ++i)
        {
            h[i] = x_[i + 1] - x_[i];
            delta[i] = (y_[i + 1] - y_[i])/h[i];
        }
        if (n == 2)
        {
            slope_[0] = slope_[1] = delta[0];
            return;
        }
        for (std::size_t i = 1; i + 1 < n; ++i)
        {
            if (delta[i - 1]*delta[i] <= 0) continue;  // local extremum: flat
            const double w1 = 2*h[i] + h[i - 1];
            const double w2 = h[i] + 2*h[i - 1];
            slope_[i] = (w1 + w2)/(w1/delta[i - 1] + w2/delta[i]);
        }
        slope_[0] = endSlope(h[0], h[1], delta[0], delta[1]);
        slope_[n - 1] = endSlope(h[n - 2], h[n - 3], delta[n - 2], delta[n - 3]);
    }

    double operator()(double x) const
    {
        x = clamp(x);
        const std::size_t i = interval(x);
        const double h = x_[i + 1] - x_[i];
        const double s = (x - x_[i])/h;
        const double h00 = (1 + 2*s)*(1 - s)*(1 - s);
        const double h10 = s*(1 - s)*(1 - s);
        const double h01 = s*s*(3 - 2*s);
        const double h11 = s*s*(s - 1);
        return h00*y_[i] + h10*h*slope_[i] + h01*y_[i + 1] + h11*h*slope_[i + 1];
    }

    double derivative(double x) const
    {
        x = clamp(x);
        const std::size_t i = interval(x);
        const double h = x_[i + 1] - x_[i];
        const double s = (x - x_[i])/h;
        const double d00 = 6*s*s - 6*s;
        const double d10 = 3*s*s - 4*s + 1;
        const double d01 = -6*s*s + 6*s;
        const double d11 = 3*s*s - 2*s;
        return (d00*y_[i] + d01*y_[i + 1])/h + d10*slope_[i] + d11*slope_[i + 1];
    }

    double front() const { return x_.front(); }
    double back() const { return x_.back(); }

private:
    // Three-point non-centred end slope, limited so that the end interval
    // keeps the data's monotonicity (Fritsch & Carlson; SciPy).
    static double endSlope(double h0, double h1, double d0, double d1)
    {
        const double s = ((2*h0 + h1)*d0 - h0*d1)/(h0 + h1);
        if (std::signbit(s) != std::signbit(d0) || d0 == 0) return 0.0;
        if (std::signbit(d0) != std::signbit(d1) && std::abs(s) > std::abs(3*d0))
        {
            return 3*d0;
        }
        return s;
    }

    double clamp(double x) const
    {
        return std::min(std::max(x, x_.front()), x_.back());
    }

    std::size_t interval(double x) const
    {
        std::vector<double>::const_iterator it =
            std::upper_bound(x_.begin(), x_.end(), x);
        std::size_t i = it == x_.begin()
            ? 0 : static_cast<std::size_t>(it - x_.begin()) - 1;
        return std::min(i, x_.size() - 2);
    }

    std::vector<double> x_, y_, slope_;
};


// KT(J), KQ(J) of thesis Eqs. 38–40 from measured points.
class OpenWaterTable
{
public:
    enum OutOfRange { error, linear };

    struct Point
    {
        double kt;
        double kq;
        double dktdJ;  // slope of the interpolant (end tangent outside the range)
        double dkqdJ;
    };

    OpenWaterTable() : policy_(error) {}

    // The same rules as engine/propeller/open_water_table.cc: equal lengths,
    // >= 4 points, finite values, J strictly increasing from >= 0, KQ > 0
    // where KT > 0. Returns "" when valid, else the reason (naming the column
    // and index).
    static std::string validate
    (
        const std::vector<double>& j,
        const std::vector<double>& kt,
        const std::vector<double>& kq
    )
    {
        std::ostringstream msg;
        if (kt.size() != j.size() || kq.size() != j.size())
        {
            msg << "J, KT and KQ must have the same length, got " << j.size()
                << ", " << kt.size() << ", " << kq.size();
            return msg.str();
        }
        if (j.size() < 4)
        {
            msg << "needs at least 4 points, got " << j.size();
            return msg.str();
        }
        for (std::size_t i = 0; i < j.size(); ++i)
        {
            if (!std::isfinite(j[i]) || !std::isfinite(kt[i]) || !std::isfinite(kq[i]))
            {
                msg << "row " << i << ": values must be finite";
                return msg.str();
            }
            if (i == 0 && j[0] < 0)
            {
                msg << "J[0] must be >= 0, got " << j[0];
                return msg.str();
            }
            if (i > 0 && !(j[i] > j[i - 1]))
            {
                msg << "J[" << i << "] must be strictly increasing, got " << j[i]
                    << " after " << j[i - 1];
                return msg.str();
            }
            if (kt[i] > 0 && !(kq[i] > 0))
            {
                msg << "KQ[" << i << "] must be > 0 where KT > 0 (KT = " << kt[i]
                    << " at J = " << j[i] << "), got " << kq[i];
                return msg.str();
            }
        }
        return std::string();
    }

    // Preconditions: validate(j, kt, kq) returned "".
    OpenWaterTable
    (
        const std::vector<double>& j,
        const std::vector<double>& kt,
        const std::vector<double>& kq,
        OutOfRange policy
    )
    :
        kt_(j, kt), kq_(j, kq), policy_(policy)
    {}

    double minJ() const { return kt_.front(); }
    double maxJ() const { return kt_.back(); }
    OutOfRange policy() const { return policy_; }

    // True where at() may be called: inside the measured range, or anywhere
    // finite under the linear policy.
    bool inRange(double J) const
    {
        if (!std::isfinite(J)) return false;
        return policy_ == linear || (J >= minJ() && J <= maxJ());
    }

    // Precondition: inRange(J).
    Point at(double J) const
    {
        Point p;
        if (J >= minJ() && J <= maxJ())
        {
            p.kt = kt_(J);
            p.kq = kq_(J);
        }
        else
        {
            // engine: extrapolate_linear, along the end tangent
            const double edge = J < minJ() ? minJ() : maxJ();
            p.kt = kt_(edge) + kt_.derivative(edge)*(J - edge);
            p.kq = kq_(edge) + kq_.derivative(edge)*(J - edge);
        }
        p.dktdJ = kt_.derivative(J);
        p.dkqdJ = kq_.derivative(J);
        return p;
    }

private:
    Pchip kt_;
    Pchip kq_;
    OutOfRange policy_;
};


// Goldstein optimum load shape, thesis Eqs. 41–43 (zero outside the blades):
//   r'          = (|R| - r_h)/(r - r_h)                         (Eq. 43)
//   F_axial      = r' sqrt(1 - r')                              (Eq. 41)
//   F_tangential = r' sqrt(1 - r')/(r'(1 - r_h') + r_h')         (Eq. 42)
// with r_h' = r_h/r, as Algorithm 1 line 12 and the engine write Eq. 42.
struct GoldsteinWeights
{
    double axial;
    double tangential;
};

inline GoldsteinWeights goldsteinWeights
(
    double radius,
    double propellerRadius,
    double hubRadius
)
{
    GoldsteinWeights w = {0, 0};
    if (radius < hubRadius || radius > propellerRadius) return w;
    const double rScaled = (radius - hubRadius)/(propellerRadius - hubRadius);
    const double hubRatio = hubRadius/propellerRadius;
    w.axial = rScaled*std::sqrt(1.0 - rScaled);
    w.tangential = w.axial/(rScaled*(1.0 - hubRatio) + hubRatio);
    return w;
}

} // End namespace curves
} // End namespace seaprop

#endif
