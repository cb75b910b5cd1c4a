// SPDX-License-Identifier: MIT
// A consumer of freqmc: the trapezoid rule of 8 points integrates cos(2π·3x)
// exactly, and the spectral error says the same.
#include <freqmc/freqmc.hpp>

#include <cmath>
#include <cstdio>

int main() {
  using namespace freqmc;
  const auto grid = patterns::regular<1>(8);
  const integrands::TrigonometricPolynomial<1> f(0.5, {{{3}, {0.25, 0.0}}});
  const double measured = integration_error(grid, f);
  const AliasingError spectral = aliasing_error(grid, f, FrequencyGrid<1>(16));
  std::printf("measured %.3g, spectral %.3g\n", measured, spectral.value);
  return std::abs(measured) < 1e-15 && std::abs(spectral.value) < 1e-15 ? 0 : 1;
}
