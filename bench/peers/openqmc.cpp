// SPDX-License-Identifier: MIT
// freqmc's Owen-scrambled Sobol' query against OpenQMC's (github.com/
// AcademySoftwareFoundation/openqmc, header-only, Apache-2.0), in one binary and the
// same renderer loop: 64 × 64 pixels, 16 samples, 8 dimensions. Built only when
// FREQMC_OPENQMC_DIR names OpenQMC's source tree (bench/compare_samplers.sh fetches it),
// twice: for this CPU (-march=native) and for generic x86-64 (no -march). Nothing of it
// is part of freqmc.
//   *_values          one value per call, dimension innermost (freqmc's value())
//   freqmc_fill       each pixel's 16 samples × 8 dimensions in one fill() (in a
//                     generic build, its AVX2 version where the CPU has AVX2)
//   *_pairs           four 2-D pairs per sample (freqmc's pair(), OpenQMC's drawSample<2>)
//   openqmc_draw4     two 4-D domains per sample (OpenQMC's own per-sample pattern)
//   *_pair_isolated   one pair per call through a function that is not inlined: the
//                     pixel's hash, the pair's keys and the pair (ns_per_pair)
#include <benchmark/benchmark.h>

#include <freqmc/samplers/sobol.hpp>
#include <oqmc/sobol.h>

#include <cstdint>

#include "../samplers/query_loop.hpp"

namespace {

using namespace bench;
using freqmc::samplers::Point2;
using freqmc::samplers::SobolSampler;

void freqmc_values(benchmark::State& state) { renderer_loop(state, SobolSampler(7)); }
BENCHMARK(freqmc_values);

void freqmc_fill(benchmark::State& state) { fill_loop(state, SobolSampler(7)); }
BENCHMARK(freqmc_fill);

void freqmc_pairs(benchmark::State& state) { pair_loop(state, SobolSampler(7)); }
BENCHMARK(freqmc_pairs);

void freqmc_pair_isolated(benchmark::State& state) { isolated_pairs(state, SobolSampler(7)); }
BENCHMARK(freqmc_pair_isolated);

// OpenQMC's API draws a domain (up to 4 dimensions) from a sampler made per pixel and
// sample index: `draw(sampler, sum)` adds one sample's 8 dimensions to sum.
template <class Draw>
__attribute__((noinline)) void openqmc_frame(const Draw& draw, double* out) {
  double sum[8] = {};
  for (int y = 0; y < 64; ++y)
    for (int x = 0; x < 64; ++x)
      for (int i = 0; i < 16; ++i) draw(oqmc::SobolSampler(x, y, 0, i, nullptr), sum);
  for (int d = 0; d < 8; ++d) out[d] = sum[d];
}
template <class Draw>
void openqmc_loop(benchmark::State& state, const Draw& draw) {
  time_frames(state, [&](double* sum) { openqmc_frame(draw, sum); });
}

void openqmc_pairs(benchmark::State& state) {
  openqmc_loop(state, [](const oqmc::SobolSampler& sampler, double* sum) {
    for (int pair = 0; pair < 4; ++pair) {
      std::uint32_t u[2];
      sampler.newDomain(pair).drawSample<2>(u);
      sum[2 * pair] += u[0] * 0x1.0p-32;
      sum[2 * pair + 1] += u[1] * 0x1.0p-32;
    }
  });
}
BENCHMARK(openqmc_pairs);

void openqmc_draw4(benchmark::State& state) {
  openqmc_loop(state, [](const oqmc::SobolSampler& sampler, double* sum) {
    for (int domain = 0; domain < 2; ++domain) {
      std::uint32_t u[4];
      sampler.newDomain(domain).drawSample<4>(u);
      for (int k = 0; k < 4; ++k) sum[4 * domain + k] += u[k] * 0x1.0p-32;
    }
  });
}
BENCHMARK(openqmc_draw4);

__attribute__((noinline)) Point2<double> openqmc_one_pair(int x, int y, int i, int pair) {
  const oqmc::SobolSampler sampler(x, y, 0, i, nullptr);
  std::uint32_t u[2];
  sampler.newDomain(pair).drawSample<2>(u);
  return {u[0] * 0x1.0p-32, u[1] * 0x1.0p-32};
}
void openqmc_pair_isolated(benchmark::State& state) {
  pair_calls(state, [](std::uint32_t x, std::uint32_t y, std::uint32_t i, std::uint32_t k) {
    return openqmc_one_pair(static_cast<int>(x), static_cast<int>(y), static_cast<int>(i), static_cast<int>(k));
  });
}
BENCHMARK(openqmc_pair_isolated);

}  // namespace
