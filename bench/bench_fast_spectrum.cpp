// SPDX-License-Identifier: MIT
// The fast evaluator against the exact one, over N, grid size and tolerance.
//
// Counters: terms_per_second (N × frequencies / time, as in bench_direct_spectrum),
// max_error = max |Ŝ_fast − Ŝ| / Σ|w_i| on 64 sampled frequencies (against the exact
// evaluator, outside the timed loop), bound = the plan's a-priori bound, width W and
// upsampling σ. Plans are made once per benchmark (reused across iterations, as across
// a sweep's realizations).
//
//   bench_fast_spectrum --benchmark_out=fast.json --benchmark_out_format=json
#include <benchmark/benchmark.h>
#include <freqmc/fft.hpp>
#include <freqmc/analysis/power.hpp>
#include <freqmc/freqmc.hpp>
#include <freqmc/spectrum/fast.hpp>

#include <cmath>
#include <vector>

#include "weighted_points.hpp"

using namespace freqmc;

namespace {

using bench::weighted_points;

template <int Dim>
double sampled_error(const SamplingPattern<Dim>& p, const Spectrum<Dim>& s) {
  const auto& g = s.grid();
  std::vector<Frequency<Dim>> ks;
  const RandomStream r(3, 0, 0);
  for (int m = 0; m < 64; ++m) ks.push_back(g.frequency(static_cast<std::size_t>(r.uniform(m) * g.size())));
  ks.push_back(g.frequency(g.size() - 1));
  const Eigen::VectorXcd exact = direct_spectrum(p, FrequencyList<Dim>(ks));
  double worst = 0.0, mass = 0.0;
  for (std::size_t m = 0; m < ks.size(); ++m) worst = std::max(worst, std::abs(exact[static_cast<Eigen::Index>(m)] - s(ks[m])));
  for (std::size_t i = 0; i < p.size(); ++i) mass += std::abs(p.weight(i));
  return worst / mass;
}

/// Args: N, K, −log10(tol).
template <int Dim>
void BM_Fast(benchmark::State& state) {
  const auto n = static_cast<std::size_t>(state.range(0));
  const FrequencyGrid<Dim> grid(state.range(1));
  const double tol = std::pow(10.0, -static_cast<double>(state.range(2)));
  const auto p = weighted_points<Dim>(n);
  const FastSpectrum<Dim> plan(grid, tol, n);
  for (auto _ : state) {
    Spectrum<Dim> s = plan(p);
    benchmark::DoNotOptimize(s.data());
  }
  state.counters["terms_per_second"] =
      benchmark::Counter(static_cast<double>(n) * static_cast<double>(grid.size()), benchmark::Counter::kIsIterationInvariantRate);
  state.counters["max_error"] = sampled_error<Dim>(p, plan(p));
  state.counters["bound"] = plan.error_bound();
  state.counters["width"] = plan.width();
  state.counters["upsampling"] = plan.upsampling();
}

/// Args: N, K — the exact evaluator on the same sizes, for the ratio.
template <int Dim>
void BM_Direct(benchmark::State& state) {
  const auto n = static_cast<std::size_t>(state.range(0));
  const FrequencyGrid<Dim> grid(state.range(1));
  const auto p = weighted_points<Dim>(n);
  for (auto _ : state) {
    Spectrum<Dim> s = direct_spectrum(p, grid);
    benchmark::DoNotOptimize(s.data());
  }
  state.counters["terms_per_second"] =
      benchmark::Counter(static_cast<double>(n) * static_cast<double>(grid.size()), benchmark::Counter::kIsIterationInvariantRate);
}

/// The expected power spectrum of 256 realizations of 4096 jittered 2-D points on
/// ‖k‖∞ ≤ 128 (arg: −log10 tol, 0 = exact).
void BM_ExpectedPowerJitter(benchmark::State& state) {
  const double tol = state.range(0) == 0 ? 0.0 : std::pow(10.0, -static_cast<double>(state.range(0)));
  const FrequencyGrid<2> grid(128);
  for (auto _ : state) {
    const ExpectedPower<2> e = expected_power(patterns::Jittered<2>{1}, 4096, grid, 0, 256, tol);
    benchmark::DoNotOptimize(e.realizations());
  }
  state.counters["realizations_per_second"] = benchmark::Counter(256, benchmark::Counter::kIsIterationInvariantRate);
}

}  // namespace

BENCHMARK_TEMPLATE(BM_Fast, 2)->ArgsProduct({{65536}, {128}, {6, 9, 12}})->Unit(benchmark::kMillisecond);
BENCHMARK_TEMPLATE(BM_Direct, 2)->Args({65536, 128})->Unit(benchmark::kMillisecond);
BENCHMARK_TEMPLATE(BM_Fast, 2)->ArgsProduct({{1 << 20}, {256}, {6, 9, 12}})->Unit(benchmark::kMillisecond);
BENCHMARK_TEMPLATE(BM_Fast, 2)->ArgsProduct({{4096}, {32, 256}, {3, 9}})->Unit(benchmark::kMillisecond);
BENCHMARK_TEMPLATE(BM_Direct, 2)->Args({4096, 32})->Args({4096, 256})->Unit(benchmark::kMillisecond);
BENCHMARK_TEMPLATE(BM_Fast, 1)->ArgsProduct({{1 << 20}, {50000}, {6, 12}})->Unit(benchmark::kMillisecond);
BENCHMARK_TEMPLATE(BM_Fast, 3)->ArgsProduct({{1 << 18}, {32}, {6, 12}})->Unit(benchmark::kMillisecond);
BENCHMARK_TEMPLATE(BM_Direct, 3)->Args({1 << 18, 16})->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ExpectedPowerJitter)->Arg(9)->Arg(0)->Unit(benchmark::kMillisecond)->Iterations(1);

BENCHMARK_MAIN();
