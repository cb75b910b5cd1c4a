#include <freqmc/freqmc.hpp>
#include <cstdio>

int main() {
  using namespace freqmc::samplers;
  // What a renderer's integrator calls: value(pixel, sample, dimension), in [0, 1).
  const SobolSampler sobol(42);                         // Owen-scrambled Sobol', one scramble per pixel
  const ZOrder<SobolSampler> blue(SobolSampler(42), 16);  // 16 spp; the error spread as blue noise on screen
  const Pmj02Sampler pmj02(42);                         // one PMJ02 table, scrambled per pixel

  // ∫∫ u·v du dv = 1/4 from 16 samples of dimensions (2, 3) (say, the lens) of one pixel:
  // pair 1, drawn at once (the pair's keys computed once), or one value at a time.
  const Pixel pixel = Pixel::at(640, 360);
  double a = 0, b = 0, c = 0;
  for (std::uint32_t i = 0; i < 16; ++i) {
    const Point2<double> lens = sobol.pair(pixel, i, 1);  // dimensions 2 and 3
    a += lens.x * lens.y / 16;
    b += blue.value(pixel, i, 2) * blue.value(pixel, i, 3) / 16;
    c += pmj02.value(pixel, i, 2) * pmj02.value(pixel, i, 3) / 16;
  }
  // The pixel's 16 samples × 8 dimensions in one call (AVX2 where the CPU has it): the
  // same values, so the same estimate to the bit.
  double block[16 * 8];
  sobol.fill(pixel, SampleBlock::of_samples(0, 16).with_dimensions(0, 8), block, 16 * 8);
  double d = 0;
  for (std::uint32_t i = 0; i < 16; ++i) d += block[8 * i + 2] * block[8 * i + 3] / 16;
  // Floats for a GPU-style renderer: never 1.0f, which a plain float(value) can give.
  const float time = sobol.value_float(pixel, 0, 4);
  std::printf("errors: sobol %+.2e (filled: %s), z-order %+.2e, pmj02 %+.2e; time %.6f\n", a - 0.25,
              d == a ? "the same" : "DIFFERENT", b - 0.25, c - 0.25, time);
}
