// SPDX-License-Identifier: MIT
// What an error image's spectrum says (image/error_analysis.hpp), its FFT
// (image/fast_image_spectrum.hpp) against the exact DFT, and float image files
// (image/float_image.hpp).
#include <catch2/catch.hpp>

#include <freqmc/core/random.hpp>
#include <freqmc/image/error_analysis.hpp>
#include <freqmc/image/fast_image_spectrum.hpp>
#include <freqmc/image/float_image.hpp>
#include <freqmc/image/image_spectrum.hpp>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <string>
#include <vector>

using namespace freqmc;

namespace {

constexpr double kEps = std::numeric_limits<double>::epsilon();
constexpr double kPi = 3.14159265358979323846;

std::vector<double> white_image(std::size_t count, std::uint64_t seed) {
  RandomSequence rng(RandomStream(seed, 0));
  std::vector<double> e(count);
  for (auto& v : e) v = rng.uniform() - 0.5;  // σ² = 1/12
  return e;
}

std::string temporary_path(const char* name) { return std::string("/tmp/freqmc_test_") + name; }

}  // namespace

TEST_CASE("error analysis: the neighbour correlation from the spectrum is the pixels' own", "[image][analysis]") {
  // Correlated along x: e = u + 0.6·u shifted by one pixel along x. Wiener–Khinchin gives
  // Σ_j e_j e_{j+1} / Σ_j e_j² from |Ê|², to the rounding of two compensated sums and of
  // the spectrum (64 ε of the energy).
  const std::int64_t P = 48;
  const auto u = white_image(static_cast<std::size_t>(P * P), 3);
  std::vector<double> e(u.size());
  for (std::int64_t y = 0; y < P; ++y)
    for (std::int64_t x = 0; x < P; ++x)
      e[static_cast<std::size_t>(y * P + x)] =
          u[static_cast<std::size_t>(y * P + x)] + 0.6 * u[static_cast<std::size_t>(y * P + (x + P - 1) % P)];
  const auto analysis = analyze_error_image<2>(e, P);
  double along_x = 0, along_y = 0, square = 0;
  for (std::int64_t y = 0; y < P; ++y)
    for (std::int64_t x = 0; x < P; ++x) {
      const double v = e[static_cast<std::size_t>(y * P + x)];
      along_x += v * e[static_cast<std::size_t>(y * P + (x + 1) % P)];
      along_y += v * e[static_cast<std::size_t>(((y + 1) % P) * P + x)];
      square += v * v;
    }
  CHECK(std::abs(analysis.neighbour_correlation[0] - along_x / square) <= 64 * kEps);
  CHECK(std::abs(analysis.neighbour_correlation[1] - along_y / square) <= 64 * kEps);
  CHECK(analysis.neighbour_correlation[0] > 0.3);  // 0.6/1.36 expected
  CHECK(std::abs(analysis.energy - square / static_cast<double>(P * P)) <= 64 * kEps * analysis.energy);
}

TEST_CASE("error analysis: white noise is flat, isotropic and spreads its energy", "[image][analysis]") {
  // Uniform pixels on [−½, ½): E|Ê(ω)|² = σ²/P² = 1/(12P²) at every ω. A ring of n
  // frequencies holds n/2 conjugate pairs of independent exponential powers, so its mean
  // over θ is χ²(n)/n: sd √(2/n); 5 sd per ring is α ≈ 6·10^-7 (normal tail), 10^-4 for
  // the rings checked together (Bonferroni).
  const std::int64_t P = 128;
  const auto analysis = analyze_error_image<2>(white_image(static_cast<std::size_t>(P * P), 9), P);
  const double theta = 1.0 / (12.0 * static_cast<double>(P * P));
  for (std::size_t r = 4; r <= 60; ++r) {
    const auto n = static_cast<double>(analysis.ring_count[r]);
    INFO("ring " << r << " of " << n << " frequencies: mean power / θ = " << analysis.radial_power[r] / theta);
    CHECK(std::abs(analysis.radial_power[r] / theta - 1.0) <= 5.0 * std::sqrt(2.0 / n));
  }
  // The anisotropy of exponential powers is 1 (0 dB): per ring its estimate has sd about
  // √(8/(n/2)) (the exponential's fourth central moment is 9); the mean over the 41
  // rings 20…60 has sd below 0.05, and 0.25 is 5 sd (α ≈ 6·10^-7).
  double mean = 0;
  for (std::size_t r = 20; r <= 60; ++r) mean += analysis.anisotropy[r] / 41.0;
  INFO("mean anisotropy over rings 20–60: " << mean);
  CHECK(std::abs(mean - 1.0) <= 0.25);
  // The energy below a cutoff is the share of frequencies there: M frequencies hold
  // χ²(M)/M of their share, sd √(2/M) relative; 5 sd.
  for (double cutoff : {8.0, 20.0, 40.0}) {
    std::size_t M = 0;
    for (std::size_t i = 0; i < analysis.power.size(); ++i) M += analysis.radius(i) <= cutoff ? 1 : 0;
    const double share = static_cast<double>(M) / static_cast<double>(P * P);
    INFO("cutoff " << cutoff << ": fraction " << analysis.low_frequency_fraction(cutoff) << ", share " << share);
    CHECK(std::abs(analysis.low_frequency_fraction(cutoff) / share - 1.0) <= 5.0 * std::sqrt(2.0 / static_cast<double>(M)));
  }
  // Spread: the strongest 1% of the frequencies hold about 5.6% of white noise's energy
  // (an exponential's top 1% mean is 1 + ln 100): far from all of it.
  CHECK(analysis.strongest_fraction(static_cast<std::size_t>(P * P / 100)) < 0.1);
}

TEST_CASE("error analysis: a stripe puts its energy at two frequencies", "[image][analysis]") {
  const std::int64_t P = 64;
  std::vector<double> e(static_cast<std::size_t>(P * P));
  for (std::int64_t y = 0; y < P; ++y)
    for (std::int64_t x = 0; x < P; ++x) {
      const double cx = (static_cast<double>(x) + 0.5) / static_cast<double>(P);
      const double cy = (static_cast<double>(y) + 0.5) / static_cast<double>(P);
      e[static_cast<std::size_t>(y * P + x)] = std::cos(2 * kPi * (5 * cx + 3 * cy) + 0.4);
    }
  const auto a = analyze_error_image<2>(e, P);
  // The compensated DFT leaves the other frequencies at rounding (~10^-16 of the energy):
  // 10^-12 bounds every share below with room.
  CHECK(a.strongest_fraction(2) >= 1.0 - 1e-12);
  CHECK(a.strongest_fraction(1) == Approx(0.5).margin(1e-12));
  CHECK(a.low_frequency_fraction(5.8) <= 1e-12);  // |(5, 3)| = √34 ≈ 5.83
  CHECK(a.low_frequency_fraction(5.84) >= 1.0 - 1e-12);
  // The autocorrelation of a cosine at one pixel is the cosine of its step.
  CHECK(a.neighbour_correlation[0] == Approx(std::cos(2 * kPi * 5 / 64.0)).margin(1e-12));
  CHECK(a.neighbour_correlation[1] == Approx(std::cos(2 * kPi * 3 / 64.0)).margin(1e-12));
  CHECK(a.energy == Approx(0.5).margin(1e-12));  // the mean of cos²
  // Its ring (round(√34) = 6) holds all the energy; the anisotropy there is large: two
  // of the ring's frequencies carry it all.
  CHECK(a.radial_power[6] * static_cast<double>(a.ring_count[6]) == Approx(0.5).margin(1e-12));
  CHECK(a.anisotropy[6] > 5.0);
}

TEST_CASE("fast image spectrum: the FFT is the exact DFT to its stated accuracy", "[image][analysis][fftw]") {
  auto check = [](const std::vector<double>& e, std::int64_t P, auto dim) {
    constexpr int p = decltype(dim)::value;
    const auto exact = image_spectrum<p>(e, P);
    const auto fast = fast_image_spectrum<p>(e, P);
    double rms = 0;
    for (double v : e) rms += v * v / static_cast<double>(e.size());
    rms = std::sqrt(rms);
    const double bound = fast_image_spectrum_accuracy<p>(P) * rms + 4 * kEps * rms;  // + the exact DFT's rounding
    double worst = 0;
    for (std::size_t i = 0; i < e.size(); ++i) worst = std::max(worst, std::abs(exact.values[i] - fast.values[i]));
    INFO("P " << P << ", p " << p << ": worst " << worst << ", bound " << bound);
    CHECK(worst <= bound);
    CHECK(fast.pixels == P);
  };
  check(white_image(64 * 64, 1), 64, std::integral_constant<int, 2>{});
  check(white_image(45 * 45, 2), 45, std::integral_constant<int, 2>{});  // odd: no Nyquist row
  check(white_image(1000, 3), 1000, std::integral_constant<int, 1>{});
  check(white_image(1, 4), 1, std::integral_constant<int, 1>{});
  // Hard: one pixel 10^12 times the rest (the bound is in the image's 2-norm).
  auto spike = white_image(32 * 32, 5);
  spike[77] = 1e12;
  check(spike, 32, std::integral_constant<int, 2>{});
  CHECK_THROWS_WITH(fast_image_spectrum<2>(std::vector<double>(15, 0.0), 4), Catch::Matchers::Contains("not 15"));
}

TEST_CASE("float images: PFM round trips, byte orders, and every malformed file named", "[image][analysis][files]") {
  using Catch::Matchers::Contains;
  FloatImage image;
  image.width = 5;
  image.height = 3;
  image.channels = 3;
  for (std::size_t i = 0; i < 45; ++i) image.data.push_back(static_cast<float>(i) * 0.25f - 3.0f);
  const std::string path = temporary_path("round.pfm");
  write_pfm(path, image);
  const FloatImage back = read_pfm(path);
  CHECK(back.width == 5);
  CHECK(back.height == 3);
  CHECK(back.channels == 3);
  CHECK(back.data == image.data);
  const auto green = back.channel(1);
  CHECK(green[7] == static_cast<double>(image.data[7 * 3 + 1]));
  {  // no partial file is left behind
    std::ifstream partial(path + ".partial");
    CHECK_FALSE(partial.good());
  }
  // A big-endian file written by hand (scale +1): 2 × 1 grey, bottom row first.
  auto write_raw = [](const std::string& p, const std::string& header, const std::vector<unsigned char>& body) {
    std::ofstream out(p, std::ios::binary);
    out << header;
    out.write(reinterpret_cast<const char*>(body.data()), static_cast<std::streamsize>(body.size()));
  };
  const std::string big = temporary_path("big.pfm");
  write_raw(big, "Pf\n2 1\n1.0\n", {0x3f, 0x80, 0x00, 0x00, 0xc0, 0x00, 0x00, 0x00});  // 1.0f, −2.0f
  const FloatImage b = read_pfm(big);
  REQUIRE(b.data.size() == 2);
  CHECK(b.data[0] == 1.0f);
  CHECK(b.data[1] == -2.0f);
  // Rows run upwards in the file: a 1 × 2 image's first stored value is its bottom row.
  const std::string rows = temporary_path("rows.pfm");
  write_raw(rows, "Pf\n1 2\n1.0\n", {0x3f, 0x80, 0x00, 0x00, 0xc0, 0x00, 0x00, 0x00});
  CHECK(read_pfm(rows).data == std::vector<float>{-2.0f, 1.0f});

  const std::string bad = temporary_path("bad.pfm");
  const std::vector<unsigned char> two(8, 0);
  write_raw(bad, "P6\n2 1\n1.0\n", two);
  CHECK_THROWS_WITH(read_pfm(bad), Contains("not 'Pf' or 'PF'") && Contains(bad));
  write_raw(bad, "Pf\n0 1\n1.0\n", two);
  CHECK_THROWS_WITH(read_pfm(bad), Contains("width is 0"));
  write_raw(bad, "Pf\n2 x\n1.0\n", two);
  CHECK_THROWS_WITH(read_pfm(bad), Contains("height 'x'"));
  write_raw(bad, "Pf\n2 1\nnan\n", two);
  CHECK_THROWS_WITH(read_pfm(bad), Contains("scale 'nan'"));
  write_raw(bad, "Pf\n2 1\n1.0\n", std::vector<unsigned char>(7, 0));
  CHECK_THROWS_WITH(read_pfm(bad), Contains("truncated"));
  write_raw(bad, "Pf\n2 1\n1.0\n", std::vector<unsigned char>(9, 0));
  CHECK_THROWS_WITH(read_pfm(bad), Contains("bytes past"));
  write_raw(bad, "Pf\n2 1\n1.0\n", {0x7f, 0xc0, 0x00, 0x00, 0, 0, 0, 0});  // a NaN
  CHECK_THROWS_WITH(read_pfm(bad), Contains("pixel (0, 0)") && Contains("not finite"));
  write_raw(bad, "Pf\n2", {});
  CHECK_THROWS_WITH(read_pfm(bad), Contains("ends before its height"));
  CHECK_THROWS_WITH(read_pfm(temporary_path("absent.pfm")), Contains("cannot open"));
  CHECK_THROWS_WITH(write_pfm("/nonexistent-directory/x.pfm", image), Contains("cannot write"));
  image.data.pop_back();
  CHECK_THROWS_WITH(write_pfm(path, image), Contains("not 44"));
  CHECK_THROWS_WITH(back.channel(3), Contains("does not exist"));
  for (const auto& p : {path, big, rows, bad}) std::remove(p.c_str());
}

TEST_CASE("error analysis: bad input is refused with a clear error", "[image][analysis][errors]") {
  using Catch::Matchers::Contains;
  CHECK_THROWS_WITH(analyze_error_image<2>(std::vector<double>(15, 0.0), 4), Contains("not 15"));
  CHECK_THROWS_WITH(analyze_error_image<1>(std::vector<double>{0.0, std::nan("")}, 2), Contains("not finite"));
  ImageSpectrum<1> broken;
  broken.pixels = 2;
  broken.values = {{0.0, 0.0}, {std::numeric_limits<double>::infinity(), 0.0}};
  CHECK_THROWS_WITH(analyze_error_spectrum(broken), Contains("not finite"));
  broken.values.pop_back();
  CHECK_THROWS_WITH(analyze_error_spectrum(broken), Contains("not 1"));
  const auto a = analyze_error_image<1>(std::vector<double>{1.0, -1.0, 0.5, 0.0}, 4);
  CHECK_THROWS_WITH(a.low_frequency_fraction(-1.0), Contains("must be ≥ 0"));
  CHECK_THROWS_WITH(a.low_frequency_fraction(std::nan("")), Contains("must be ≥ 0"));
  CHECK_THROWS_WITH(a.strongest_fraction(5), Contains("do not exist"));
  // An image without error: every fraction is 0, not NaN.
  const auto zero = analyze_error_image<1>(std::vector<double>(4, 0.0), 4);
  CHECK(zero.low_frequency_fraction(1.0) == 0.0);
  CHECK(zero.neighbour_correlation[0] == 0.0);
}
