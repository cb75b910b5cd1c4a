// SPDX-License-Identifier: MIT
// A consumer of freqmc::freqmc alone (no FFTW): the trapezoid rule of 8 points
// integrates cos(2π·3x) exactly, the spectral error says the same, and the expected
// power spectrum of independent points is flat at 1.
#include <freqmc/freqmc.hpp>

#include <cmath>
#include <cstdio>

int main() {
  using namespace freqmc;
  const auto grid = patterns::regular_grid<1>(8);
  const integrands::TrigonometricPolynomial<1> f(0.5, {{{3}, {0.25, 0.0}}});
  const double measured = integration_error(grid, f);
  const AliasingError spectral = aliasing_error(grid, f, FrequencyGrid<1>(16));
  // E P(k) of 64 independent points over 400 realizations: mean 1, standard error
  // 1/√400 = 0.05 at each k ≠ 0; 5 standard errors hold every k but for a chance of 10^-5.
  const ExpectedPower<1> power = expected_power(patterns::Poisson<1>{3}, 64, FrequencyGrid<1>(8), 0, 400);
  double worst = 0;
  for (std::size_t i = 0; i < power.grid().size(); ++i)
    if (power.grid().frequency(i)[0] != 0) worst = std::max(worst, std::abs(power.mean()[i] - 1.0));
  std::printf("measured %.3g, spectral %.3g, E P(k) within %.3f of 1\n", measured, spectral.value, worst);
  return std::abs(measured) < 1e-15 && std::abs(spectral.value) < 1e-15 && worst < 0.25 ? 0 : 1;
}
