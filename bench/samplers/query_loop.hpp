// SPDX-License-Identifier: MIT
// The loops that time the per-pixel query API (shared by bench/samplers/*.cpp).
#pragma once

#include <benchmark/benchmark.h>

#include <freqmc/samplers/draws.hpp>
#include <freqmc/samplers/pixel.hpp>

#include <cstdint>

namespace bench {

using freqmc::samplers::Pixel;

constexpr double kValues = 64.0 * 64 * 16 * 8;

inline void per_value(benchmark::State& state) {
  state.counters["ns_per_value"] = benchmark::Counter(kValues * static_cast<double>(state.iterations()) * 1e-9,
                                                      benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

// A renderer's loop: 64 × 64 pixels, 16 samples each, 8 dimensions per sample (pixel
// position, lens, time, light…), dimension innermost, `query(pixel, i, d)` per value.
// Eight accumulators (one per dimension) so that the sum's latency is not what is timed.
// The frame is a function of its own (as a renderer's tile loop is), outside the
// benchmark's timing loop and its barriers.
template <class Query>
__attribute__((noinline)) void frame(const Query& query, double* out) {
  double sum[8] = {};
  for (std::uint32_t y = 0; y < 64; ++y)
    for (std::uint32_t x = 0; x < 64; ++x)
      for (std::uint32_t i = 0; i < 16; ++i)
        for (std::uint32_t d = 0; d < 8; ++d) sum[d] += query(Pixel::at(x, y), i, d);
  for (int d = 0; d < 8; ++d) out[d] = sum[d];
}
// Times `frame(sum)`, a frame that leaves its 8 sums in sum, in ns per value.
template <class Frame>
void time_frames(benchmark::State& state, const Frame& frame) {
  for (auto _ : state) {
    double sum[8];
    frame(sum);
    benchmark::DoNotOptimize(sum);
  }
  per_value(state);
}
template <class Query>
void pixel_loop(benchmark::State& state, const Query& query) {
  time_frames(state, [&](double* sum) { frame(query, sum); });
}
template <class Sampler>
void renderer_loop(benchmark::State& state, const Sampler& sampler) {
  pixel_loop(state, [&](Pixel p, std::uint32_t i, std::uint32_t d) { return sampler.value(p, i, d); });
}

// The same loop drawing each pixel's 16 samples × 8 dimensions with one fill() into a
// buffer (where FREQMC_CPU_DISPATCH, an AVX2 version chosen at run time), then summed.
template <class Sampler>
__attribute__((noinline)) void fill_frame(const Sampler& sampler, double* out) {
  double sum[8] = {};
  double block[16 * 8];
  const auto samples = freqmc::samplers::SampleBlock::of_samples(0, 16).with_dimensions(0, 8);
  for (std::uint32_t y = 0; y < 64; ++y)
    for (std::uint32_t x = 0; x < 64; ++x) {
      sampler.fill(Pixel::at(x, y), samples, block, 16 * 8);
      for (std::uint32_t i = 0; i < 16; ++i)
        for (std::uint32_t d = 0; d < 8; ++d) sum[d] += block[i * 8 + d];
    }
  for (int d = 0; d < 8; ++d) out[d] = sum[d];
}
template <class Sampler>
void fill_loop(benchmark::State& state, const Sampler& sampler) {
  time_frames(state, [&](double* sum) { fill_frame(sampler, sum); });
}

// The same values one call at a time, through a function the compiler cannot inline or
// vectorize across: the cost of an isolated query (a renderer that asks for one value
// between other work).
template <class Sampler>
__attribute__((noinline)) double one_value(const Sampler& s, Pixel p, std::uint32_t i, std::uint32_t d) {
  return s.value(p, i, d);
}
template <class Sampler>
void isolated_calls(benchmark::State& state, const Sampler& sampler) {
  pixel_loop(state, [&](Pixel p, std::uint32_t i, std::uint32_t d) { return one_value(sampler, p, i, d); });
}

// One pair per call of `pair(x, y, i, k)` over the loop's pixels, samples and pairs,
// in ns per pair.
template <class Pair>
__attribute__((noinline)) void pair_frame(const Pair& pair, double* out) {
  double sum[8] = {};
  for (std::uint32_t y = 0; y < 64; ++y)
    for (std::uint32_t x = 0; x < 64; ++x)
      for (std::uint32_t i = 0; i < 16; ++i)
        for (std::uint32_t k = 0; k < 4; ++k) {
          const auto q = pair(x, y, i, k);
          sum[2 * k] += q.x;
          sum[2 * k + 1] += q.y;
        }
  for (int d = 0; d < 8; ++d) out[d] = sum[d];
}
template <class Pair>
void pair_calls(benchmark::State& state, const Pair& pair) {
  for (auto _ : state) {
    double sum[8];
    pair_frame(pair, sum);
    benchmark::DoNotOptimize(sum);
  }
  state.counters["ns_per_pair"] = benchmark::Counter(kValues / 2 * static_cast<double>(state.iterations()) * 1e-9,
                                                     benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
// The loop drawing four 2-D pairs per sample: pair(pixel, i, k) for dimensions 2k,
// 2k + 1 (ns per value: a pair counts two; and ns per pair).
template <class Sampler>
void pair_loop(benchmark::State& state, const Sampler& sampler) {
  pair_calls(state, [&](std::uint32_t x, std::uint32_t y, std::uint32_t i, std::uint32_t k) {
    return sampler.pair(Pixel::at(x, y), i, k);
  });
  per_value(state);
}
template <class Sampler>
__attribute__((noinline)) freqmc::samplers::Point2<double> one_pair(const Sampler& s, Pixel p, std::uint32_t i,
                                                                    std::uint32_t k) {
  return s.pair(p, i, k);
}
template <class Sampler>
void isolated_pairs(benchmark::State& state, const Sampler& sampler) {
  pair_calls(state, [&](std::uint32_t x, std::uint32_t y, std::uint32_t i, std::uint32_t k) {
    return one_pair(sampler, Pixel::at(x, y), i, k);
  });
}

}  // namespace bench
