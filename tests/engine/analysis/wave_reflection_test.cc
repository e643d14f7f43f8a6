// Wave-record analysis (engine/analysis/wave_reflection.h) against signals
// built from known waves: the fitted frequency and harmonics of a Stokes-like
// record on uneven times, and Mansard & Funke's separation of an incident and
// a reflected wave of chosen amplitudes and phases.
#include "engine/analysis/wave_reflection.h"

#include <gtest/gtest.h>

#include <cmath>

#include "engine/common/constants.h"

namespace seaprop {
namespace {

TEST(WaveHarmonics, FitsFrequencyAndHarmonicsOnUnevenTimes) {
  const double omega0 = 4.95, omega = 1.012 * omega0;  // the record's frequency is 1.2 % off the nominal
  std::vector<double> t, eta;
  for (double time = 0; time < 20; time += 0.003 + 0.002 * std::sin(7.0 * time) * std::sin(7.0 * time))
    t.push_back(time), eta.push_back(0.002 + 0.0595 * std::cos(omega * time - 0.4) + 0.0044 * std::cos(2 * omega * time + 1.0));
  auto fit = fit_wave_harmonics(t, eta, omega0, 8.0, 15.0);
  ASSERT_TRUE(fit.is_ok()) << fit.status().message();
  EXPECT_NEAR(fit->omega_radps / omega, 1.0, 1e-6);
  EXPECT_NEAR(fit->first_amplitude_m, 0.0595, 1e-7);
  EXPECT_NEAR(fit->second_amplitude_m, 0.0044, 1e-7);
  EXPECT_NEAR(fit->mean_m, 0.002, 1e-7);
  EXPECT_EQ(fit->periods, static_cast<int>(std::floor(7.0 / (kTwoPi / omega0))));
  EXPECT_NEAR(fit->window_end_s - fit->window_start_s, fit->periods * kTwoPi / omega0, 1e-12);
  EXPECT_LT(fit->rms_residual_m, 1e-8);
}

TEST(WaveHarmonics, RefusesAWindowShorterThanTwoPeriods) {
  std::vector<double> t, eta;
  for (int i = 0; i < 1000; ++i) t.push_back(0.01 * i), eta.push_back(std::cos(5.0 * 0.01 * i));
  auto fit = fit_wave_harmonics(t, eta, 5.0, 8.0, 9.5);
  ASSERT_FALSE(fit.is_ok());
  EXPECT_NE(fit.status().message().find("fewer than 2 wave periods"), std::string::npos);
  std::vector<double> back = t;
  std::swap(back[10], back[11]);
  EXPECT_FALSE(fit_wave_harmonics(back, eta, 5.0, 0.0, 9.0).is_ok());
}

TEST(Reflection, SeparatesIncidentAndReflectedWaves) {
  const double k = kTwoPi / 2.515, omega = 4.95;
  const std::complex<double> incident = std::polar(0.058, 0.3), reflected = std::polar(0.0087, -1.1);  // Kr 0.15
  std::vector<double> x;
  std::vector<std::complex<double>> z;
  for (int g = 12; g <= 20; ++g) {
    const double xg = 2.515 * g / 8;
    // η(x, t) = Re[(A e^{−ikx} + B e^{ikx}) e^{iωt}], sampled and fitted as a gauge would be.
    std::vector<double> t, eta;
    for (int i = 0; i < 2000; ++i) {
      const double ti = 0.004 * i;
      t.push_back(ti);
      eta.push_back(std::real((incident * std::polar(1.0, -k * xg) + reflected * std::polar(1.0, k * xg)) *
                              std::polar(1.0, omega * ti)));
    }
    auto h = first_harmonic_at(t, eta, omega, 0.0, 8.0);
    ASSERT_TRUE(h.is_ok()) << h.status().message();
    x.push_back(xg);
    z.push_back(*h);
  }
  auto r = separate_incident_reflected(x, z, k);
  ASSERT_TRUE(r.is_ok()) << r.status().message();
  EXPECT_NEAR(r->incident_amplitude_m, 0.058, 1e-9);
  EXPECT_NEAR(r->reflected_amplitude_m, 0.0087, 1e-9);
  EXPECT_NEAR(r->reflection_coefficient, 0.15, 1e-7);
  EXPECT_LT(r->rms_misfit_m, 1e-9);
}

TEST(Reflection, RefusesGaugesThatCannotSeparate) {
  const double lambda = 2.0, k = kTwoPi / lambda;
  const std::vector<double> x = {0.0, 1.0, 2.0};  // λ/2 apart: e^{ikx} = ±1 = e^{−ikx}
  const std::vector<std::complex<double>> z = {1.0, -1.0, 1.0};
  auto r = separate_incident_reflected(x, z, k);
  ASSERT_FALSE(r.is_ok());
  EXPECT_NE(r.status().message().find("cannot separate"), std::string::npos);
  EXPECT_FALSE(separate_incident_reflected({0.0, 0.3}, {1.0, 1.0}, k).is_ok());  // two gauges: fewer than 3
}

}  // namespace
}  // namespace seaprop
