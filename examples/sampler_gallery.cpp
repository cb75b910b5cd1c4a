// SPDX-License-Identifier: MIT
// Every sampler at a glance: for each pattern generator, at N = 1024 and 4096, the
// point plot of realization 0 and the expected power spectrum over 32 realizations
// (heat map and radial profile), the pictures by which samplers are compared.
//
//   sampler_gallery [output directory]
// writes, for each <sampler> and N: <sampler>_<N>_points.{png,csv},
// <sampler>_<N>_power.png (|k|∞ ≤ 2√N, DC at the center, log scale from 0.01× to
// 10× white noise) and <sampler>_<N>_radial.csv; and prints one line per sampler with
// the mean power in the low-frequency disk |k| < √N/4 (white noise: 1).
#include <freqmc/fft.hpp>
#include <freqmc/analysis/power.hpp>
#include <freqmc/freqmc.hpp>
#include <freqmc/patterns/blue_noise.hpp>
#include <freqmc/patterns/halton.hpp>
#include <freqmc/patterns/lattice.hpp>
#include <freqmc/patterns/multi_jittered.hpp>
#include <freqmc/patterns/pmj.hpp>
#include <freqmc/patterns/sobol.hpp>

#include "images.hpp"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <string>

using namespace freqmc;

namespace {

template <class Generator>
void show(const std::string& dir, const std::string& name, const Generator& generator) {
  std::printf("%-26s", name.c_str());
  for (const std::size_t N : {std::size_t{1024}, std::size_t{4096}}) {
    const std::string stem = dir + "/" + name + "_" + std::to_string(N);
    const auto pattern = generator(N, 0);
    examples::write_points_png(stem + "_points.png", pattern);
    std::ofstream points(stem + "_points.csv");
    points << "x,y\n";
    points.precision(17);
    for (std::size_t i = 0; i < pattern.size(); ++i) points << pattern.point(i)(0) << ',' << pattern.point(i)(1) << '\n';

    const auto K = static_cast<std::int64_t>(2 * std::sqrt(static_cast<double>(N)));
    const PowerSpectrum<2> mean = expected_power(generator, N, FrequencyGrid<2>(K), 0, 32, 1e-9).mean();
    examples::write_power_png(stem + "_power.png", mean);
    const RadialProfile radial = radial_average(mean);
    std::ofstream radial_csv(stem + "_radial.csv");
    write_csv(radial_csv, radial);
    // Mean power over the rings inside |k| < √N/4, weighted by their counts.
    double sum = 0, count = 0;
    for (std::size_t r = 1; r < radial.mean.size() && static_cast<double>(r) < std::sqrt(static_cast<double>(N)) / 4; ++r) {
      if (radial.count[r] == 0) continue;
      sum += radial.mean[r] * static_cast<double>(radial.count[r]);
      count += static_cast<double>(radial.count[r]);
    }
    std::printf("   N = %4zu: low-frequency power %.3g", N, sum / count);
  }
  std::printf("\n");
}

}  // namespace

int main(int argc, char** argv) {
  const std::string dir = argc > 1 ? argv[1] : ".";
  show(dir, "independent", patterns::Poisson<2>{1});
  show(dir, "jittered", patterns::Jittered<2>{1});
  show(dir, "sobol_owen", patterns::Sobol<2>{1, patterns::SobolRandomization::owen});
  show(dir, "sobol_owen_fast", patterns::Sobol<2>{1, patterns::SobolRandomization::owen_fast});
  show(dir, "sobol_digital_shift", patterns::Sobol<2>{1, patterns::SobolRandomization::digital_shift});
  show(dir, "halton_owen", patterns::Halton<2>{1});
  show(dir, "halton_permutation", patterns::Halton<2>{1, patterns::HaltonRandomization::permutation});
  show(dir, "korobov_shifted", patterns::Korobov<2>{1, true});
  show(dir, "lattice_sequence_shifted", patterns::LatticeSequence<2>{1, true});
  show(dir, "multi_jittered", patterns::MultiJittered{1});
  show(dir, "correlated_multi_jittered", patterns::CorrelatedMultiJittered{1});
  show(dir, "pmj", patterns::Pmj<2>{1});
  show(dir, "pmj02", patterns::Pmj02<2>{1});
  show(dir, "poisson_disk", patterns::PoissonDisk<2>{1});
  show(dir, "best_candidate", patterns::BestCandidate<2>{1});
  std::printf("wrote %s/<sampler>_<N>_{points.png,points.csv,power.png,radial.csv}\n", dir.c_str());
}
