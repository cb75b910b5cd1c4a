// SPDX-License-Identifier: MIT
// ns per sample-dimension through the per-pixel query API: PMJ02, Halton, lattice,
// stratified and independent samplers, in a renderer's loop and as isolated calls.
#include <benchmark/benchmark.h>

#include <freqmc/samplers/halton_lattice.hpp>
#include <freqmc/samplers/pmj02.hpp>
#include <freqmc/samplers/jittered.hpp>
#include <freqmc/samplers/poisson.hpp>

#include "query_loop.hpp"

namespace {

using namespace bench;
using namespace freqmc::samplers;

void pmj02_query(benchmark::State& s) { renderer_loop(s, Pmj02Sampler(7)); }
void pmj02_query_isolated(benchmark::State& s) { isolated_calls(s, Pmj02Sampler(7)); }
void pmj02_query_z_order(benchmark::State& s) { renderer_loop(s, ZOrder<Pmj02Sampler>(Pmj02Sampler(7, Decorrelation::scramble, 20), 16)); }
void halton_query_owen(benchmark::State& s) { renderer_loop(s, HaltonSampler(7)); }
void halton_query_permutation(benchmark::State& s) {
  renderer_loop(s, HaltonSampler(7, Decorrelation::scramble, HaltonSampler::Randomization::permutation));
}
void lattice_query(benchmark::State& s) { renderer_loop(s, LatticeSampler(7)); }
void stratified_query(benchmark::State& s) { renderer_loop(s, JitteredSampler(4, 7)); }
void independent_query(benchmark::State& s) { renderer_loop(s, PoissonSampler(7)); }
void pmj02_pairs(benchmark::State& s) { pair_loop(s, Pmj02Sampler(7)); }
void pmj02_pair_isolated(benchmark::State& s) { isolated_pairs(s, Pmj02Sampler(7)); }
BENCHMARK(pmj02_query);
BENCHMARK(pmj02_pairs);
BENCHMARK(pmj02_pair_isolated);
BENCHMARK(pmj02_query_isolated);
BENCHMARK(pmj02_query_z_order);
BENCHMARK(halton_query_owen);
BENCHMARK(halton_query_permutation);
BENCHMARK(lattice_query);
BENCHMARK(stratified_query);
BENCHMARK(independent_query);

}  // namespace
