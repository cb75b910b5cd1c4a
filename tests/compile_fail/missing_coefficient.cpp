// expect: this analysis needs the integrand's Fourier coefficients
// SPDX-License-Identifier: MIT
// A plain callable has no spectrum: aliasing_error must refuse it and say what to add.
#include <freqmc/freqmc.hpp>

int main() {
  const auto pattern = freqmc::patterns::regular_grid<1>(4);
  const auto f = freqmc::integrands::callable<1>([](const freqmc::Point<1>& x) { return x[0]; }, 0.5);
  return static_cast<int>(freqmc::aliasing_error(pattern, f, freqmc::FrequencyGrid<1>(2)).value);
}
