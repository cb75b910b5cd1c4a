// SPDX-License-Identifier: MIT
// The picture people look at first: the expected power spectrum of a sampler as a
// heat map (log scale), with its radial profile, for Poisson, jittered and regular +
// random shift patterns of N = 1024 points, averaged over 64 realizations.
//
//   power_spectrum_image [output directory]
// writes <name>_power.png (2K+1 pixels square, DC at the center), <name>_power.csv and
// <name>_radial.csv for each pattern. PNG by stb_image_write (Debian's libstb-dev).
#include <freqmc/fft.hpp>
#include <freqmc/analysis/power.hpp>
#include <freqmc/freqmc.hpp>

#include "images.hpp"

#include <cstdio>
#include <fstream>
#include <string>

using namespace freqmc;

namespace {

template <class Generator>
void analyse(const std::string& dir, const std::string& name, const Generator& generator) {
  const FrequencyGrid<2> grid(96);
  const ExpectedPower<2> e = expected_power(generator, 1024, grid, 0, 64, 1e-9);
  const PowerSpectrum<2> mean = e.mean();
  examples::write_power_png(dir + "/" + name + "_power.png", mean);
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
