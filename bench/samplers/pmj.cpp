// SPDX-License-Identifier: MIT
// Generation time of the multi-jittered patterns: PMJ02 and PMJ (Christensen et al.
// 2018), MJ (Chiu et al. 1994) and CMJ (Kensler 2013), and the PMJ02 table that a
// per-pixel sampler shares (detail::pmj02_table, no SamplingPattern built).
//
// Counter ns_per_point: the time of one pattern (or table) divided by its points
// (printed as a time, e.g. "92ns").
// The target case is BM_PMJ02Table/20 and BM_PMJ02/1048576: 2^20 points.
//
//   bench_samplers --benchmark_filter='PMJ|MJ' --benchmark_out=pmj.json --benchmark_out_format=json
#include <benchmark/benchmark.h>
#include <freqmc/patterns/multi_jittered.hpp>
#include <freqmc/patterns/pmj.hpp>

#include <cstddef>
#include <cstdint>
#include <string>

using namespace freqmc;

namespace {

void per_point(benchmark::State& state, std::size_t n) {
  state.counters["ns_per_point"] =
      benchmark::Counter(static_cast<double>(n), benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()) * static_cast<std::int64_t>(n));
}

template <class Generator>
void generate_patterns(benchmark::State& state) {
  const auto n = static_cast<std::size_t>(state.range(0));
  const Generator generator{2018};
  std::uint64_t realization = 0;
  for (auto _ : state) {
    SamplingPattern<2> p = generator(n, realization++);
    benchmark::DoNotOptimize(p.points().data());
    benchmark::ClobberMemory();
  }
  per_point(state, n);
}

void BM_PMJ02(benchmark::State& state) { generate_patterns<patterns::Pmj02<2>>(state); }
void BM_PMJ(benchmark::State& state) { generate_patterns<patterns::Pmj<2>>(state); }
void BM_CMJ(benchmark::State& state) { generate_patterns<patterns::CorrelatedMultiJittered>(state); }
void BM_MJ(benchmark::State& state) { generate_patterns<patterns::MultiJittered>(state); }

void BM_PMJ02Table(benchmark::State& state) {
  const auto log2 = static_cast<int>(state.range(0));
  const std::size_t n = std::size_t{1} << log2;
  std::uint64_t realization = 0;
  for (auto _ : state) {
    detail::Pmj02Table t = detail::pmj02_table(2018, realization++, log2);
    benchmark::DoNotOptimize(t.x.data());
    benchmark::DoNotOptimize(t.y.data());
    benchmark::ClobberMemory();
  }
  state.SetLabel("2^" + std::to_string(log2) + " points");
  per_point(state, n);
}

}  // namespace

// N = 2^10, 2^16, 2^20 (MJ and CMJ: 32 × 32, 256 × 256, 1024 × 1024 cells).
BENCHMARK(BM_PMJ02Table)->Arg(10)->Arg(16)->Arg(20)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_PMJ02)->Arg(1 << 10)->Arg(1 << 16)->Arg(1 << 20)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_PMJ)->Arg(1 << 10)->Arg(1 << 16)->Arg(1 << 20)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_CMJ)->Arg(1 << 10)->Arg(1 << 16)->Arg(1 << 20)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_MJ)->Arg(1 << 10)->Arg(1 << 16)->Arg(1 << 20)->Unit(benchmark::kMillisecond);
