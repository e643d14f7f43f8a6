#include "engine/waves/spectral_quadrature.h"

#include <array>

namespace seaprop {
namespace {

// Nodes ±x_i and weights w_i of the 8-point Gauss–Legendre rule on [−1, 1]
// (Abramowitz & Stegun, Table 25.4).
constexpr std::array<double, 4> kNodes = {0.183434642495649804939, 0.525532409916328985818,
                                          0.796666477413626739592, 0.960289856497536231684};
constexpr std::array<double, 4> kWeights = {0.362683783378361982965, 0.313706645877887287338,
                                            0.222381034453374470544, 0.101228536290376259153};

}  // namespace

double gauss_legendre_integral(const std::function<double(double)>& f, double a, double b,
                               int panels) {
  if (panels < 1 || !(b > a)) return 0.0;
  const double width = (b - a) / panels;
  const double half = 0.5 * width;
  double total = 0.0;
  for (int p = 0; p < panels; ++p) {
    const double centre = a + (p + 0.5) * width;
    double panel = 0.0;
    for (std::size_t i = 0; i < kNodes.size(); ++i) {
      const double dx = half * kNodes[i];
      panel += kWeights[i] * (f(centre - dx) + f(centre + dx));
    }
    total += panel * half;
  }
  return total;
}

}  // namespace seaprop
