#include <freqmc/freqmc.hpp>
#include <cstdio>

int main() {
  using namespace freqmc;
  // 16 × 16 jittered points, realization 0 of seed 7: a reproducible draw.
  const SamplingPattern<2> pattern = patterns::Jittered<2>{7}(256, 0);
  const integrands::Gaussian<2> f = integrands::Gaussian<2>::isotropic(Point<2>(0.5, 0.5), 0.1);

  const double measured = integration_error(pattern, f);  // Σ w_i f(x_i) − I
  const AliasingError e = aliasing_error(pattern, f, FrequencyGrid<2>(32));
  std::printf("measured %.6e, from the spectra %.6e ± %.1e\n", measured, e.value, *e.truncation_bound);

  const Spectrum<2> S = direct_spectrum(pattern, FrequencyGrid<2>(64));  // exact Ŝ(k), ‖k‖∞ ≤ 64
  std::printf("|S(1, 0)|² = %.3e\n", std::norm(S({1, 0})));
}
