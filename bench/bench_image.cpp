// SPDX-License-Identifier: MIT
// The image error of §3: rendering a scene's error image, its spectrum across pixels
// (FFT against the exact DFT), what the spectrum says, and the error spectrum predicted
// from Ŝ and f̂ on the scene's support against the cost of the frequency cube.
//
// Counters: samples_per_second (rendering), pixels_per_second (spectra),
// max_error (the FFT against the exact compensated DFT, relative to the image's RMS),
// frequencies (where the prediction evaluates Ŝ) against cube_frequencies (the cube
// ‖k‖∞ ≤ K that holds them), and gap (the prediction against the rendered spectrum).
//
//   bench_image --benchmark_out=image.json --benchmark_out_format=json
#include <benchmark/benchmark.h>
#include <freqmc/fft.hpp>
#include <freqmc/image.hpp>

#include <cmath>
#include <vector>

using namespace freqmc;

namespace {

// A bar of direction (1, 2) moving during the shutter over two moving waves.
auto scene() {
  return scene_sum(moving_box<2>({1, 2}, 0.3, 0.35, 0.4),
                   MovingTexture<2, 1>(0.3, {{{5, 3}, {2}, 0.15, 0.5}, {{-7, 11}, {-3}, 0.1, 1.0}}));
}

void BM_ImagePattern(benchmark::State& state) {
  const std::int64_t P = state.range(0);
  const auto spp = static_cast<std::size_t>(state.range(1));
  for (auto _ : state) {
    auto pattern = image_pattern<2, 1>(samplers::SobolSampler(3), P, spp);
    benchmark::DoNotOptimize(pattern.points().data());
  }
  state.counters["samples_per_second"] = benchmark::Counter(static_cast<double>(P * P) * static_cast<double>(spp),
                                                            benchmark::Counter::kIsIterationInvariantRate);
}

void BM_RenderErrorImage(benchmark::State& state) {
  const std::int64_t P = state.range(0);
  const auto spp = static_cast<std::size_t>(state.range(1));
  const auto f = scene();
  const ImageSetup<2, 1> setup(P, PixelFilter::box(), {IntegrationWeight::uniform()});
  const auto pattern = image_pattern<2, 1>(samplers::SobolSampler(3), P, spp);
  for (auto _ : state) {
    auto e = error_image(f, pattern, setup);
    benchmark::DoNotOptimize(e.data());
  }
  state.counters["samples_per_second"] = benchmark::Counter(static_cast<double>(P * P) * static_cast<double>(spp),
                                                            benchmark::Counter::kIsIterationInvariantRate);
}

void BM_TrueImage(benchmark::State& state) {
  const std::int64_t P = state.range(0);
  const auto f = scene();
  const ImageSetup<2, 1> setup(P, PixelFilter::tent(), {IntegrationWeight::hat()});
  for (auto _ : state) {
    auto i = reference_image(f, setup);
    benchmark::DoNotOptimize(i.data());
  }
  state.counters["pixels_per_second"] =
      benchmark::Counter(static_cast<double>(P * P), benchmark::Counter::kIsIterationInvariantRate);
}

std::vector<double> rendered_error(std::int64_t P, std::size_t spp) {
  const ImageSetup<2, 1> setup(P, PixelFilter::box(), {IntegrationWeight::uniform()});
  return error_image(scene(), image_pattern<2, 1>(samplers::SobolSampler(3), P, spp), setup);
}

// The spectrum of a 16-spp error image by `transform`; max_error, for the FFT, against
// the exact compensated DFT relative to the image's RMS.
template <bool Fast>
void BM_ImageSpectrum(benchmark::State& state) {
  const std::int64_t P = state.range(0);
  const auto e = rendered_error(P, 16);
  auto transform = [&] { return Fast ? fast_image_spectrum<2>(e, P) : image_spectrum<2>(e, P); };
  for (auto _ : state) {
    auto s = transform();
    benchmark::DoNotOptimize(s.values.data());
  }
  if (Fast) {
    const auto exact = image_spectrum<2>(e, P), fast = transform();
    double worst = 0, rms = 0;
    for (std::size_t i = 0; i < e.size(); ++i) {
      worst = std::max(worst, std::abs(exact.values[i] - fast.values[i]));
      rms += e[i] * e[i] / static_cast<double>(e.size());
    }
    state.counters["max_error"] = worst / std::sqrt(rms);
  }
  state.counters["pixels_per_second"] =
      benchmark::Counter(static_cast<double>(P * P), benchmark::Counter::kIsIterationInvariantRate);
}

void BM_AnalyzeErrorSpectrum(benchmark::State& state) {
  const std::int64_t P = state.range(0);
  const auto s = fast_image_spectrum<2>(rendered_error(P, 16), P);
  for (auto _ : state) {
    auto a = analyze_error_spectrum(s);
    benchmark::DoNotOptimize(a.power.data());
  }
  state.counters["pixels_per_second"] =
      benchmark::Counter(static_cast<double>(P * P), benchmark::Counter::kIsIterationInvariantRate);
}

// The prediction on a moving edge's support (harmonics H, window R, replicas S) at
// P = 16, 4 spp, against the cube of frequencies that holds the same support.
void BM_PredictionOnSupport(benchmark::State& state) {
  const std::int64_t P = 16, S = state.range(0), H = state.range(1), R = state.range(2);
  const auto f = moving_edge<2>({1, 2}, 0.3, 0.4);
  const ImageSetup<2, 1> setup(P, PixelFilter::tent(), {IntegrationWeight::hat()});
  const auto pattern = image_pattern<2, 1>(samplers::SobolSampler(3), P, 4);
  ImageErrorPrediction<2> predicted;
  for (auto _ : state) {
    predicted = predicted_error_spectrum(f, pattern, setup, S, {H, R});
    benchmark::DoNotOptimize(predicted.spectrum.values.data());
  }
  const auto measured = image_spectrum<2>(error_image(f, pattern, setup), P);
  double gap = 0, largest = 0;
  for (std::size_t w = 0; w < measured.values.size(); ++w) {
    gap = std::max(gap, std::abs(measured.values[w] - predicted.spectrum.values[w]));
    largest = std::max(largest, std::abs(measured.values[w]));
  }
  // The cube ‖k‖∞ ≤ K holding every (a − m, β): |a| ≤ 2H, |m| ≤ (S + 1)P, |β| ≤ 0.4H + R.
  const double K = 2.0 * static_cast<double>(H) + static_cast<double>((S + 1) * P);
  state.counters["frequencies"] = static_cast<double>(predicted.frequencies);
  state.counters["cube_frequencies"] = std::pow(2 * K + 1, 3);
  state.counters["gap_over_largest"] = gap / largest;
}

// The exact spectrum on a cube of the same size as BM_PredictionOnSupport's, where it
// fits: what the prediction would cost without the support.
void BM_CubeSpectrum(benchmark::State& state) {
  const std::int64_t K = state.range(0);
  const auto pattern = image_pattern<2, 1>(samplers::SobolSampler(3), 16, 4);
  const FrequencyGrid<3> grid(K);
  for (auto _ : state) {
    auto s = direct_spectrum(pattern, grid);
    benchmark::DoNotOptimize(s.data());
  }
  state.counters["frequencies"] = static_cast<double>(grid.size());
}

// One pixel's expected squared error in 5-D (256² pixels × time × lens) from its
// spectrum on the tube around the sheared line, for random sampling and for shifted
// jitter of 2^5 strata: the tube's size against the cube that holds it, and the bound
// on what the tube leaves out against the variance.
void BM_PixelVariance5D(benchmark::State& state) {
  const MovingBox<2, 3> f({16, 16}, 0.1, 0.5, {0.5, 0.1, -0.1});
  const ImageSetup<2, 3> setup(256, PixelFilter::box());
  const SceneTruncation cut{state.range(0), state.range(1)};
  PixelVariance white, jitter;
  for (auto _ : state) {
    const auto spectrum = f.pixel_spectrum(setup, {17, 200}, cut);
    white = predicted_pixel_variance(spectrum, RandomPower{32.0});
    jitter = predicted_pixel_variance(spectrum, JitteredPower<5>{{2, 2, 2, 2, 2}});
    benchmark::DoNotOptimize(jitter.variance);
  }
  state.counters["frequencies"] = static_cast<double>(white.frequencies);
  state.counters["cube_frequencies"] = white.cube_frequencies;
  state.counters["white_variance"] = white.variance;
  state.counters["jitter_variance"] = jitter.variance;
  state.counters["bound_over_variance"] = jitter.bound / jitter.variance;
}

}  // namespace

BENCHMARK(BM_PixelVariance5D)->Args({64, 2})->Args({128, 2})->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ImagePattern)->Args({512, 16})->Unit(benchmark::kMillisecond);
BENCHMARK(BM_RenderErrorImage)->Args({512, 16})->Unit(benchmark::kMillisecond);
BENCHMARK(BM_TrueImage)->Arg(512)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ImageSpectrum<true>)->Name("BM_ImageSpectrumFFT")->Arg(512)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ImageSpectrum<false>)->Name("BM_ImageSpectrumExact")->Arg(512)->Unit(benchmark::kMillisecond)->Iterations(2);
BENCHMARK(BM_AnalyzeErrorSpectrum)->Arg(512)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_PredictionOnSupport)->Args({2, 16, 4})->Args({4, 64, 8})->Unit(benchmark::kMillisecond);
BENCHMARK(BM_CubeSpectrum)->Arg(80)->Unit(benchmark::kMillisecond)->Iterations(1);

BENCHMARK_MAIN();
