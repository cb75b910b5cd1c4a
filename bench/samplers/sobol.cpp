// SPDX-License-Identifier: MIT
// Sobol': ns per sample-dimension through the per-pixel query API and in bulk.
#include <benchmark/benchmark.h>

#include <freqmc/patterns/sobol.hpp>
#include <freqmc/samplers/sobol.hpp>

#include <cstdint>

#include "query_loop.hpp"

namespace {

using namespace bench;

using freqmc::patterns::SobolRandomization;
using freqmc::samplers::BasicSobolSampler;
using freqmc::samplers::Decorrelation;
using freqmc::samplers::Pixel;
using freqmc::samplers::SobolSampler;
using freqmc::samplers::ZOrder;

template <SobolRandomization R>
void sobol_query(benchmark::State& state, Decorrelation decorrelation) {
  renderer_loop(state, BasicSobolSampler<R>(7, decorrelation));
}
void sobol_query_owen_fast(benchmark::State& s, Decorrelation d) { sobol_query<SobolRandomization::owen_fast>(s, d); }
void sobol_query_digital_shift(benchmark::State& s, Decorrelation d) { sobol_query<SobolRandomization::digital_shift>(s, d); }
void sobol_query_owen_exact(benchmark::State& s, Decorrelation d) { sobol_query<SobolRandomization::owen>(s, d); }
void sobol_query_none(benchmark::State& s, Decorrelation d) { sobol_query<SobolRandomization::none>(s, d); }
BENCHMARK_CAPTURE(sobol_query_owen_fast, scramble, Decorrelation::scramble);
BENCHMARK_CAPTURE(sobol_query_owen_fast, shared, Decorrelation::shared);
BENCHMARK_CAPTURE(sobol_query_owen_fast, shift, Decorrelation::shift);
BENCHMARK_CAPTURE(sobol_query_digital_shift, scramble, Decorrelation::scramble);
BENCHMARK_CAPTURE(sobol_query_owen_exact, scramble, Decorrelation::scramble);
BENCHMARK_CAPTURE(sobol_query_none, shared, Decorrelation::shared);

void sobol_query_owen_fast_z_order(benchmark::State& state) {
  renderer_loop(state, ZOrder<SobolSampler>(SobolSampler(7), 16, 3));
}
BENCHMARK(sobol_query_owen_fast_z_order);

// Each pixel's 16 samples × 8 dimensions with one fill().
void sobol_fill_owen_fast(benchmark::State& state) { fill_loop(state, SobolSampler(7)); }
BENCHMARK(sobol_fill_owen_fast);

// The pixel's sequence taken once (at(pixel)), then value(i, d).
__attribute__((noinline)) void pixel_sequence_frame(const SobolSampler& sampler, double* out) {
  double sum[8] = {};
  for (std::uint32_t y = 0; y < 64; ++y)
    for (std::uint32_t x = 0; x < 64; ++x) {
      const auto pixel = sampler.at(Pixel::at(x, y));
      for (std::uint32_t i = 0; i < 16; ++i)
        for (std::uint32_t d = 0; d < 8; ++d) sum[d] += pixel.value(i, d);
    }
  for (int d = 0; d < 8; ++d) out[d] = sum[d];
}
void sobol_query_owen_fast_pixel_sequence(benchmark::State& state) {
  const SobolSampler sampler(7);
  time_frames(state, [&](double* sum) { pixel_sequence_frame(sampler, sum); });
}
BENCHMARK(sobol_query_owen_fast_pixel_sequence);

void sobol_query_owen_fast_isolated(benchmark::State& state) { isolated_calls(state, SobolSampler(7)); }
BENCHMARK(sobol_query_owen_fast_isolated);

// Four 2-D pairs per sample (pair(): the pair's keys and shuffle once), in the loop and
// one pair per non-inlined call; and floats (value_float, never 1).
void sobol_pairs(benchmark::State& state) { pair_loop(state, SobolSampler(7)); }
BENCHMARK(sobol_pairs);
void sobol_pair_isolated(benchmark::State& state) { isolated_pairs(state, SobolSampler(7)); }
BENCHMARK(sobol_pair_isolated);
void sobol_query_float(benchmark::State& state) {
  const SobolSampler sampler(7);
  pixel_loop(state, [&](Pixel p, std::uint32_t i, std::uint32_t d) { return sampler.value_float(p, i, d); });
}
BENCHMARK(sobol_query_float);

// Bulk: a 2-D pattern of 2^20 points.
void sobol_bulk(benchmark::State& state, SobolRandomization randomization) {
  const std::size_t n = std::size_t{1} << 20;
  for (auto _ : state) benchmark::DoNotOptimize(freqmc::patterns::Sobol<2>{7, randomization}(n).points().data());
  state.counters["ns_per_value"] = benchmark::Counter(2.0 * n * static_cast<double>(state.iterations()) * 1e-9,
                                                      benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
BENCHMARK_CAPTURE(sobol_bulk, none, SobolRandomization::none)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(sobol_bulk, owen_fast, SobolRandomization::owen_fast)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(sobol_bulk, owen, SobolRandomization::owen)->Unit(benchmark::kMillisecond);

}  // namespace
