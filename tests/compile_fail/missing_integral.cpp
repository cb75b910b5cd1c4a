// expect: this analysis needs the integrand's exact integral
// SPDX-License-Identifier: MIT
// The error I_N − I needs I: a callable without one is refused.
#include <freqmc/freqmc.hpp>

int main() {
  const auto pattern = freqmc::patterns::regular_grid<1>(4);
  const auto f = freqmc::integrands::callable<1>([](const freqmc::Point<1>& x) { return x[0]; });
  return static_cast<int>(freqmc::integration_error(pattern, f));
}
