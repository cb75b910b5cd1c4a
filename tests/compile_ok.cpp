// SPDX-License-Identifier: MIT
// The correct counterpart of compile_fail/: an integrand with coefficients.
#include <freqmc/freqmc.hpp>

int main() {
  const auto pattern = freqmc::patterns::regular_grid<1>(4);
  const freqmc::integrands::TrigonometricPolynomial<1> f(1.0, {});
  return freqmc::aliasing_error(pattern, f, freqmc::FrequencyGrid<1>(2)).value == 0.0 ? 0 : 1;
}
