// SPDX-License-Identifier: MIT
// The bad-input battery of integrands/: every family's constructor with non-finite,
// degenerate and huge parameters; coefficients at |k| up to 2^48 and at INT64_MIN and
// INT64_MAX (exact where the API accepts them, refused where phases k·x are no longer
// exact); tail bounds at K < 0, 0 and huge K (never NaN, never below the true tail);
// Gaussians at the σ where image and mode counts overflowed int; separable products of
// extreme factors; empty and non-finite callables; sampled integrands past FFTW's int,
// memory or finiteness; the sweep families' constructors at extreme seeds, indices and
// scales. Legal extremes are checked against closed forms (with exact phases from
// oracle.hpp), identities such as Σ_k f̂(k) e^{2πik·c} = f(c), or invariants.
#include <freqmc/fft.hpp>
#include <freqmc/freqmc.hpp>
#include <freqmc/integrands/random_families.hpp>
#include <freqmc/integrands/sampled.hpp>

#include "battery/battery.hpp"
#include "battery/extremes.hpp"
#include "oracle.hpp"

#include <climits>
#include <cmath>
#include <complex>
#include <cstdint>
#include <functional>
#include <limits>
#include <vector>

using namespace freqmc;
using namespace battery;
using integrands::Box;
using integrands::Disk;
using integrands::Gaussian;
using integrands::TrigonometricPolynomial;

namespace {

constexpr long double kPi = oracle::kPi;

/// e^{−2πi t} in long double.
std::complex<long double> phasor(long double t) { return std::polar(1.0L, -2.0L * kPi * t); }

/// |a − b| for a computed complex and a long double reference.
long double distance(std::complex<double> a, std::complex<long double> b) {
  return std::abs(std::complex<long double>(a.real(), a.imag()) - b);
}

/// The box's coefficient (e^{−2πika} − e^{−2πikb})/(2πik), phases exact.
std::complex<long double> box_coefficient(double a, double b, std::int64_t k) {
  return (phasor(oracle::turns(k, a)) - phasor(oracle::turns(k, b))) /
         std::complex<long double>(0.0L, 2.0L * kPi * static_cast<long double>(k));
}

/// A 1-D factor with a chosen (possibly invalid) tail bound.
struct BadTail {
  static constexpr int dimension = 1;
  double tail;
  double operator()(const Point<1>&) const { return 1.0; }
  double integral() const { return 1.0; }
  std::complex<double> coefficient(const Frequency<1>& k) const { return k[0] == 0 ? 1.0 : 0.0; }
  double tail_bound(std::int64_t) const { return tail; }
};

/// The 2 × 2 matrix [[a, b], [c, d]].
Eigen::Matrix2d matrix(double a, double b, double c, double d) {
  Eigen::Matrix2d m;
  m << a, b, c, d;
  return m;
}

using Trig1 = TrigonometricPolynomial<1>;
using Trig2 = TrigonometricPolynomial<2>;

}  // namespace

TEST_CASE("integrand battery: trigonometric polynomials and power laws", "[battery][integrands]") {
  battery::Run run("integrands/trigonometric");
  const std::complex<double> c(0.25, -0.125);

  run.refuses("mean NaN", [] { (void)Trig1(kNaN, {}); }, {"mean nan"});
  run.refuses("mean -inf", [] { (void)Trig1(-kInf, {}); }, {"mean -inf"});
  run.refuses("term k = 0", [&] { (void)Trig1(0.0, {{{3}, c}, {{0}, c}}); }, {"term 1", "non-zero"});
  run.refuses("term k = INT64_MIN", [&] { (void)Trig1(0.0, {{{kMin}, c}}); }, {"(-9223372036854775808)", "‖k‖∞ = 9223372036854775808"});
  run.refuses("term k = (0, INT64_MAX)", [&] { (void)Trig2(0.0, {{{0, kMax}, c}}); }, {"(0, 9223372036854775807)"});
  run.refuses("term ‖k‖∞ = 2^48", [&] { (void)Trig1(0.0, {{{k48}, c}}); }, {"281474976710656", "below 2^48"});
  run.refuses("term coefficient NaN", [&] { (void)Trig1(0.0, {{{1}, c}, {{2}, {kNaN, 0.0}}}); }, {"term 1", "coefficient"});
  run.refuses("term coefficient (0, inf)", [] { (void)Trig1(0.0, {{{1}, {0.0, kInf}}}); }, {"term 0", "inf"});
  run.refuses("two terms of 1e308: ℓ1 overflows", [] { (void)Trig1(0.0, {{{1}, 1e308}, {{2}, 1e308}}); }, {"overflows"});
  run.refuses("merged terms ±k overflow", [] { (void)Trig1(0.0, {{{1}, kMaxDouble}, {{-1}, kMaxDouble}}); }, {"overflows"});
  run.refuses("mean 1e200: ∫f² overflows", [] { (void)Trig1(1e200, {}); }, {"overflows", "mean"});
  run.refuses("random band 0", [] { (void)Trig1::random(0, 1); }, {"band = 0"});
  run.refuses("random band -5", [] { (void)Trig2::random(-5, 1); }, {"band = -5"});
  run.refuses("random band INT64_MAX", [] { (void)Trig1::random(kMax, 1); }, {"9223372036854775807", "below 2^48"});
  run.refuses("random 1-D band 2^47 before enumerating", [] { (void)Trig1::random(std::int64_t{1} << 47, 1); },
              {"band = 140737488355328", "memory"});
  run.refuses("random 3-D band 2^20 before enumerating", [] { (void)TrigonometricPolynomial<3>::random(std::int64_t{1} << 20, 1); },
              {"band = 1048576", "memory"});
  run.refuses("power law α NaN", [] { (void)integrands::power_law<2>(kNaN, 4, 1); }, {"α = nan"});
  run.refuses("power law α -1", [] { (void)integrands::power_law<2>(-1.0, 4, 1); }, {"α = -1"});
  run.refuses("power law cutoff 0", [] { (void)integrands::power_law<2>(1.0, 0, 1); }, {"cutoff 0"});
  run.refuses("power law cutoff INT64_MAX", [] { (void)integrands::power_law<1>(1.0, kMax, 1); }, {"cutoff", "9223372036854775807"});
  run.refuses("power law 2-D cutoff 2^30 before enumerating", [] { (void)integrands::power_law<2>(1.0, std::int64_t{1} << 30, 1); },
              {"cutoff = 1073741824", "memory"});
  run.refuses("power law amplitude inf", [] { (void)integrands::power_law<1>(1.0, 3, 1, kInf); }, {"amplitude inf"});
  const Trig1 f(0.5, {{{3}, c}, {{-7}, {0.0, 0.5}}});
  run.refuses("tail_bound(-1)", [&] { (void)f.tail_bound(-1); }, {"K = -1"});
  run.refuses("tail_bound(INT64_MIN)", [&] { (void)f.tail_bound(kMin); }, {"K = -9223372036854775808"});
  run.refuses("half-space enumeration band -1", [] { Trig1::for_each_half_space_frequency(-1, [](const Frequency<1>&) {}); },
              {"band -1"});
  run.refuses("half-space enumeration band 2^48", [] { Trig2::for_each_half_space_frequency(k48, [](const Frequency<2>&) {}); },
              {"band 281474976710656"});

  run.holds("coefficients at INT64_MIN, INT64_MAX, ±2^48 are 0; at ±k the terms", [&] {
    return f.coefficient({kMin}) == 0.0 && f.coefficient({kMax}) == 0.0 && f.coefficient({k48}) == 0.0 &&
           f.coefficient({-k48}) == 0.0 && f.coefficient({3}) == c && f.coefficient({-3}) == std::conj(c) &&
           f.coefficient({7}) == std::complex<double>(0.0, -0.5) && f.coefficient({0}) == 0.5;
  });
  run.holds("2-D coefficient at (INT64_MIN, INT64_MIN) is 0", [] {
    const Trig2 g(1.0, {{{1, -1}, 0.25}});
    return g.coefficient({kMin, kMin}) == 0.0 && g.coefficient({-1, 1}) == 0.25;
  });
  run.holds("a term at ‖k‖∞ = 2^48 − 1: value against the exact phase", [] {
    const std::int64_t k = k48 - 1;
    const std::complex<double> a(0.3, 0.4);
    const Trig1 g(0.0, {{{k}, a}});
    const double x = 0.1234567;
    // f(x) = 2 Re(a e^{2πikx}); the phase rounds once (2^-53 turns): error ≤ 2|a|·2π·2^-53 + a few ulps.
    const std::complex<long double> e = std::conj(phasor(oracle::turns(k, x)));
    const long double expected = 2.0L * (a.real() * e.real() - a.imag() * e.imag());
    return g.band() == k && std::abs(g(Point<1>(x)) - expected) <= 2 * std::abs(a) * 2 * M_PI * kU + 8 * kU;
  });
  run.holds("tail_bound: 0 at INT64_MAX, Σ|f̂| at 0, the top term below the band", [&] {
    const long double l1 = 2.0L * (std::abs(std::complex<long double>(0.25L, -0.125L)) + 0.5L);
    const double t0 = f.tail_bound(0), t6 = f.tail_bound(6);
    return f.tail_bound(kMax) == 0.0 && f.tail_bound(7) == 0.0 && t0 >= l1 && t0 <= l1 * (1 + 1e-14) && t6 >= 1.0 &&
           t6 <= 1.0 + 1e-14;
  });
  run.holds("squared_norm with coefficients of 1e150", [] {
    const Trig1 g(1e150, {{{1}, 1e150}, {{2}, {0.0, -1e150}}});
    const long double expected = 1e300L + 2.0L * 1e300L + 2.0L * 1e300L;
    return std::abs(g.squared_norm() - expected) <= 1e-15L * expected && std::isfinite(g.l1_norm());
  });
  run.holds("random(1, UINT64_MAX): Σ_{k≠0} |f̂(k)| = 1", [] {
    const Trig1 g = Trig1::random(1, kU64Max, -3.0);
    const long double s = 2.0L * std::abs(std::complex<long double>(g.coefficient({1}).real(), g.coefficient({1}).imag()));
    return std::abs(s - 1.0L) <= 4 * kU && g.integral() == -3.0 && g.terms().size() == 1;
  });
  run.holds("random 2-D band 3: 24 terms, ℓ1 = 1, deterministic", [] {
    const Trig2 a = Trig2::random(3, 12345), b = Trig2::random(3, 12345);
    bool same = a.terms().size() == 24;
    for (std::size_t i = 0; same && i < a.terms().size(); ++i) same = a.terms()[i].coefficient == b.terms()[i].coefficient;
    return same && std::abs(a.l1_norm() - 1.0) <= 1e-14;
  });
  run.holds("power law α = 0: every |f̂(k)| = amplitude inside the cutoff", [] {
    const Trig1 g = integrands::power_law<1>(0.0, 5, 9, 2.0);
    for (std::int64_t k = -5; k <= 5; ++k)
      if (k != 0 && std::abs(std::abs(g.coefficient({k})) - 2.0) > 4 * kU) return false;
    return g.coefficient({6}) == 0.0 && g.band() == 5;
  });
  run.holds("power law α = 1e6: |k| = 1 keeps the amplitude, |k| ≥ 2 underflows to 0", [] {
    const Trig2 g = integrands::power_law<2>(1e6, 3, 4);
    return std::abs(std::abs(g.coefficient({1, 0})) - 1.0) <= 4 * kU && g.coefficient({2, 0}) == 0.0 &&
           g.coefficient({1, 1}) == 0.0;
  });
  run.holds("half-space enumeration: band 0 visits none, 2-D band 2 visits (25 − 1)/2", [] {
    int none = 0, some = 0;
    Trig1::for_each_half_space_frequency(0, [&](const Frequency<1>&) { ++none; });
    Trig2::for_each_half_space_frequency(2, [&](const Frequency<2>& k) { some += max_norm<2>(k) <= 2 ? 1 : 100; });
    return none == 0 && some == 12;
  });
  run.holds("values are periodic, also at x = 1e300 (an integer: f(0))", [&] {
    const Trig2 g = Trig2::random(4, 8);
    const double at = g(Point<2>(0.25, 0.625));
    return std::abs(g(Point<2>(3.25, -0.375)) - at) <= 8 * kU && g(Point<2>(1e300, -1e300)) == g(Point<2>(0.0, 0.0)) &&
           f(Point<1>(0x1.0p60 + 0.0)) == f(Point<1>(0.0));
  });
  run.holds("a constant: band 0, tail 0, f = mean everywhere", [] {
    const Trig2 g(-2.5, {});
    return g.band() == 0 && g.tail_bound(0) == 0.0 && g(Point<2>(0.3, 0.9)) == -2.5 && g.squared_norm() == 6.25;
  });
  run.report();
}

TEST_CASE("integrand battery: periodized Gaussians", "[battery][integrands]") {
  battery::Run run("integrands/gaussian");
  using G1 = Gaussian<1>;
  using G2 = Gaussian<2>;
  using G3 = Gaussian<3>;
  const Point<1> c1(0.3);
  const Point<2> c2(0.3, 0.7);

  run.refuses("center 1", [] { (void)G1::isotropic(Point<1>(1.0), 0.1); }, {"center component 0 is 1"});
  run.refuses("center NaN", [] { (void)G2::isotropic(Point<2>(0.5, kNaN), 0.1); }, {"center component 1", "nan"});
  run.refuses("sigma 0", [&] { (void)G1::isotropic(c1, 0.0); }, {"sigma 0"});
  run.refuses("sigma -1", [&] { (void)G1::isotropic(c1, -1.0); }, {"sigma -1"});
  run.refuses("sigma NaN", [&] { (void)G1::isotropic(c1, kNaN); }, {"sigma nan"});
  run.refuses("sigma inf", [&] { (void)G1::isotropic(c1, kInf); }, {"sigma inf"});
  run.refuses("sigma 1e200: σ² overflows", [&] { (void)G1::isotropic(c1, 1e200); }, {"sigma", "overflows"});
  run.refuses("sigma 1e-200: σ² underflows", [&] { (void)G1::isotropic(c1, 1e-200); }, {"sigma", "underflows"});
  run.refuses("covariance with inf", [&] { (void)G2(c2, matrix(1.0, kInf, kInf, 1.0)); }, {"entry (0, 1)", "inf"});
  run.refuses("asymmetric covariance", [&] { (void)G2(c2, matrix(1.0, 0.5, 0.25, 1.0)); }, {"symmetric", "0.5", "0.25"});
  run.refuses("zero covariance", [&] { (void)G2(c2, Eigen::Matrix2d::Zero()); }, {"zero"});
  // [[1, 2], [2, 1]] has the eigenvalues 3 and -1 exactly (1 ± 2).
  run.refuses("indefinite covariance", [&] { (void)G2(c2, matrix(1.0, 2.0, 2.0, 1.0)); },
              {"positive definite", "least eigenvalue is -1"});
  run.refuses("singular covariance", [&] { (void)G2(c2, matrix(1.0, 1.0, 1.0, 1.0)); }, {"covariance"});
  run.refuses("3-D σ = 1e-120: integral underflows", [] { (void)G3::isotropic(Point<3>(0.5, 0.5, 0.5), 1e-120); },
              {"integral", "normal double"});
  run.refuses("diag(1e-8, 1e8): too anisotropic to evaluate", [&] { (void)G2(c2, matrix(1e-8, 0.0, 0.0, 1e8)); },
              {"anisotropic", "2^20"});
  const G1 g = G1::isotropic(c1, 0.05);
  const G2 h = G2::isotropic(c2, 0.05);
  run.refuses("coefficient at 2^48 + 1", [&] { (void)g.coefficient({k48 + 1}); }, {"281474976710657", "2^48"});
  run.refuses("coefficient at INT64_MIN", [&] { (void)g.coefficient({kMin}); }, {"9223372036854775808"});
  run.refuses("2-D coefficient at (0, INT64_MAX)", [&] { (void)h.coefficient({0, kMax}); }, {"(0, 9223372036854775807)"});
  run.refuses("tail_bound(-1)", [&] { (void)g.tail_bound(-1); }, {"K = -1"});
  run.refuses("tail_bound(INT64_MIN)", [&] { (void)h.tail_bound(kMin); }, {"K = -9223372036854775808"});

  // σ = 1e-10 overflowed the mode count (an int) and returned a wrong value.
  run.holds("σ = 1e-10: f(c) = 1, f(c + σ) = e^{-1/2}, I = √(2π)σ", [] {
    const G1 n = G1::isotropic(Point<1>(0.5), 1e-10);
    const long double I = std::sqrt(2.0L * kPi) * 1e-10L;
    return n(Point<1>(0.5)) == 1.0 && std::abs(n(Point<1>(0.5 + 1e-10)) - std::exp(-0.5L)) <= 1e-6L &&
           std::abs(n.integral() - I) <= 4 * kU * I && n(Point<1>(0.0)) == 0.0;
  });
  run.holds("σ = 1e-9 (2-D): f(c) = 1 and f̂(1000, 0) against the closed form", [] {
    const G2 n = G2::isotropic(Point<2>(0.3, 0.7), 1e-9);
    const long double I = 2.0L * kPi * 1e-18L;
    const std::complex<long double> expected =
        I * std::exp(-2.0L * kPi * kPi * 1e6L * 1e-18L) * phasor(oracle::turns(std::int64_t{1000}, 0.3));
    return n(Point<2>(0.3, 0.7)) == 1.0 && distance(n.coefficient({1000, 0}), expected) <= 1e-14L * I &&
           n.coefficient({k48, k48}) == 0.0;
  });
  // σ = 3e8 overflowed the image count.
  run.holds("σ = 1e9: f(x) = I everywhere within 4 ulps", [] {
    const G1 w = G1::isotropic(Point<1>(0.5), 1e9);
    const long double I = std::sqrt(2.0L * kPi) * 1e9L;
    return std::abs(w(Point<1>(0.1)) - I) <= 4 * kU * I && std::abs(w(Point<1>(0.5)) - I) <= 4 * kU * I;
  });
  run.holds("σ = 3e8 (2-D): f(x) = I = 2πσ²", [] {
    const G2 w = G2::isotropic(Point<2>(0.5, 0.5), 3e8);
    const long double I = 2.0L * kPi * 9e16L;
    return std::abs(w(Point<2>(0.9, 0.1)) - I) <= 8 * kU * I;
  });
  run.holds("σ = 1e100: I = √(2π)·1e100, f = I", [] {
    const G1 w = G1::isotropic(Point<1>(0.0), 1e100);
    const long double I = std::sqrt(2.0L * kPi) * 1e100L;
    return std::abs(w.integral() - I) <= 4 * kU * I && std::abs(w(Point<1>(0.75)) - I) <= 8 * kU * I;
  });
  run.holds("σ = 1e-150 (2-D) is accepted: f(c) = 1, I = 2π·1e-300", [] {
    const G2 n = G2::isotropic(Point<2>(0.5, 0.5), 1e-150);
    const long double I = 2.0L * kPi * 1e-300L;
    return n(Point<2>(0.5, 0.5)) == 1.0 && std::abs(n.integral() - I) <= 8 * kU * I;
  });
  // Σ_k |f̂(k)| = Σ_k f̂(k) e^{2πik·c} = f(c) = 1 for σ ≪ 1: the tail beyond K = 0 is 1 − I.
  run.holds("tail_bound(0) at σ = 1e-10 is at least 1 − I and finite", [] {
    const G1 n = G1::isotropic(Point<1>(0.5), 1e-10);
    const double t = n.tail_bound(0);
    return t >= 1.0 - n.integral() && t <= 1.01;
  });
  run.holds("tail_bound(0) at σ = 1e-150 (2-D) is at least 1 − I and finite", [] {
    const G2 n = G2::isotropic(Point<2>(0.5, 0.5), 1e-150);
    const double t = n.tail_bound(0);
    return std::isfinite(t) && t >= 1.0 - n.integral();
  });
  run.holds("tail_bound(2^20) at σ = 1e-7 (beyond the summed 2^16) is at least the brute tail", [] {
    const G1 n = G1::isotropic(Point<1>(0.5), 1e-7);
    const std::int64_t K = std::int64_t{1} << 20;
    // Σ_{|k|≤K} |f̂(k)| by brute force; the rest of Σ|f̂| = f(c) = 1 is the tail.
    oracle::LongSum inside;
    for (std::int64_t k = -K; k <= K; ++k) inside.add(std::abs(n.coefficient({k})));
    const double t = n.tail_bound(K);
    return std::isfinite(t) && t >= static_cast<double>(1.0L - inside.value()) * (1 - 1e-12);
  });
  run.holds("tail_bound(INT64_MAX) at σ = 1e-10 is 0 within 2^-990, no hang", [] {
    const double t = G1::isotropic(Point<1>(0.5), 1e-10).tail_bound(kMax);
    return t >= 0.0 && t <= 0x1.0p-990;
  });
  run.holds("3-D tail_bound(2^48) at σ = 0.1 is 0 within 2^-990", [] {
    const double t = G3::isotropic(Point<3>(0.1, 0.2, 0.3), 0.1).tail_bound(k48);
    return t >= 0.0 && t <= 0x1.0p-990;
  });
  run.holds("tail_bound(0) at σ = 1e100 is finite and tiny", [] {
    const double t = G2::isotropic(Point<2>(0.1, 0.2), 1e100).tail_bound(0);
    return t >= 0.0 && t <= 1e-290;
  });
  run.holds("coefficient at k = ±2^48 for σ = 1e-15 against the exact phase", [] {
    const G1 n = G1::isotropic(Point<1>(0.3), 1e-15);
    const long double I = std::sqrt(2.0L * kPi) * 1e-15L, q = 0x1.0p96L * 1e-30L;
    const long double modulus = I * std::exp(-2.0L * kPi * kPi * q);
    // exp of an argument of 1.56 within a few ulps, the phase within 2^-53 turns.
    const long double tolerance = modulus * (16 * kU + 2 * kPi * kU);
    return distance(n.coefficient({k48}), modulus * phasor(oracle::turns(0x1.0p48, 0.3))) <= tolerance &&
           distance(n.coefficient({-k48}), modulus * phasor(oracle::turns(-0x1.0p48, 0.3))) <= tolerance;
  });
  run.holds("f is periodic: f(x + 1) = f(x) within 4 ulps", [&] {
    return std::abs(g(Point<1>(1.32)) - g(Point<1>(0.32))) <= 4 * kU && std::abs(g(Point<1>(-0.68)) - g(Point<1>(0.32))) <= 4 * kU;
  });
  run.holds("f at x = ±1e300 is f(0) (both evaluations: images and series)", [] {
    const G1 narrow = G1::isotropic(Point<1>(0.1), 0.01), wide = G1::isotropic(Point<1>(0.1), 2.0);
    return narrow(Point<1>(1e300)) == narrow(Point<1>(0.0)) && wide(Point<1>(-1e300)) == wide(Point<1>(0.0));
  });
  run.holds("diag(1e-4, 100) is accepted: f(c) = θ(1/200) = Σ_n e^{−n²/200}", [] {
    const G2 a(Point<2>(0.5, 0.5), matrix(1e-4, 0.0, 0.0, 100.0));
    oracle::LongSum theta;
    for (int n = -400; n <= 400; ++n) theta.add(std::exp(-n * n / 200.0L));
    return std::abs(a(Point<2>(0.5, 0.5)) - theta.value()) <= 1e-13L * theta.value();
  });
  run.report();
}

TEST_CASE("integrand battery: boxes, steps and disks", "[battery][integrands]") {
  battery::Run run("integrands/step_disk");
  run.refuses("box a = NaN", [] { (void)Box(kNaN, 0.5); }, {"box start a = nan"});
  run.refuses("box a = -0.1", [] { (void)Box(-0.1, 0.5); }, {"a = -0.1 "});
  run.refuses("box a = 1", [] { (void)Box(1.0, 0.5); }, {"a = 1"});
  run.refuses("box b = 1.5", [] { (void)Box(0.2, 1.5); }, {"b = 1.5"});
  run.refuses("box b = NaN", [] { (void)Box(0.2, kNaN); }, {"b = nan"});
  run.refuses("box a = b", [] { (void)Box(0.3, 0.3); }, {"a = b", "empty"});
  run.refuses("box [0, 1) is the whole torus", [] { (void)Box(0.0, 1.0); }, {"whole torus"});
  run.refuses("step at 1", [] { (void)integrands::step(1.0); }, {"a = 1"});
  run.refuses("step at 0 is the constant 1", [] { (void)integrands::step(0.0); }, {"whole torus"});
  const Box box(0.8, 0.15);
  run.refuses("box coefficient at 2^48 + 1", [&] { (void)box.coefficient({k48 + 1}); }, {"box", "281474976710657"});
  run.refuses("box coefficient at INT64_MIN", [&] { (void)box.coefficient({kMin}); }, {"9223372036854775808"});
  run.refuses("disk center NaN", [] { (void)Disk(Point<2>(0.5, kNaN), 0.1); }, {"center component 1", "nan"});
  run.refuses("disk center -0.5", [] { (void)Disk(Point<2>(-0.5, 0.5), 0.1); }, {"center component 0 is -0.5"});
  run.refuses("disk radius 0.5", [] { (void)Disk(Point<2>(0.5, 0.5), 0.5); }, {"radius 0.5"});
  run.refuses("disk radius 0", [] { (void)Disk(Point<2>(0.5, 0.5), 0.0); }, {"radius 0"});
  run.refuses("disk radius NaN", [] { (void)Disk(Point<2>(0.5, 0.5), kNaN); }, {"radius nan"});
  run.refuses("disk radius -0.1", [] { (void)Disk(Point<2>(0.5, 0.5), -0.1); }, {"radius -0.1"});
  const Disk disk(Point<2>(0.95, 0.3), 0.3);
  run.refuses("disk coefficient at (INT64_MAX, 0)", [&] { (void)disk.coefficient({kMax, 0}); }, {"disk", "(9223372036854775807, 0)"});
  run.refuses("disk coefficient at (0, -2^48 − 1)", [&] { (void)disk.coefficient({0, -k48 - 1}); }, {"(0, -281474976710657)"});

  run.holds("box [0, denorm_min): I = denorm_min, |f̂(1)| tiny", [] {
    const Box b(0.0, kDenormMin);
    return b.integral() == kDenormMin && std::abs(b.coefficient({1})) <= 1e-320 && b(Point<1>(0.0)) == 1.0 &&
           b(Point<1>(1e-300)) == 0.0;
  });
  run.holds("box of one ulp at 1/2: I = 2^-53 exactly", [] {
    const double b = std::nextafter(0.5, 1.0);
    const Box x(0.5, b);
    return x.integral() == 0x1.0p-53 && x(Point<1>(0.5)) == 1.0 && x(Point<1>(b)) == 0.0;
  });
  run.holds("box wrapping from the last double below 1 to 0: I = 2^-53", [] {
    const Box x(kBelowOne, 0.0);
    return x.integral() == 0x1.0p-53 && x(Point<1>(kBelowOne)) == 1.0 && x(Point<1>(0.0)) == 0.0;
  });
  run.holds("box coefficients at k = ±2^48 against exact phases", [&] {
    // |f̂| ≤ 1/(π 2^48); two phasors within 2π·2^-53 + 2 ulps each, divided by 2π|k|.
    const long double tolerance = 4 * (2 * kPi + 2) * kU / (2 * kPi * 0x1.0p48L);
    return distance(box.coefficient({k48}), box_coefficient(0.8, 0.15, k48)) <= tolerance &&
           distance(box.coefficient({-k48}), box_coefficient(0.8, 0.15, -k48)) <= tolerance;
  });
  run.holds("box coefficient at k = 2^48 − 1", [&] {
    const long double tolerance = 4 * (2 * kPi + 2) * kU / (2 * kPi * 0x1.0p48L);
    return distance(box.coefficient({k48 - 1}), box_coefficient(0.8, 0.15, k48 - 1)) <= tolerance;
  });
  run.holds("box values are periodic outside [0, 1)", [&] {
    return box(Point<1>(1.05)) == 1.0 && box(Point<1>(-0.1)) == 1.0 && box(Point<1>(-0.5)) == 0.0 &&
           box(Point<1>(7.5)) == 0.0 && box(Point<1>(-1e-20)) == box(Point<1>(0.0));
  });
  run.holds("disk r = 1e-200: the zero function (f, I, f̂ within 2^-1074)", [] {
    const Disk d(Point<2>(0.5, 0.5), 1e-200);
    return d.integral() == 0.0 && d(Point<2>(0.5, 0.5)) == 0.0 && std::abs(d.coefficient({1, 0})) <= kDenormMin;
  });
  run.holds("disk r just below 1/2: I = πr²", [] {
    const double r = std::nextafter(0.5, 0.0);
    const Disk d(Point<2>(0.5, 0.5), r);
    const long double I = kPi * r * r;
    return std::abs(d.integral() - I) <= 4 * kU * I && d(Point<2>(0.5, 0.01)) == 1.0 && d(Point<2>(0.01, 0.01)) == 0.0;
  });
  run.holds("disk coefficient at (2^48, 2^48) under the Bessel envelope r√(2/(πx))/|k|", [&] {
    const long double norm = std::sqrt(2.0L) * 0x1.0p48L, x = 2 * kPi * 0.3L * norm;
    const std::complex<double> v = disk.coefficient({k48, k48});
    return std::isfinite(v.real()) && std::isfinite(v.imag()) &&
           std::abs(v) <= 1.01L * 0.3L * std::sqrt(2.0L / (kPi * x)) / norm;
  });
  run.holds("disk values are periodic (across the seam too)", [&] {
    return disk(Point<2>(1.05, 0.3)) == disk(Point<2>(0.05, 0.3)) && disk(Point<2>(1.05, 0.3)) == 1.0 &&
           disk(Point<2>(-0.05, -0.7)) == 1.0 && disk(Point<2>(0.5, 1e300)) == disk(Point<2>(0.5, 0.0));
  });
  run.report();
}

TEST_CASE("integrand battery: separable products", "[battery][integrands]") {
  battery::Run run("integrands/separable");
  const auto a = Gaussian<1>::isotropic(Point<1>(0.2), 0.05);
  const Trig1 big(1e154, {});  // ∫f² = 1e308: representable alone
  run.refuses("three factors of 1e154: the integral overflows", [&] { (void)integrands::separable(big, big, big); },
              {"integrals", "overflows"});
  run.refuses("two factors of 1e154: ∫f² overflows", [&] { (void)integrands::separable(big, big); }, {"∫f_j²", "overflows"});
  const auto f = integrands::separable(a, a);
  run.refuses("tail_bound(-3)", [&] { (void)f.tail_bound(-3); }, {"K = -3"});
  run.refuses("a factor's NaN tail bound", [&] { (void)integrands::separable(a, BadTail{kNaN}).tail_bound(2); },
              {"factor 1", "nan", "K = 2"});
  run.refuses("a factor's negative tail bound", [&] { (void)integrands::separable(BadTail{-1.0}, a).tail_bound(0); },
              {"factor 0", "-1"});
  run.refuses("coefficient with a component past 2^48", [&] { (void)f.coefficient({0, std::int64_t{1} << 49}); },
              {"Gaussian", "562949953421312"});

  run.holds("tail_bound(INT64_MAX) of Gaussian × Gaussian is 0 within 2^-990", [&] {
    const double t = f.tail_bound(kMax);
    return t >= 0.0 && t <= 0x1.0p-990;
  });
  run.holds("tail_bound(0) is at least the brute tail over ‖k‖∞ ≤ 40", [&] {
    oracle::LongSum s;
    for (std::int64_t i = -40; i <= 40; ++i)
      for (std::int64_t j = -40; j <= 40; ++j)
        if (i != 0 || j != 0) s.add(std::abs(f.coefficient({i, j})));
    return f.tail_bound(0) >= static_cast<double>(s.value());
  });
  run.holds("tail_bound(2^17) of σ = 1e-7 factors (past the summed 2^16) is at least 1 − A²", [] {
    // A = Σ_{|n|≤K} |ĝ(n)|, A + T = Σ|ĝ| = g(c) = 1, so the exact tail is (A + T)² − A² = 1 − A².
    const auto n = Gaussian<1>::isotropic(Point<1>(0.5), 1e-7);
    const std::int64_t K = std::int64_t{1} << 17;
    oracle::LongSum A;
    for (std::int64_t k = -K; k <= K; ++k) A.add(std::abs(n.coefficient({k})));
    const double t = integrands::separable(n, n).tail_bound(K);
    return std::isfinite(t) && t >= static_cast<double>(1.0L - A.value() * A.value()) * (1 - 1e-12);
  });
  run.holds("trigonometric factors: coefficient at (INT64_MIN, 0) is 0, tail at INT64_MAX within 2^-990", [] {
    const Trig1 t(1.0, {{{2}, 0.25}});
    const auto g = integrands::separable(t, t);
    const double tail = g.tail_bound(kMax);
    return g.coefficient({kMin, 0}) == 0.0 && g.coefficient({2, -2}) == 0.0625 && tail >= 0.0 && tail <= 0x1.0p-990;
  });
  run.holds("an infinite factor tail beside a zero factor gives +inf, not NaN", [] {
    const Trig1 zero(0.0, {});
    return integrands::separable(zero, BadTail{kInf}).tail_bound(1) == kInf;
  });
  run.holds("box × Gaussian: values periodic, coefficient the product", [&] {
    const auto g = integrands::separable(Box(0.25, 0.75), a);
    return g(Point<2>(1.5, 0.2)) == g(Point<2>(0.5, 0.2)) && g(Point<2>(0.5, 0.2)) == a(Point<1>(0.2)) &&
           g.coefficient({3, 1}) == Box(0.25, 0.75).coefficient({3}) * a.coefficient({1});
  });
  run.report();
}

TEST_CASE("integrand battery: callables and sampled integrands", "[battery][integrands]") {
  battery::Run run("integrands/callable_sampled");
  using Fn1 = std::function<double(const Point<1>&)>;
  using Fn2 = std::function<double(const Point<2>&)>;
  double (*null_pointer)(const Point<2>&) = nullptr;
  const auto cosine = [](const Point<1>& x) { return std::cos(2 * M_PI * x[0]); };

  run.refuses("callable of an empty std::function", [] { (void)integrands::callable<1>(Fn1{}); }, {"empty"});
  run.refuses("callable of a null function pointer", [&] { (void)integrands::callable<2>(null_pointer); }, {"empty"});
  run.refuses("callable with an empty std::function and an integral", [] { (void)integrands::callable<2>(Fn2{}, 1.0); }, {"empty"});
  run.refuses("callable integral NaN", [&] { (void)integrands::callable<1>(cosine, kNaN); }, {"integral nan"});
  run.refuses("callable integral inf", [&] { (void)integrands::callable<1>(cosine, kInf); }, {"integral inf"});
  run.refuses("callable returning NaN names the point", [] {
    const auto f = integrands::callable<1>([](const Point<1>& x) { return x[0] > 0.2 ? kNaN : 1.0; });
    (void)f(Point<1>(0.25));
  }, {"nan", "x = (0.25)"});
  run.refuses("callable returning -inf names the point", [] {
    const auto f = integrands::callable<2>([](const Point<2>&) { return -kInf; }, 0.0);
    (void)f(Point<2>(0.5, 0.125));
  }, {"-inf", "(0.5, 0.125)"});
  run.refuses("sampled of an empty std::function", [] { (void)integrands::sampled<1>(Fn1{}, 4); }, {"empty"});
  run.refuses("sampled K = -1", [&] { (void)integrands::sampled<1>(cosine, -1); }, {"K = -1"});
  run.refuses("sampled K = INT64_MAX", [&] { (void)integrands::sampled<1>(cosine, kMax); }, {"K = 9223372036854775807"});
  run.refuses("sampled K = 2^29 (2M + 1 past FFTW's int)", [&] { (void)integrands::sampled<1>(cosine, std::int64_t{1} << 29); },
              {"K = 536870912"});
  run.refuses("sampled M = -5", [&] { (void)integrands::sampled<1>(cosine, 2, -5); }, {"M = -5"});
  run.refuses("sampled M = 4 ≤ 2K", [&] { (void)integrands::sampled<1>(cosine, 2, 4); }, {"M = 4, K = 2"});
  run.refuses("sampled M = 2^31: 2M + 1 is no int", [&] { (void)integrands::sampled<1>(cosine, 1, std::int64_t{1} << 31); },
              {"M = 2147483648", "4294967297"});
  run.refuses("sampled M = INT64_MAX", [&] { (void)integrands::sampled<1>(cosine, 1, kMax); }, {"M = 9223372036854775807"});
  run.refuses("sampled 3-D M = 2^20 past the address space", [] {
    (void)integrands::sampled<3>([](const Point<3>&) { return 1.0; }, 1, std::int64_t{1} << 20);
  }, {"sampled integrand's grid", "1152921504606846976"});
  run.refuses("sampled f NaN at a sample names it", [] {
    (void)integrands::sampled<1>([](const Point<1>& x) { return x[0] == 0.5 ? kNaN : 1.0; }, 1, 8);
  }, {"nan", "x = (0.5)", "8-point grid"});
  run.refuses("sampled 2-D f inf at a sample names it", [] {
    (void)integrands::sampled<2>([](const Point<2>& x) { return x[0] == 0.25 && x[1] == 0.75 ? kInf : 0.0; }, 1, 8);
  }, {"inf", "(0.25, 0.75)"});
  const auto s = integrands::sampled<1>([](const Point<1>& x) { return x[0] > 0.95 ? kNaN : std::cos(2 * M_PI * x[0]); }, 3, 8);
  run.refuses("sampled coefficient beyond the band", [&] { (void)s.coefficient({4}); }, {"(4)", "K = 3"});
  run.refuses("sampled coefficient at INT64_MIN", [&] { (void)s.coefficient({kMin}); }, {"9223372036854775808"});
  run.refuses("sampled value NaN off the samples", [&] { (void)s(Point<1>(0.97)); }, {"nan", "(0.97)"});

  run.holds("sampled cos 2πx: f̂(±1) = 1/2, aliasing ≈ 0", [&] {
    const auto c = integrands::sampled<1>(cosine, 3);
    return std::abs(c.coefficient({1}) - 0.5) <= 1e-15 && std::abs(c.coefficient({-1}) - 0.5) <= 1e-15 &&
           std::abs(c.coefficient({0})) <= 1e-15 && c.aliasing_estimate() <= 1e-15 && c.samples_per_axis() == 33;
  });
  run.holds("sampled K = 0, M = 1: the constant", [] {
    const auto c = integrands::sampled<2>([](const Point<2>&) { return 2.5; }, 0, 1);
    return c.integral() == 2.5 && c.aliasing_estimate() == 0.0 && c.samples_per_axis() == 3;
  });
  run.holds("callable at points outside [0, 1) is evaluated as given", [] {
    const auto f = integrands::callable<1>([](const Point<1>& x) { return x[0]; });
    return f(Point<1>(1.5)) == 1.5 && f(Point<1>(-7.0)) == -7.0;
  });
  run.holds("callable of a function pointer", [] {
    double (*p)(const Point<2>&) = [](const Point<2>& x) { return x[0] * x[1]; };
    const auto f = integrands::callable<2>(p, 0.25);
    return f(Point<2>(0.5, 0.5)) == 0.25 && f.integral() == 0.25;
  });
  run.report();
}

TEST_CASE("integrand battery: sweep families", "[battery][integrands]") {
  battery::Run run("integrands/random_families");
  using integrands::BilinearRamp;
  using integrands::HalfPlane;
  const Point<2> center(0.5, 0.5);
  constexpr std::uint64_t past = RandomStream::max_realization + 1;

  run.refuses("half-plane normal (0, 0)", [&] { (void)HalfPlane(Point<2>(0.0, -0.0), center); }, {"normal", "non-zero"});
  run.refuses("half-plane normal (NaN, 1)", [&] { (void)HalfPlane(Point<2>(kNaN, 1.0), center); }, {"normal (nan, 1)"});
  run.refuses("half-plane normal (inf, 0)", [&] { (void)HalfPlane(Point<2>(kInf, 0.0), center); }, {"normal (inf, 0)"});
  run.refuses("half-plane point (0.5, inf)", [] { (void)HalfPlane(Point<2>(1.0, 0.0), Point<2>(0.5, kInf)); }, {"point (0.5, inf)"});
  run.refuses("half-plane angle NaN", [&] { (void)HalfPlane::with_angle(kNaN, center); }, {"angle nan"});
  const HalfPlane hp(Point<2>(1.0, 0.0), Point<2>(0.25, 0.5));
  run.refuses("half-plane vertex -1", [&] { (void)hp.vertex(-1); }, {"vertex -1"});
  run.refuses("half-plane vertex INT_MAX", [&] { (void)hp.vertex(INT_MAX); }, {"vertex 2147483647", "has 4"});
  run.refuses("half-plane coefficient at (2^48 + 1, 0)", [&] { (void)hp.coefficient({k48 + 1, 0}); }, {"half-plane", "281474976710657"});
  run.refuses("half-plane coefficient at (INT64_MIN, INT64_MIN)", [&] { (void)hp.coefficient({kMin, kMin}); },
              {"-9223372036854775808"});
  run.refuses("ramp coefficient NaN", [] { (void)BilinearRamp(kNaN, 0, 0, 0); }, {"finite", "nan"});
  run.refuses("ramp values overflow", [] { (void)BilinearRamp(kMaxDouble, kMaxDouble, 0, 0); }, {"overflow"});
  run.refuses("ramp ∫f² overflows", [] { (void)BilinearRamp(0, 0, 0, 1e160); }, {"∫f²", "overflow"});
  run.refuses("random half-plane index 2^48", [] { (void)integrands::RandomHalfPlane{}(past); }, {"281474976710656", "2^48 − 1"});
  run.refuses("random half-plane index UINT64_MAX", [] { (void)integrands::RandomHalfPlane{kU64Max}(kU64Max); },
              {"18446744073709551615"});
  run.refuses("random Gaussian sigma_min > sigma_max", [] { (void)integrands::RandomGaussian{1, 0.3, 0.1}(0); }, {"sigma_min"});
  run.refuses("random Gaussian sigma_min NaN", [] { (void)integrands::RandomGaussian{1, kNaN, 0.1}(0); }, {"nan"});
  run.refuses("random Gaussian sigma_max inf", [] { (void)integrands::RandomGaussian{1, 0.1, kInf}(0); }, {"inf"});
  run.refuses("random Gaussian ratio 10^7", [] { (void)integrands::RandomGaussian{1, 1e-4, 1e3}(0); }, {"ratio", "10^6"});
  run.refuses("random Gaussian [1e-3, 1e3]: too anisotropic", [] { (void)integrands::RandomGaussian{1, 1e-3, 1e3}(0); },
              {"random Gaussian scales", "anisotropic"});
  run.refuses("random Gaussian [1e-200, 1e-195]: σ² underflows", [] { (void)integrands::RandomGaussian{1, 1e-200, 1e-195}(0); },
              {"random Gaussian scales", "underflows"});
  run.refuses("random Gaussian [1e200, 1e201]: σ² overflows", [] { (void)integrands::RandomGaussian{1, 1e200, 1e201}(0); },
              {"random Gaussian scales", "overflows"});
  run.refuses("random Gaussian index 2^48", [] { (void)integrands::RandomGaussian{}(past); }, {"281474976710656"});
  run.refuses("random disk radius_min 0", [] { (void)integrands::RandomDisk{1, 0.0, 0.3}(0); }, {"radius_min"});
  run.refuses("random disk radius_max 0.5", [] { (void)integrands::RandomDisk{1, 0.1, 0.5}(0); }, {"0.5"});
  run.refuses("random disk radius_min NaN", [] { (void)integrands::RandomDisk{1, kNaN, 0.3}(0); }, {"nan"});
  run.refuses("random disk index 2^48", [] { (void)integrands::RandomDisk{}(past); }, {"281474976710656"});
  run.refuses("random ramp index 2^48", [] { (void)integrands::RandomBilinearRamp{}(past); }, {"281474976710656"});

  run.holds("half-plane normal (DBL_MAX, DBL_MAX) normalizes to (√½, √½)", [] {
    const HalfPlane h(Point<2>(kMaxDouble, kMaxDouble), Point<2>(0.5, 0.5));
    const double r = std::sqrt(0.5);
    return std::abs(h.normal()[0] - r) <= kU && std::abs(h.normal()[1] - r) <= kU && std::abs(h.integral() - 0.5) <= 18 * kU;
  });
  run.holds("half-plane normal (denorm_min, 0) normalizes to (1, 0)", [] {
    const HalfPlane h(Point<2>(kDenormMin, 0.0), Point<2>(0.25, 0.9));
    return h.normal() == Point<2>(1.0, 0.0) && h.integral() == 0.75;
  });
  run.holds("half-plane normal (−DBL_MAX, DBL_MAX/2) is (−2, 1)/√5", [] {
    const HalfPlane h(Point<2>(-kMaxDouble, kMaxDouble / 2), Point<2>(0.5, 0.5));
    const long double s = std::sqrt(5.0L);
    return std::abs(h.normal()[0] + 2 / s) <= 2 * kU && std::abs(h.normal()[1] - 1 / s) <= 2 * kU;
  });
  run.holds("half-plane through a far point misses or contains the square", [] {
    return HalfPlane(Point<2>(1.0, 1.0), Point<2>(1e300, 1e300)).integral() == 0.0 &&
           HalfPlane(Point<2>(1.0, 1.0), Point<2>(-1e300, -1e300)).integral() == 1.0 &&
           HalfPlane(Point<2>(1.0, 1.0), Point<2>(-1e300, -1e300)).vertex_count() == 4;
  });
  run.holds("half-plane values are periodic", [&] {
    return hp(Point<2>(1.3, 0.2)) == hp(Point<2>(0.3, 0.2)) && hp(Point<2>(1.3, 0.2)) == 1.0 && hp(Point<2>(-0.9, 5.5)) == 0.0;
  });
  run.holds("half-plane x ≥ 1/4: f̂(±2^48, 0) is the box [1/4, 1)'s, exact phases", [&] {
    // The edge formula's terms are within a few units of 2^-53 times the perimeter over 2π|k|.
    const long double tolerance = 64 * kU / (2 * kPi * 0x1.0p48L);
    return distance(hp.coefficient({k48, 0}), box_coefficient(0.25, 1.0, k48)) <= tolerance &&
           distance(hp.coefficient({-k48, 0}), box_coefficient(0.25, 1.0, -k48)) <= tolerance &&
           std::abs(hp.coefficient({0, k48})) <= tolerance;
  });
  run.holds("ramp coefficient at (INT64_MIN, 0) is i·B/(2πk) exactly", [] {
    const BilinearRamp r(1.0, 2.0, -1.0, 0.5);  // B = b + d/2 = 2.25
    const std::complex<double> v = r.coefficient({kMin, 0});
    const long double expected = 2.25L / (2 * kPi * static_cast<long double>(kMin));
    return v.real() == 0.0 && std::abs(v.imag() - expected) <= 2 * kU * std::abs(expected) &&
           r.coefficient({kMax, kMin}) != 0.0;
  });
  run.holds("ramp with coefficients 1e150: integral and ∫f² in closed form", [] {
    const BilinearRamp r(1e150, 0, 0, 0);
    return r.integral() == 1e150 && std::abs(r.squared_norm() - 1e300) <= 2 * kU * 1e300 && r(Point<2>(2.5, -3.0)) == 1e150;
  });
  run.holds("ramp values are periodic", [] {
    const BilinearRamp r(0.5, 1.0, -2.0, 3.0);
    return r(Point<2>(1.25, 0.5)) == r(Point<2>(0.25, 0.5)) && r(Point<2>(0.25, -0.5)) == r(Point<2>(0.25, 0.5));
  });
  run.holds("random half-plane (UINT64_MAX, 2^48 − 1): its complement adds to 1", [] {
    const HalfPlane h = integrands::RandomHalfPlane{kU64Max}(past - 1);
    const HalfPlane g(-h.normal(), h.point());
    return h.integral() >= 0.0 && h.integral() <= 1.0 && std::abs(h.integral() + g.integral() - 1.0) <= 36 * kU;
  });
  run.holds("random Gaussian at a fixed σ = 1e-3: I = 2π·1e-6 for the last index", [] {
    const Gaussian<2> g = integrands::RandomGaussian{kU64Max, 1e-3, 1e-3}(past - 1);
    const long double I = 2 * kPi * 1e-6L;
    return std::abs(g.integral() - I) <= 1e-14L * I;
  });
  run.holds("random Gaussians over [0.01, 10]: I = 2π√det Σ, members valid", [] {
    const integrands::RandomGaussian family{99, 0.01, 10.0};
    for (std::uint64_t i = 0; i < 20; ++i) {
      const Gaussian<2> g = family(i);
      const long double det = static_cast<long double>(g.covariance()(0, 0)) * g.covariance()(1, 1) -
                              static_cast<long double>(g.covariance()(0, 1)) * g.covariance()(1, 0);
      const long double I = 2 * kPi * std::sqrt(det);
      if (!(std::abs(g.integral() - I) <= 1e-9L * I) || !std::isfinite(g(Point<2>(0.5, 0.5)))) return false;
    }
    return true;
  });
  run.holds("random disk of fixed radius keeps it; contained disks stay inside", [] {
    const integrands::RandomDisk family{kU64Max, 0.2, 0.2, true};
    for (std::uint64_t i = 0; i < 50; ++i) {
      const Disk d = family(i);
      if (d.radius() != 0.2 || d.center().minCoeff() < 0.2 || d.center().maxCoeff() > 0.8) return false;
    }
    return true;
  });
  run.holds("random disk of radius 1e-300: the zero function", [] {
    const Disk d = integrands::RandomDisk{3, 1e-300, 1e-300}(past - 1);
    return d.radius() == 1e-300 && d.integral() == 0.0;
  });
  run.holds("random ramp (UINT64_MAX, 2^48 − 1): coefficients in [−1, 1)", [] {
    const BilinearRamp r = integrands::RandomBilinearRamp{kU64Max}(past - 1);
    for (double v : {r.a(), r.b(), r.c(), r.d()})
      if (!(v >= -1.0 && v < 1.0)) return false;
    return true;
  });
  run.report();
}
