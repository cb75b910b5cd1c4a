// SPDX-License-Identifier: MIT
// A consumer of freqmc::fftw: the FFT module's spectrum to a tolerance agrees with the
// exact one to within that tolerance times Σ|w_i| = 1.
#include <freqmc/fft.hpp>

#include <cmath>
#include <cstdio>

int main() {
  using namespace freqmc;
  const auto pattern = patterns::Poisson<2>{5}(20000);
  const FrequencyGrid<2> grid(64);
  const Spectrum<2> fast = spectrum(pattern, grid, 1e-9), exact = direct_spectrum(pattern, grid);
  double worst = 0;
  for (std::size_t i = 0; i < grid.size(); ++i) worst = std::max(worst, std::abs(fast[i] - exact[i]));
  std::printf("fast spectrum within %.3g of the exact one (tolerance 1e-9)\n", worst);
  return worst <= 1e-9 ? 0 : 1;
}
