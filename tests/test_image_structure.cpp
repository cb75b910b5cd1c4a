// SPDX-License-Identifier: MIT
// Structured error (Durand 2011 §3): the same scene rendered with every decorrelation of
// a per-pixel sampler and with one joint pattern over image × time. Reusing one sequence
// in every pixel puts the error into a few spatial frequencies; independent scrambles or
// shifts make it white; z-order and a joint pattern make it blue.
#include <catch2/catch.hpp>

#include <freqmc/image/error_analysis.hpp>
#include <freqmc/image/image_sweep.hpp>
#include <freqmc/image/prediction.hpp>
#include <freqmc/patterns/randomize.hpp>
#include <freqmc/spectrum/direct.hpp>
#include <freqmc/image/image_pattern.hpp>
#include <freqmc/image/image_spectrum.hpp>
#include <freqmc/image/moving_box.hpp>
#include <freqmc/image/moving_texture.hpp>
#include <freqmc/image/render.hpp>
#include <freqmc/image/scene_algebra.hpp>
#include <freqmc/patterns/sobol.hpp>
#include <freqmc/samplers/poisson.hpp>
#include <freqmc/samplers/sobol.hpp>
#include <freqmc/samplers/zorder.hpp>

#include <cmath>
#include <limits>
#include <set>
#include <utility>
#include <vector>

using namespace freqmc;

namespace {

constexpr std::int64_t P = 64;
constexpr std::uint32_t N = 4;
constexpr int kSeeds = 16;

// A motion-blurred edge of direction n = (1, 2) and two moving waves.
auto scene() {
  return scene_sum(moving_edge<2>({1, 2}, 0.3, 0.4),
                   MovingTexture<2, 1>(0.0, {{{5, 3}, {2}, 0.3, 0.5}, {{-7, 11}, {-3}, 0.2, 1.0}}));
}

ErrorImageAnalysis<2> analyse(const SamplingPattern<3>& pattern) {
  const ImageSetup<2, 1> setup(P, PixelFilter::box(), {IntegrationWeight::uniform()});
  return analyze_error_image<2>(error_image(scene(), pattern, setup), P);
}

// The frequencies mod P that a shared sequence can put error at: the edge's k·n and the
// waves' ±n_w (see the test).
std::set<std::pair<std::int64_t, std::int64_t>> shared_support() {
  std::set<std::pair<std::int64_t, std::int64_t>> s;
  auto add = [&](std::int64_t a, std::int64_t b) { s.insert({((a % P) + P) % P, ((b % P) + P) % P}); };
  for (std::int64_t k = 0; k < P; ++k) add(k, 2 * k);
  for (int sign : {1, -1}) {
    add(sign * 5, sign * 3);
    add(sign * -7, sign * 11);
  }
  return s;
}

// D = low/share − total for each seed: under a flat expected spectrum E D = 0 exactly
// (E low = share·E total); `factor` < 1 tests E low < factor·share·E total instead.
struct LowFrequencyTest {
  double mean = 0, standard_error = 0, measured_factor = 0;
};
template <class MakePattern>
LowFrequencyTest low_frequency_test(MakePattern make, double factor) {
  constexpr double cutoff = P / 8.0;
  std::vector<double> d;
  double low_sum = 0, total_sum = 0, share = 0;
  for (int seed = 1; seed <= kSeeds; ++seed) {
    const auto a = analyse(make(static_cast<std::uint64_t>(seed)));
    std::size_t M = 0;
    for (std::size_t i = 0; i < a.power.size(); ++i) M += a.radius(i) <= cutoff ? 1 : 0;
    share = static_cast<double>(M) / static_cast<double>(a.power.size());
    const double low = a.low_frequency_fraction(cutoff) * a.energy;
    d.push_back(low / share - factor * a.energy);
    low_sum += low;
    total_sum += a.energy;
  }
  LowFrequencyTest t;
  for (double v : d) t.mean += v / kSeeds;
  double var = 0;
  for (double v : d) var += (v - t.mean) * (v - t.mean) / (kSeeds - 1);
  t.standard_error = std::sqrt(var / kSeeds);
  t.measured_factor = low_sum / (share * total_sum);
  return t;
}

// Student's t with 15 degrees of freedom: 4.073 two-sided at α = 10^-3, 3.733 one-sided.
constexpr double kTwoSided = 4.073, kOneSided = 3.733;

}  // namespace

TEST_CASE("structured error: a shared sequence puts all the error at the scene's frequencies", "[image][structure]") {
  // With the same samples (u_i, t_i) in every pixel, e_j = φ(x_j) for one function φ:
  // the edge's part depends on x only through n·x, so it is φ_e(n·x_j) and its DFT on the
  // pixel grid lives at ω ≡ k·n (mod P); each wave's part is a multiple of e^{±2πi n_w·x_j}.
  // Outside those 68 of the 4096 frequencies the energy is rounding: by Parseval at most
  // the square of the pixels' rounding, (N + 64)ε·(max|f| + 1) each (render.hpp's sums of
  // N terms, the box spline's and the texture's ≤ 8ε), so (72ε·2.5)².
  const auto support = shared_support();
  REQUIRE(support.size() == 68);
  const double rounding = 72 * std::numeric_limits<double>::epsilon() * 2.5;
  for (int seed = 1; seed <= 4; ++seed) {
    const auto shared =
        analyse(image_pattern<2, 1>(samplers::SobolSampler(static_cast<std::uint64_t>(seed), samplers::Decorrelation::shared), P, N));
    const auto scrambled = analyse(image_pattern<2, 1>(
        samplers::SobolSampler(static_cast<std::uint64_t>(seed), samplers::Decorrelation::scramble), P, N));
    double outside = 0, scrambled_inside = 0;
    for (std::size_t i = 0; i < shared.power.size(); ++i) {
      const bool in = support.count({static_cast<std::int64_t>(i) % P, static_cast<std::int64_t>(i) / P}) != 0;
      if (!in) outside += shared.power[i];
      if (in) scrambled_inside += scrambled.power[i];
    }
    INFO("seed " << seed << ": shared energy " << shared.energy << ", outside its support " << outside
                 << "; scrambled: share of the support " << scrambled_inside / scrambled.energy);
    CHECK(shared.energy > 1e-3);
    CHECK(outside <= rounding * rounding);
    // Scrambling spreads the same error over every frequency: those 68 hold about their
    // share, 1.7%, of it (5% allows for the chance of a few strong ones).
    CHECK(scrambled_inside / scrambled.energy < 0.05);
  }
}

TEST_CASE("structured error: per-pixel scrambles and shifts make the error white", "[image][structure]") {
  // Pixels decorrelated independently have independent, zero-mean errors (each pixel's
  // randomization is unbiased), so E|Ê(ω)|² = P^-4 Σ_j E e_j² at every ω: flat, and
  // E D = 0 for D = low/share − total. Two-sided t-test over 16 seeds, α = 10^-3.
  for (auto decorrelation : {samplers::Decorrelation::scramble, samplers::Decorrelation::shift}) {
    const auto t = low_frequency_test(
        [&](std::uint64_t seed) { return image_pattern<2, 1>(samplers::SobolSampler(seed, decorrelation), P, N); }, 1.0);
    INFO("decorrelation " << static_cast<int>(decorrelation) << ": mean D " << t.mean << " ± " << t.standard_error
                          << ", low-frequency energy / white's " << t.measured_factor);
    CHECK(std::abs(t.mean) <= kTwoSided * t.standard_error);
  }
}

TEST_CASE("structured error: z-order and a joint pattern make the error blue", "[image][structure]") {
  // Neighbouring pixels share one net (z-order) or the whole image is one (0, m, 3)-net
  // (a joint Sobol' pattern): their errors cancel at low spatial frequencies. One-sided
  // t-test over 16 seeds at α = 10^-3 that the energy below P/8 is under 3/4 of white's
  // (measured: about 0.45 for both).
  const auto zorder = low_frequency_test(
      [](std::uint64_t seed) { return image_pattern<2, 1>(samplers::ZOrder(samplers::SobolSampler(seed), N, seed), P, N); },
      0.75);
  const auto joint = low_frequency_test(
      [](std::uint64_t seed) { return patterns::Sobol<3>{}.with_seed(seed)(static_cast<std::size_t>(P * P * N)); }, 0.75);
  INFO("z-order: low-frequency energy / white's " << zorder.measured_factor << "; joint " << joint.measured_factor);
  CHECK(zorder.mean < -kOneSided * zorder.standard_error);
  CHECK(joint.mean < -kOneSided * joint.standard_error);
}

namespace {

// Mitchell's cylinder and the paper's window, over a scanline × time: 32 pixels, 8
// samples each, one pattern over (x, t). `cylinder`: 8 times t_g, stratified, each with a
// regular row of one sample per pixel at a random offset, so Ŝ(k_x, k_t) = 0 for every
// k_x ≢ 0 (mod 32) and every k_t (Mitchell 1991's criterion, exactly). `window`: the
// same with every time jittered by a 64th of the interval: the low temporal
// frequencies, which the shutter's window keeps, are the cylinder's, but at |k_t| ≳ 64 the
// rows no longer cancel and the cylinder fills. `inside`: the same rows with each sample
// at a random place in its pixel: energy at low k_x and low k_t, inside the window.
enum class Design { cylinder, window, inside };
constexpr std::int64_t kPixels = 32;
constexpr int kTimes = 8;

SamplingPattern<2> design(Design kind, std::uint64_t seed) {
  RandomSequence rng(RandomStream(seed, 1));
  PointMatrix<2> points(2, kPixels * kTimes);
  Eigen::Index c = 0;
  for (int g = 0; g < kTimes; ++g) {
    const double t = (g + rng.uniform()) / kTimes, offset = rng.uniform();
    for (std::int64_t i = 0; i < kPixels; ++i, ++c) {
      double x = (static_cast<double>(i) + offset) / kPixels, time = t;
      if (kind == Design::window) {
        time += (rng.uniform() - 0.5) / (8.0 * kTimes);
        time -= std::floor(time);
      }
      if (kind == Design::inside) x = (static_cast<double>(i) + rng.uniform()) / kPixels;
      points(0, c) = x;
      points(1, c) = time;
    }
  }
  return SamplingPattern<2>(std::move(points));
}

// Σ |Ŝ(k)|² over the cylinder 0 < |k_x| < 32, |k_t| ≤ 256.
double cylinder_energy(const SamplingPattern<2>& pattern) {
  const auto S = direct_spectrum(pattern, FrequencyGrid<2>(256));
  double e = 0;
  for (std::size_t i = 0; i < S.grid().size(); ++i) {
    const auto k = S.grid().frequency(i);
    if (k[0] != 0 && std::abs(k[0]) < kPixels) e += std::norm(S[i]);
  }
  return e;
}

struct Measured {
  double mean = 0, variance = 0;  // of the image's mean square error, over realizations
};
template <class Scene>
Measured measured_error(const Scene& f, Design kind) {
  const ImageSetup<1, 1> setup(kPixels, PixelFilter::box(), {IntegrationWeight::uniform()});
  constexpr int M = 400;
  RandomSequence rng(RandomStream(5, 0));
  std::vector<double> e;
  for (int r = 0; r < M; ++r) {
    const Point<2> shift(rng.uniform(), rng.uniform());
    const auto pattern = patterns::cranley_patterson(design(kind, static_cast<std::uint64_t>(r)), shift);
    e.push_back(image_spectrum<1>(error_image(f, pattern, setup), kPixels).energy());
  }
  Measured m;
  for (double v : e) m.mean += v / M;
  for (double v : e) m.variance += (v - m.mean) * (v - m.mean) / (M - 1) / M;  // of the mean
  return m;
}

template <class Scene>
double predicted_error(const Scene& f, Design kind) {
  const ImageSetup<1, 1> setup(kPixels, PixelFilter::box(), {IntegrationWeight::uniform()});
  double sum = 0;
  for (std::uint64_t r = 0; r < 4; ++r)
    sum += expected_error_spectrum(f, design(kind, 1000 + r), setup, 2, {64, 8}).energy / 4;
  return sum;
}

}  // namespace

TEST_CASE("structured error: only the aliases inside the window count, not Mitchell's cylinder", "[image][structure]") {
  // The cylinder is exactly empty for `cylinder` and full for `window` (fuller than for
  // `inside`); yet `window`'s image L2 error is within 25% of `cylinder`'s and
  // `inside`'s is over four times theirs, measured (one-sided tests on the difference of
  // means over 400 shifted realizations each, z = 3.09 at α = 10^-3) and predicted without
  // rendering (expected_error_spectrum, the same ranking).
  const double rounding = 1e-20;
  CHECK(cylinder_energy(design(Design::cylinder, 3)) <= rounding);
  const double window_cylinder = cylinder_energy(design(Design::window, 3));
  const double inside_cylinder = cylinder_energy(design(Design::inside, 3));
  INFO("cylinder energy: window " << window_cylinder << ", inside " << inside_cylinder);
  CHECK(window_cylinder > inside_cylinder);
  auto check = [&](const auto& f, const char* scene) {
    const auto c = measured_error(f, Design::cylinder), w = measured_error(f, Design::window),
               i = measured_error(f, Design::inside);
    const double pc = predicted_error(f, Design::cylinder), pw = predicted_error(f, Design::window),
                 pi = predicted_error(f, Design::inside);
    INFO(scene << ": measured cylinder " << c.mean << ", window " << w.mean << ", inside " << i.mean
               << "; predicted " << pc << ", " << pw << ", " << pi);
    CHECK(w.mean - 1.25 * c.mean < -3.09 * std::sqrt(w.variance + 1.25 * 1.25 * c.variance));
    CHECK(i.mean - 4.0 * w.mean > 3.09 * std::sqrt(i.variance + 16.0 * w.variance));
    CHECK(pw < 1.25 * pc);
    CHECK(pi > 4.0 * pw);
  };
  check(moving_edge<1>({1}, 0.3, 0.25), "motion blur");
  check(soft_shadow<1>({2}, 0.3, 0.3, 0.15), "soft shadow");
}

TEST_CASE("image sweeps: the image L2 error against samples per pixel, sharded and fitted", "[image][sweep]") {
  // Random per-pixel sampling has independent pixel errors of variance σ_j²/N, so the mean
  // image MSE is exactly c/N: its fitted rate's 99.9% interval must hold 1. Per-pixel
  // Sobol' and z-order stratify the pixel position (dimensions 0 and 1) but draw time from
  // the next pair, shuffled apart (Burley's padding): on a scene whose motion couples
  // position and time the pairing is random, so their rate is 1 too (the 99.9% interval
  // holds it) and what they gain is the constant: below random's at N = 256 (one-sided
  // test on the difference of the means over 48 realizations, z = 3.09, α = 10^-3). Two
  // shards of the realizations merge to the bits of one run.
  const std::int64_t pixels = 8;
  const ImageSetup<2, 1> setup(pixels, PixelFilter::box(), {IntegrationWeight::uniform()});
  const std::vector<SweepSampler<3>> pixel_samplers = {
      image_sweep_sampler<2, 1>("random", [](std::size_t, std::uint64_t r) { return samplers::PoissonSampler(r); }, pixels),
      image_sweep_sampler<2, 1>(
          "sobol scramble", [](std::size_t, std::uint64_t r) { return samplers::SobolSampler(r); }, pixels),
      image_sweep_sampler<2, 1>(
          "z-order",
          [](std::size_t spp, std::uint64_t r) {
            return samplers::ZOrder(samplers::SobolSampler(r), static_cast<std::uint32_t>(spp), r);
          },
          pixels)};
  const std::vector<SweepIntegrand<3>> scenes = {image_sweep_scene("moving edge", scene(), setup)};
  const std::vector<std::size_t> Ns = {1, 2, 4, 8, 16, 32, 64, 128, 256};
  const SweepResult whole = run_sweep(pixel_samplers, scenes, Ns, 0, 48);
  SweepResult sharded = run_sweep(pixel_samplers, scenes, Ns, 0, 20);
  sharded.merge(run_sweep(pixel_samplers, scenes, Ns, 20, 28));
  REQUIRE(sharded.cells.size() == whole.cells.size());
  for (std::size_t c = 0; c < whole.cells.size(); ++c) CHECK(sharded.cells[c].errors == whole.cells[c].errors);

  const RateFit random = whole.mse_rate("random", "moving edge", 1, 0.999);
  const RateFit sobol = whole.mse_rate("sobol scramble", "moving edge", 16, 0.999);
  const RateFit zorder = whole.mse_rate("z-order", "moving edge", 16, 0.999);
  INFO("rates of the image MSE: random " << random.alpha << " ± " << random.alpha_error << ", Sobol' "
                                         << sobol.alpha << " ± " << sobol.alpha_error << ", z-order " << zorder.alpha
                                         << " ± " << zorder.alpha_error);
  CHECK(random.contains(1.0));
  CHECK(sobol.contains(1.0));
  CHECK(zorder.contains(1.0));
  const SweepCell* r256 = whole.find("random", "moving edge", 256);
  REQUIRE(r256 != nullptr);
  for (const char* name : {"sobol scramble", "z-order"}) {
    const SweepCell* c = whole.find(name, "moving edge", 256);
    REQUIRE(c != nullptr);
    INFO(name << ": MSE at 256 spp " << c->mse() << " against random's " << r256->mse());
    CHECK(c->mse() - 0.8 * r256->mse() <
          -3.09 * std::hypot(c->mse_standard_error(), 0.8 * r256->mse_standard_error()));
  }
  CHECK_THROWS_WITH(whole.mse_rate("halton", "moving edge"), Catch::Matchers::Contains("no cell"));
}
