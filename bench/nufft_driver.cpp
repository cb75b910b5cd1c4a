// SPDX-License-Identifier: MIT
// The freqmc side of bench/compare_nufft.py: reads points and weights from a file,
// computes Ŝ(k) = Σ_i w_i e^{−2πi k·x_i} for ‖k‖∞ ≤ K, times it, and writes the result.
//
//   nufft_driver time DIM POINTS_FILE K TOL REPS OUT_FILE
//       POINTS_FILE: N·DIM doubles (point-major, in [0,1)) then N weights, raw float64.
//       Prints a JSON line {"one_shot_ms": median, "reused_ms": median, "width": W, ...};
//       OUT_FILE gets the (2K+1)^DIM complex values, axis 0 fastest.
//   nufft_driver reference DIM POINTS_FILE FREQS_FILE OUT_FILE
//       FREQS_FILE: M·DIM int64 frequencies; OUT_FILE gets the exact Ŝ at each
//       (direct evaluator, ~1e-17·Σ|w_i|), and Σ|w_i| last.
#include <freqmc/fft.hpp>
#include <freqmc/freqmc.hpp>
#include <freqmc/spectrum/fast.hpp>

#include <algorithm>
#include <chrono>
#include <complex>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>
#include <vector>

#if defined(_OPENMP)
#include <omp.h>
#endif

using namespace freqmc;

namespace {

std::vector<double> read_doubles(const std::string& path) {
  std::ifstream in(path, std::ios::binary | std::ios::ate);
  if (!in) throw std::runtime_error("cannot read " + path);
  const auto bytes = static_cast<std::size_t>(in.tellg());
  std::vector<double> data(bytes / sizeof(double));
  in.seekg(0);
  in.read(reinterpret_cast<char*>(data.data()), static_cast<std::streamsize>(bytes));
  return data;
}

template <int Dim>
int run(char** argv) {
  const std::string mode = argv[1];
  const std::vector<double> data = read_doubles(argv[3]);
  const std::size_t n = data.size() / (Dim + 1);
  const SamplingPatternView<Dim> pattern(data.data(), n, PointLayout::by_point, data.data() + n * Dim);
  if (mode == "reference") {
    std::ifstream fin(argv[4], std::ios::binary | std::ios::ate);
    const auto count = static_cast<std::size_t>(fin.tellg()) / (sizeof(std::int64_t) * Dim);
    std::vector<std::int64_t> raw(count * Dim);
    fin.seekg(0);
    fin.read(reinterpret_cast<char*>(raw.data()), static_cast<std::streamsize>(raw.size() * sizeof(std::int64_t)));
    std::vector<Frequency<Dim>> ks(count);
    for (std::size_t m = 0; m < count; ++m)
      for (int j = 0; j < Dim; ++j) ks[m][j] = raw[m * Dim + static_cast<std::size_t>(j)];
    const Eigen::VectorXcd s = direct_spectrum(pattern, FrequencyList<Dim>(ks));
    double mass = 0.0;
    for (std::size_t i = 0; i < n; ++i) mass += std::abs(pattern.weight(i));
    std::ofstream out(argv[5], std::ios::binary);
    out.write(reinterpret_cast<const char*>(s.data()), static_cast<std::streamsize>(count * sizeof(std::complex<double>)));
    out.write(reinterpret_cast<const char*>(&mass), sizeof mass);
    return 0;
  }
  const FrequencyGrid<Dim> grid(std::atoll(argv[4]));
  const double tol = std::atof(argv[5]);
  const int reps = std::atoi(argv[6]);
  using clock = std::chrono::steady_clock;
  // Cold: every plan made anew (FFTW's too); one-shot: fast_spectrum() called again and
  // again, as a user would (its plans are cached, as FFTW caches its own); reused: a plan
  // held by the caller.
  std::vector<double> cold, one_shot, reused;
  Spectrum<Dim> result(grid);
  for (int r = 0; r < reps; ++r) {
    fftw::clear_plan_cache();
    const auto t0 = clock::now();
    result = FastSpectrum<Dim>(grid, tol, n)(pattern);
    cold.push_back(std::chrono::duration<double, std::milli>(clock::now() - t0).count());
  }
  for (int r = 0; r < reps; ++r) {
    const auto t0 = clock::now();
    result = fast_spectrum(pattern, grid, tol);
    one_shot.push_back(std::chrono::duration<double, std::milli>(clock::now() - t0).count());
  }
  const FastSpectrum<Dim> plan(grid, tol, n);
  for (int r = 0; r < reps; ++r) {
    const auto t0 = clock::now();
    result = plan(pattern);
    reused.push_back(std::chrono::duration<double, std::milli>(clock::now() - t0).count());
  }
  auto median = [](std::vector<double> v) {
    std::sort(v.begin(), v.end());
    return v[v.size() / 2];
  };
  std::ofstream out(argv[7], std::ios::binary);
  out.write(reinterpret_cast<const char*>(result.data()), static_cast<std::streamsize>(result.size() * sizeof(std::complex<double>)));
  int threads = 1;
#if defined(_OPENMP)
  threads = omp_get_max_threads();
#endif
  std::printf("{\"cold_ms\": %.3f, \"one_shot_ms\": %.3f, \"reused_ms\": %.3f, \"width\": %d, \"upsampling\": %.2f, "
              "\"bound\": %.3e, \"threads\": %d}\n",
              median(cold), median(one_shot), median(reused), plan.width(), plan.upsampling(), plan.error_bound(),
              threads);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    if (argc < 6) {
      std::fprintf(stderr, "usage: nufft_driver time DIM POINTS K TOL REPS OUT | reference DIM POINTS FREQS OUT\n");
      return 2;
    }
    switch (std::atoi(argv[2])) {
      case 1: return run<1>(argv);
      case 2: return run<2>(argv);
      case 3: return run<3>(argv);
      default: std::fprintf(stderr, "DIM must be 1, 2 or 3\n"); return 2;
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "nufft_driver: %s\n", e.what());
    return 1;
  }
}
