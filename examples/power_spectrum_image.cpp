// SPDX-License-Identifier: MIT
// The picture people look at first: the expected power spectrum of a sampler as a
// heat map (log scale), with its radial profile, for Poisson, jittered and regular +
// random shift patterns of N = 1024 points, averaged over 64 realizations.
//
//   power_spectrum_image [output directory]
// writes <name>_power.png (2K+1 pixels square, DC at the center), <name>_power.csv and
// <name>_radial.csv for each pattern. PNG by stb_image_write (Debian's libstb-dev).
#include <freqmc/analysis/power.hpp>
#include <freqmc/freqmc.hpp>

#define STB_IMAGE_WRITE_IMPLEMENTATION
#include <stb_image_write.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

using namespace freqmc;

namespace {

/// A perceptually ordered dark-blue → yellow ramp at t ∈ [0, 1].
std::array<unsigned char, 3> color(double t) {
  t = std::clamp(t, 0.0, 1.0);
  const double r = std::clamp(1.6 * t - 0.3, 0.0, 1.0), g = std::clamp(1.4 * t - 0.1, 0.0, 1.0) * 0.95,
               b = std::clamp(0.55 + 0.6 * std::sin(3.14159 * (t + 0.1)) - 0.7 * t, 0.0, 1.0);
  return {static_cast<unsigned char>(255 * r), static_cast<unsigned char>(255 * g), static_cast<unsigned char>(255 * b)};
}

/// log10 P mapped from [−2, 1] (0.01× to 10× white noise) onto the ramp; DC shown at 1.
void write_png(const std::string& path, const PowerSpectrum<2>& p) {
  const auto K = p.grid().bound();
  const int side = static_cast<int>(2 * K + 1);
  std::vector<unsigned char> rgb(static_cast<std::size_t>(side) * side * 3);
  for (int y = 0; y < side; ++y)
    for (int x = 0; x < side; ++x) {
      const Frequency<2> k{x - K, K - y};  // k_1 upward
      const double v = max_norm<2>(k) == 0 ? 1.0 : p(k);
      const auto c = color((std::log10(std::max(v, 1e-300)) + 2.0) / 3.0);
      std::copy(c.begin(), c.end(), rgb.begin() + 3 * (static_cast<std::size_t>(y) * side + x));
    }
  if (stbi_write_png(path.c_str(), side, side, 3, rgb.data(), side * 3) == 0) std::fprintf(stderr, "could not write %s\n", path.c_str());
}

template <class Generator>
void analyse(const std::string& dir, const std::string& name, const Generator& generator) {
  const FrequencyGrid<2> grid(96);
  const ExpectedPower<2> e = expected_power(generator, 1024, grid, 0, 64, 1e-9);
  const PowerSpectrum<2> mean = e.mean();
  write_png(dir + "/" + name + "_power.png", mean);
  std::ofstream grid_csv(dir + "/" + name + "_power.csv"), radial_csv(dir + "/" + name + "_radial.csv");
  write_csv(grid_csv, mean);
  const RadialProfile r = radial_average(mean);
  write_csv(radial_csv, r);
  std::printf("%-24s radial mean at |k| = 2, 16, 32, 64: %.3f %.3f %.3f %.3f\n", name.c_str(), r.mean[2], r.mean[16],
              r.mean[32], r.mean[64]);
}

}  // namespace

int main(int argc, char** argv) {
  const std::string dir = argc > 1 ? argv[1] : ".";
  analyse(dir, "poisson", patterns::Poisson<2>{1});
  analyse(dir, "jittered", patterns::Jittered<2>{1});
  analyse(dir, "regular_shifted", patterns::CranleyPatterson<patterns::Regular<2>>{{}, 1});
  std::printf("wrote %s/{poisson,jittered,regular_shifted}_{power.png,power.csv,radial.csv}\n", dir.c_str());
}
