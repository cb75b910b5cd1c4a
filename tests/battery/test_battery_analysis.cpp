// SPDX-License-Identifier: MIT
// The bad-input battery of the analysis layer (analysis/*, core/statistics.hpp): user
// data that is NaN, infinite or overflows (integrand values, integrals, coefficients,
// tail bounds, weights of 1e200 and 1e-200), frequencies outside a grid, zero and
// negative strata, zero or wrapping realization ranges, empty or unsafe sweep inputs,
// and files: expected power shards and sweep JSON that are truncated, inconsistent,
// negative, fractional, non-finite, or claim more than they hold. A legal extreme is
// checked against a closed form (the revised sampling theorem: a regular grid of n
// points integrates frequencies below n exactly and aliases frequency n onto DC; the
// periodogram of one point is 1; 1-D jitter's (1 − sinc²(πk/n))/n), an invariant
// (scale invariance of P, bit-exact round trips) or an exact count.
#include <freqmc/fft.hpp>
#include <freqmc/analysis/aliasing.hpp>
#include <freqmc/analysis/convergence.hpp>
#include <freqmc/analysis/power.hpp>
#include <freqmc/analysis/spectral_mse.hpp>
#include <freqmc/analysis/variance.hpp>
#include <freqmc/core/statistics.hpp>
#include <freqmc/integrands/disk.hpp>
#include <freqmc/integrands/gaussian.hpp>
#include <freqmc/integrands/trigonometric.hpp>
#include <freqmc/patterns/jittered.hpp>
#include <freqmc/patterns/poisson.hpp>
#include <freqmc/patterns/regular.hpp>
#ifdef FREQMC_HAVE_JSON
#include <freqmc/analysis/convergence_json.hpp>
#endif

#include "battery/battery.hpp"

#include <cmath>
#include <complex>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <iomanip>
#include <limits>
#include <sstream>
#include <streambuf>
#include <string>
#include <vector>

using namespace freqmc;

namespace {

const double kNaN = std::numeric_limits<double>::quiet_NaN();
const double kInf = std::numeric_limits<double>::infinity();
constexpr double kU = 0x1.0p-53;  // unit roundoff
constexpr std::uint64_t kU64Max = std::numeric_limits<std::uint64_t>::max();
constexpr double kPi = 3.14159265358979323846;

/// A 1-D integrand whose every answer is chosen: f = `value` (NaN at x = nan_at),
/// ∫f = integral_value, f̂(0) = integral_value and f̂(k) = 0 elsewhere except f̂(bad_k) =
/// bad_value; tail_bound(K) = tail. With the defaults it is the constant 1.
struct Probe {
  static constexpr int dimension = 1;
  double value = 1.0, nan_at = -1.0, integral_value = 1.0, tail = 0.0;
  std::int64_t bad_k = std::int64_t{1} << 40;
  std::complex<double> bad_value = 0.0;
  double operator()(const Point<1>& x) const { return x[0] == nan_at ? kNaN : value; }
  double integral() const { return integral_value; }
  std::complex<double> coefficient(const Frequency<1>& k) const {
    if (k[0] == bad_k) return bad_value;
    return k[0] == 0 ? std::complex<double>(integral_value) : 0.0;
  }
  double tail_bound(std::int64_t) const { return tail; }
};
/// The same with ∫f² (for predicted_variance's Parseval path).
struct NormedProbe : Probe {
  double norm2 = 1.0;
  double squared_norm() const { return norm2; }
};

/// f = 0.5 + 2 Re(c e^{2πikx}), c = 0.25 + 0.1i: |c|² = 0.0725.
integrands::TrigonometricPolynomial<1> trig(std::int64_t k) {
  return integrands::TrigonometricPolynomial<1>(0.5, {{{k}, {0.25, 0.1}}});
}
constexpr double kC2 = 0.25 * 0.25 + 0.1 * 0.1;

SamplingPattern<1> points1(const std::vector<double>& x, const std::vector<double>& w) {
  PointMatrix<1> p(1, static_cast<Eigen::Index>(x.size()));
  Eigen::VectorXd v(static_cast<Eigen::Index>(w.size()));
  for (std::size_t i = 0; i < x.size(); ++i) p(0, static_cast<Eigen::Index>(i)) = x[i];
  for (std::size_t i = 0; i < w.size(); ++i) v[static_cast<Eigen::Index>(i)] = w[i];
  return SamplingPattern<1>(std::move(p), std::move(v));
}

bool close(double a, double b, double tol) { return std::abs(a - b) <= tol; }
bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }
bool same_state(const RunningMoments& a, const RunningMoments& b) {
  const auto x = a.state(), y = b.state();
  return x.n == y.n && same_bits(x.mean, y.mean) && same_bits(x.m2, y.m2) && same_bits(x.m3, y.m3) &&
         same_bits(x.m4, y.m4);
}

/// An input stream that cannot seek (a pipe): its size is unknown to the reader.
class OneWay : public std::streambuf {
 public:
  explicit OneWay(std::string s) : data_(std::move(s)) { setg(data_.data(), data_.data(), data_.data() + data_.size()); }

 private:
  std::string data_;
};

ExpectedPower<2> load2(const std::string& text) {
  std::istringstream in(text);
  return ExpectedPower<2>::load(in, "shard");
}
ExpectedPower<1> load1(const std::string& text) {
  std::istringstream in(text);
  return ExpectedPower<1>::load(in, "shard");
}
/// A 1-D shard of K = 0 (one row) with the given row.
std::string shard1(const std::string& row) { return "freqmc-expected-power 1 0\n" + row + "\n"; }

}  // namespace

TEST_CASE("battery analysis: estimate, integration_error, integrand_spectrum", "[battery][analysis]") {
  battery::Run run("analysis/estimate");
  const SamplingPattern<1> grid8 = patterns::regular_grid<1>(8);

  // Integrand values, integrals and coefficients that are not numbers.
  run.refuses("estimate: f is NaN at one point", [&] { Probe f; f.nan_at = 0.5; estimate(grid8, f); },
              {"nan", "point 4", "0.5"});
  run.refuses("estimate: f is +inf", [&] { Probe f; f.value = kInf; estimate(grid8, f); }, {"inf", "point 0"});
  run.refuses("estimate: f is -inf", [&] { Probe f; f.value = -kInf; estimate(grid8, f); }, {"-inf"});
  run.refuses("estimate: w·f overflows", [&] {
    Probe f;
    f.value = 1e300;
    estimate(points1({0.25}, {1e10}), f);
  }, {"overflows", "point 0"});
  run.refuses("estimate: the sum overflows", [&] {
    Probe f;
    f.value = 1.5;  // each term 1.2e308, their sum 2.4e308 (Σ|w_i| = 1.6e308 is finite)
    estimate(points1({0.25, 0.75}, {8e307, 8e307}), f);
  }, {"overflows"});
  run.refuses("integration_error: integral() is NaN", [&] { Probe f; f.integral_value = kNaN; integration_error(grid8, f); },
              {"integral()", "nan"});
  run.refuses("integration_error: integral() is inf", [&] { Probe f; f.integral_value = kInf; integration_error(grid8, f); },
              {"integral()", "inf"});
  run.refuses("integration_error: I_N − I overflows", [&] {
    Probe f;
    f.value = 1.5e308;
    f.integral_value = -1.5e308;
    integration_error(points1({0.5}, {1.0}), f);
  }, {"overflows"});
  run.refuses("integration_error: f NaN at a point", [&] { Probe f; f.nan_at = 0.125; integration_error(grid8, f); },
              {"nan", "point 1"});
  run.refuses("integrand_spectrum: a NaN coefficient", [&] {
    Probe f;
    f.bad_k = -3;
    f.bad_value = kNaN;
    integrand_spectrum(f, FrequencyGrid<1>(4));
  }, {"coefficient", "(-3)", "nan"});
  run.refuses("integrand_spectrum: an infinite imaginary part", [&] {
    Probe f;
    f.bad_k = 2;
    f.bad_value = {0.0, kInf};
    integrand_spectrum(f, FrequencyGrid<1>(4));
  }, {"coefficient", "(2)", "inf"});
  run.refuses("integrand_spectrum: a grid past memory", [&] { integrand_spectrum(trig(1), FrequencyGrid<1>(FrequencyGrid<1>::max_bound)); });

  // Legal extremes against closed forms.
  run.holds("estimate of 1 with weights 1/3: 1 within 2u", [&] {
    return close(estimate(patterns::Poisson<1>{1}(3, 0), Probe{}), 1.0, 2 * kU);
  });
  run.holds("estimate with weights 1e300 and f = 1e-300", [&] {
    Probe f;
    f.value = 1e-300;
    const double e = estimate(points1({0.1, 0.2, 0.3}, {1e300, 1e300, 1e300}), f);
    return close(e, 3 * (1e300 * 1e-300), 8 * kU);
  });
  run.holds("estimate with subnormal weights: their exact sum", [&] {
    const double w = 0x1.0p-1070;  // subnormal: 16·2^-1074
    const double e = estimate(points1({0.1, 0.2, 0.3}, {w, w, w}), Probe{});
    return e == 3 * w;
  });
  run.holds("regular grid of 8 integrates frequency 3 exactly", [&] {
    return close(integration_error(grid8, trig(3)), 0.0, 1e-15);
  });
  run.holds("regular grid of 8 integrates frequency 7 exactly", [&] {
    return close(integration_error(grid8, trig(7)), 0.0, 1e-15);
  });
  run.holds("frequency 8 on the grid of 8 aliases onto DC: error 2 Re c", [&] {
    return close(integration_error(grid8, trig(8)), 0.5, 1e-15);
  });
  run.holds("integrand_spectrum at K = 0 is the integral", [&] {
    const Spectrum<1> s = integrand_spectrum(trig(3), FrequencyGrid<1>(0));
    return s.size() == 1 && s[0] == std::complex<double>(0.5);
  });
  run.holds("integrand_spectrum holds c at k and conj c at −k", [&] {
    const Spectrum<1> s = integrand_spectrum(trig(3), FrequencyGrid<1>(5));
    return s({3}) == std::complex<double>(0.25, 0.1) && s({-3}) == std::complex<double>(0.25, -0.1) && s({2}) == 0.0;
  });
  run.report();
}

TEST_CASE("battery analysis: aliasing_error and error_contributions", "[battery][analysis]") {
  battery::Run run("analysis/aliasing");
  const SamplingPattern<1> grid8 = patterns::regular_grid<1>(8);
  const FrequencyGrid<1> g8(8);

  run.refuses("spectra on different grids", [&] {
    aliasing_error(grid8, Spectrum<1>(FrequencyGrid<1>(4)), Spectrum<1>(FrequencyGrid<1>(5)));
  }, {"different grids", "K = 4", "K = 5"});
  run.refuses("integrand_tail NaN", [&] { aliasing_error(grid8, Spectrum<1>(g8), Spectrum<1>(g8), kNaN); },
              {"integrand_tail", "nan"});
  run.refuses("integrand_tail negative", [&] { aliasing_error(grid8, Spectrum<1>(g8), Spectrum<1>(g8), -1e-3); },
              {"integrand_tail", "-0.001"});
  run.refuses("integrand_tail -inf", [&] { aliasing_error(grid8, Spectrum<1>(g8), Spectrum<1>(g8), -kInf); },
              {"integrand_tail", "-inf"});
  run.refuses("the integrand's tail_bound(K) is NaN", [&] { Probe f; f.tail = kNaN; aliasing_error(grid8, f, g8); },
              {"tail_bound(K)", "K = 8", "nan"});
  run.refuses("the integrand's tail_bound(K) is negative", [&] { Probe f; f.tail = -2; aliasing_error(grid8, f, g8); },
              {"tail_bound(K)", "-2"});
  run.refuses("a NaN in the pattern's spectrum", [&] {
    Spectrum<1> s(g8);
    s({-2}) = {kNaN, 0.0};
    aliasing_error(grid8, s, Spectrum<1>(g8));
  }, {"pattern's spectrum", "(-2)", "nan"});
  run.refuses("an inf in the integrand's spectrum", [&] {
    Spectrum<1> f(g8);
    f({5}) = {0.0, -kInf};
    aliasing_error(grid8, Spectrum<1>(g8), f);
  }, {"integrand's spectrum", "(5)", "inf"});
  run.refuses("a NaN coefficient through the integrand overload", [&] {
    Probe f;
    f.bad_k = 1;
    f.bad_value = kNaN;
    aliasing_error(grid8, f, g8);
  }, {"coefficient", "(1)"});
  run.refuses("error_contributions with a NaN coefficient", [&] {
    Probe f;
    f.bad_k = -8;
    f.bad_value = {kNaN, kNaN};
    error_contributions(grid8, f, g8);
  }, {"coefficient", "(-8)"});
  run.refuses("error_contributions: a product that overflows", [&] {
    Probe f;
    f.bad_k = 0;
    f.bad_value = 1e308;
    // Ŝ(0) − 1 = 1e308 − 1 for one point of weight 1e308: (Ŝ(0) − 1)·f̂(0) overflows.
    error_contributions(points1({0.5}, {1e308}), f, FrequencyGrid<1>(0));
  }, {"overflows"});

  run.holds("+inf tail: no bound, never a false one", [&] {
    const AliasingError e = aliasing_error(grid8, Spectrum<1>(g8), Spectrum<1>(g8), kInf);
    return !e.bounded() && std::string(e.truncation()).rfind("none", 0) == 0;
  });
  run.holds("Σ|w|·tail overflows: no bound", [&] {
    const SamplingPattern<1> heavy = points1({0.25, 0.75}, {1e300, 1e300});
    return !aliasing_error(heavy, Spectrum<1>(g8), Spectrum<1>(g8), 1e10).bounded();
  });
  run.holds("a zero tail gives a bound of (essentially) zero", [&] {
    const AliasingError e = aliasing_error(grid8, Spectrum<1>(g8), Spectrum<1>(g8), 0.0);
    return e.bounded() && *e.truncation_bound >= 0.0 && *e.truncation_bound < 1e-300;
  });
  run.holds("band-limited integrand on the grid of 8: value and measured error agree", [&] {
    const AliasingError e = aliasing_error(grid8, trig(3), g8);
    const double measured = integration_error(grid8, trig(3));
    return e.bounded() && std::abs(measured - e.value) <= *e.truncation_bound + e.rounding_bound + 1e-15 &&
           e.partial_sums.size() == 9;
  });
  run.holds("frequency 8 on the grid of 8: the spectral value is the alias 2 Re c", [&] {
    const AliasingError e = aliasing_error(grid8, trig(8), g8);
    return close(e.value, 0.5, e.rounding_bound + 1e-15) && close(e.partial_sums[7], 0.0, 1e-15);
  });
  run.holds("Gaussian × jitter: |measured − value| within the rigorous bound", [&] {
    const auto f = integrands::Gaussian<2>::isotropic(Point<2>(0.3, 0.6), 0.1);
    const SamplingPattern<2> p = patterns::Jittered<2>{3}(64, 0);
    const AliasingError e = aliasing_error(p, f, FrequencyGrid<2>(16));
    double mass = 0.0;  // Σ|w_i f(x_i)| + |I|: the measured error rounds within 4u of it
    for (std::size_t i = 0; i < p.size(); ++i) mass += std::abs(p.weight(i) * f(p.point(i)));
    mass += std::abs(f.integral());
    return e.bounded() &&
           std::abs(integration_error(p, f) - e.value) <= *e.truncation_bound + e.rounding_bound + 4 * kU * mass;
  });
  run.holds("a disk has no finite tail: no bound", [&] {
    const AliasingError e = aliasing_error(patterns::Jittered<2>{4}(16, 0), integrands::Disk(Point<2>(0.5, 0.5), 0.3),
                                           FrequencyGrid<2>(4));
    return !e.bounded();
  });
  run.holds("K = 0 with weights summing to 2: dc_term = (2 − 1)·I exactly", [&] {
    const AliasingError e = aliasing_error(points1({0.1, 0.6}, {1.0, 1.0}), trig(3), FrequencyGrid<1>(0));
    return e.dc_term == 0.5 && e.value == 0.5 && e.partial_sums.size() == 1;
  });
  run.holds("error contributions sum to the aliasing value", [&] {
    const auto f = integrands::Gaussian<1>::isotropic(Point<1>(0.4), 0.08);
    const SamplingPattern<1> p = patterns::Jittered<1>{7}(10, 3);
    const FrequencyGrid<1> g(12);
    const Spectrum<1> c = error_contributions(p, f, g);
    const AliasingError e = aliasing_error(p, f, g);
    CompensatedSum sum;
    for (std::size_t a = 0; a < c.size(); ++a) sum.add(c[a].real());
    return close(sum.value(), e.value, 8 * kU * (e.worst_case + std::abs(e.dc_term)) + 1e-17);
  });
  run.holds("error contribution at DC is (Ŝ(0) − 1)·f̂(0)", [&] {
    const Spectrum<1> c = error_contributions(points1({0.1, 0.6}, {1.0, 1.0}), trig(3), FrequencyGrid<1>(3));
    return c({0}) == std::complex<double>(0.5) && c({1}) == 0.0;
  });
  run.report();
}

TEST_CASE("battery analysis: PowerSpectrum, periodogram, radial_average, write_csv", "[battery][analysis]") {
  battery::Run run("analysis/power spectrum");
  PowerSpectrum<2> p(FrequencyGrid<2>(4));
  for (std::size_t f = 0; f < p.size(); ++f) p[f] = static_cast<double>(f);

  run.refuses("PowerSpectrum::at outside the grid", [&] { p.at({5, 0}); }, {"(5, 0)", "K = 4"});
  run.refuses("PowerSpectrum::at at INT64_MIN", [&] { p.at({std::numeric_limits<std::int64_t>::min(), 0}); },
              {"-9223372036854775808"});
  run.refuses("PowerSpectrum::at at INT64_MAX", [&] { p.at({0, std::numeric_limits<std::int64_t>::max()}); }, {"K = 4"});
  run.refuses("a power spectrum past memory", [&] { PowerSpectrum<3> big(FrequencyGrid<3>(1 << 20)); }, {"power spectrum"});
  run.refuses("periodogram of weights all zero", [&] { periodogram(points1({0.5, 0.25}, {0.0, -0.0}), FrequencyGrid<1>(2)); },
              {"all zero"});
  run.refuses("periodogram with a NaN tolerance", [&] { periodogram(patterns::regular_grid<1>(4), FrequencyGrid<1>(2), kNaN); },
              {"tolerance"});
  run.refuses("periodogram with a negative tolerance", [&] { periodogram(patterns::regular_grid<1>(4), FrequencyGrid<1>(2), -1.0); },
              {"tolerance"});
  run.refuses("radial_average: width 0", [&] { radial_average(p, 0.0); }, {"width", "0"});
  run.refuses("radial_average: width negative", [&] { radial_average(p, -1.0); }, {"width", "-1"});
  run.refuses("radial_average: width NaN", [&] { radial_average(p, kNaN); }, {"width", "nan"});
  run.refuses("radial_average: width inf", [&] { radial_average(p, kInf); }, {"width", "inf"});
  run.refuses("radial_average: width 1e-300, more rings than frequencies", [&] { radial_average(p, 1e-300); },
              {"width", "rings"});
  run.refuses("radial_average of a NaN power", [&] {
    PowerSpectrum<2> q(FrequencyGrid<2>(3));
    q[q.grid().index({1, 1})] = kNaN;
    radial_average(q);
  }, {"(1, 1)", "nan"});
  run.refuses("write_csv of a profile with mismatched columns", [&] {
    RadialProfile r;
    r.radius = {0.5, 1.5};
    r.mean = {1.0};
    std::ostringstream out;
    write_csv(out, r);
  }, {"2 radii", "1 means"});

  run.holds("PowerSpectrum::at at the corners", [&] {
    return p.at({4, 4}) == static_cast<double>(p.size() - 1) && p.at({-4, -4}) == 0.0 && p.at({-3, -4}) == 1.0;
  });
  run.holds("the periodogram of one point is 1 everywhere", [&] {
    const PowerSpectrum<1> q = periodogram(points1({0.3}, {3.7}), FrequencyGrid<1>(20));
    for (std::size_t f = 0; f < q.size(); ++f)
      if (!close(q[f], 1.0, 4 * kU)) return false;
    return true;
  });
  run.holds("weights 1 and −1 on one point: P = 0", [&] {
    const PowerSpectrum<1> q = periodogram(points1({0.3, 0.3}, {1.0, -1.0}), FrequencyGrid<1>(6));
    for (std::size_t f = 0; f < q.size(); ++f)
      if (!(q[f] <= 1e-30)) return false;
    return true;
  });
  run.holds("a regular grid of 4: P = 4 on multiples of 4, 0 elsewhere", [&] {
    const PowerSpectrum<1> q = periodogram(patterns::regular_grid<1>(4), FrequencyGrid<1>(8));
    return close(q.at({4}), 4.0, 1e-14) && close(q.at({-8}), 4.0, 1e-14) && close(q.at({0}), 4.0, 1e-14) &&
           q.at({1}) <= 1e-28 && q.at({6}) <= 1e-28;
  });
  run.holds("weights ×2^1000: the same periodogram, bit for bit", [&] {
    const std::vector<double> x = {0.1, 0.45, 0.8};
    const PowerSpectrum<1> a = periodogram(points1(x, {1.0, 2.0, 3.0}), FrequencyGrid<1>(9));
    const PowerSpectrum<1> b =
        periodogram(points1(x, {0x1.0p1000, 0x1.0p1001, 3 * 0x1.0p1000}), FrequencyGrid<1>(9));
    for (std::size_t f = 0; f < a.size(); ++f)
      if (!same_bits(a[f], b[f])) return false;
    return true;
  });
  run.holds("subnormal weights ×2^-1060: the same periodogram, bit for bit", [&] {
    const std::vector<double> x = {0.1, 0.45, 0.8};
    const PowerSpectrum<1> a = periodogram(points1(x, {1.0, 2.0, 3.0}), FrequencyGrid<1>(9));
    const PowerSpectrum<1> b =
        periodogram(points1(x, {0x1.0p-1060, 0x1.0p-1059, 3 * 0x1.0p-1060}), FrequencyGrid<1>(9));
    for (std::size_t f = 0; f < a.size(); ++f)
      if (!same_bits(a[f], b[f])) return false;
    return true;
  });
  run.holds("weights 1e200 (w² overflows): P(0) = N", [&] {
    const PowerSpectrum<1> q = periodogram(points1({0.1, 0.2, 0.7, 0.9}, {1e200, 1e200, 1e200, 1e200}), FrequencyGrid<1>(3));
    return close(q.at({0}), 4.0, 1e-14);
  });
  run.holds("weights 1e-200 (w² underflows): P(0) = N", [&] {
    const PowerSpectrum<1> q = periodogram(points1({0.1, 0.2, 0.7}, {1e-200, 1e-200, 1e-200}), FrequencyGrid<1>(3));
    return close(q.at({0}), 3.0, 1e-14);
  });
  run.holds("radial_average at K = 0: no rings", [&] {
    return radial_average(PowerSpectrum<2>(FrequencyGrid<2>(0))).radius.empty();
  });
  run.holds("radial_average of a constant: rings of mean 1, ring 0 empty (NaN), counts exact", [&] {
    PowerSpectrum<2> one(FrequencyGrid<2>(5));
    for (std::size_t f = 0; f < one.size(); ++f) one[f] = 1.0;
    const RadialProfile r = radial_average(one);
    if (r.radius.size() != 5 || r.count[0] != 0 || !std::isnan(r.mean[0]) || !std::isnan(r.anisotropy[0])) return false;
    for (std::size_t m = 1; m < 5; ++m) {
      std::size_t expected = 0;  // k ≠ 0 with m² ≤ |k|² < (m + 1)²
      for (int a = -5; a <= 5; ++a)
        for (int b = -5; b <= 5; ++b) {
          const std::size_t r2 = static_cast<std::size_t>(a * a + b * b);
          expected += r2 > 0 && r2 >= m * m && r2 < (m + 1) * (m + 1);
        }
      if (r.count[m] != expected || r.mean[m] != 1.0 || r.anisotropy[m] != -HUGE_VAL) return false;
    }
    return true;
  });
  run.holds("write_csv writes 17 digits and gives the stream its format back", [&] {
    PowerSpectrum<1> q(FrequencyGrid<1>(0));
    q[0] = 0.1;
    std::ostringstream out;
    out << std::fixed << std::setprecision(2);
    write_csv(out, q);
    return out.str() == "k0,power\n0,0.10000000000000001\n" && out.precision() == 2 &&
           (out.flags() & std::ios_base::floatfield) == std::ios_base::fixed;
  });
  run.holds("write_csv of a radial profile: NaN for an empty ring", [&] {
    PowerSpectrum<1> q(FrequencyGrid<1>(2));
    for (std::size_t f = 0; f < q.size(); ++f) q[f] = 2.0;
    std::ostringstream out;
    write_csv(out, radial_average(q, 0.5));
    // rings [0, 0.5) and [0.5, 1) hold no k ≠ 0; [1, 1.5) holds ±1, [1.5, 2) nothing.
    return out.str() == "radius,mean,anisotropy_db,count\n0.25,nan,nan,0\n0.75,nan,nan,0\n1.25,2,-inf,2\n1.75,nan,nan,0\n";
  });
  run.report();
}

TEST_CASE("battery analysis: ExpectedPower and expected_power", "[battery][analysis]") {
  battery::Run run("analysis/expected power");
  const FrequencyGrid<1> g(8);
  // A deterministic generator: the regular grid of 4 (P = 4 on multiples of 4, else 0).
  const auto regular4 = [](std::size_t, std::uint64_t) { return patterns::regular_grid<1>(4); };
  const ExpectedPower<1> three = expected_power(regular4, 4, g, 0, 3);

  run.refuses("an expected power past memory", [&] { ExpectedPower<3> e{FrequencyGrid<3>(1 << 20)}; }, {"expected power"});
  run.refuses("add: a periodogram on another grid", [&] {
    ExpectedPower<1> e(g);
    e.add(PowerSpectrum<1>(FrequencyGrid<1>(3)));
  }, {"K = 3", "K = 8"});
  run.refuses("add: a NaN power", [&] {
    ExpectedPower<1> e(g);
    PowerSpectrum<1> q(g);
    q[q.grid().index({-2})] = kNaN;
    e.add(q);
  }, {"(-2)", "nan"});
  run.refuses("add: an infinite power", [&] {
    ExpectedPower<1> e(g);
    PowerSpectrum<1> q(g);
    q[0] = kInf;
    e.add(q);
  }, {"(-8)", "inf"});
  run.refuses("add: moments that overflow (1e200 then 0)", [&] {
    ExpectedPower<1> e(g);
    PowerSpectrum<1> q(g);
    for (std::size_t f = 0; f < q.size(); ++f) q[f] = 1e200;
    e.add(q);
    e.add(PowerSpectrum<1>(g));
  }, {"overflows"});
  run.refuses("merge: different grids", [&] {
    ExpectedPower<1> e(g);
    e.merge(ExpectedPower<1>(FrequencyGrid<1>(2)));
  }, {"different grids", "K = 2"});
  run.refuses("mean(k) outside the grid", [&] { three.mean({9}); }, {"(9)", "K = 8"});
  run.refuses("standard_error(k) outside the grid", [&] { three.standard_error({-9}); }, {"(-9)"});
  run.refuses("mean(k) at INT64_MIN", [&] { three.mean({std::numeric_limits<std::int64_t>::min()}); }, {"outside"});
  run.refuses("moments(flat) past the grid", [&] { three.moments(17); }, {"flat index 17", "17 frequencies"});
  run.refuses("mean(k) without realizations", [&] { ExpectedPower<1>(g).mean({0}); }, {"no realizations"});
  run.refuses("standard_error(k) without realizations", [&] { ExpectedPower<1>(g).standard_error({1}); }, {"no realizations"});
  run.refuses("mean() without realizations", [&] { ExpectedPower<1>(g).mean(); }, {"no realizations"});
  run.refuses("expected_power: count = 0", [&] { expected_power(regular4, 4, g, 0, 0); }, {"count = 0"});
  run.refuses("expected_power: a wrapping range", [&] { expected_power(regular4, 4, g, kU64Max - 1, 3); }, {"wrap"});
  run.refuses("expected_power: N = 0 refused by the generator, with the realization", [&] {
    expected_power(patterns::Poisson<1>{1}, 0, g, 5, 2);
  }, {"realization 5"});
  run.refuses("expected_power: a negative tolerance", [&] { expected_power(regular4, 4, g, 0, 1, -1e-3); }, {"tolerance"});

  run.holds("a refused add leaves the accumulator as it was", [&] {
    ExpectedPower<1> e = three;
    PowerSpectrum<1> q(g);
    q[5] = kNaN;
    try {
      e.add(q);
    } catch (const invalid_argument&) {
    }
    for (std::size_t f = 0; f < g.size(); ++f)
      if (!same_state(e.moments(f), three.moments(f))) return false;
    return e.realizations() == 3;
  });
  run.holds("a regular grid's expected power: 4 on multiples of 4, standard error 0", [&] {
    return three.realizations() == 3 && close(three.mean({4}), 4.0, 1e-14) && close(three.mean({-8}), 4.0, 1e-14) &&
           three.mean({3}) <= 1e-28 && three.standard_error({4}) == 0.0;
  });
  run.holds("one realization: standard error +inf, not 0", [&] {
    return expected_power(regular4, 4, g, 0, 1).standard_error({4}) == kInf;
  });
  run.holds("merge with an empty accumulator changes nothing", [&] {
    ExpectedPower<1> e = three;
    e.merge(ExpectedPower<1>(g));
    ExpectedPower<1> f(g);
    f.merge(three);
    for (std::size_t a = 0; a < g.size(); ++a)
      if (!same_state(e.moments(a), three.moments(a)) || !same_state(f.moments(a), three.moments(a))) return false;
    return true;
  });
  run.holds("merging with itself doubles the count, keeps the mean", [&] {
    ExpectedPower<1> e = three;
    e.merge(e);
    return e.realizations() == 6 && e.mean({4}) == three.mean({4});
  });
  run.holds("shards merge to the whole: counts add, means agree", [&] {
    ExpectedPower<1> a = expected_power(patterns::Jittered<1>{3}, 8, g, 0, 5);
    a.merge(expected_power(patterns::Jittered<1>{3}, 8, g, 5, 7));
    const ExpectedPower<1> whole = expected_power(patterns::Jittered<1>{3}, 8, g, 0, 12);
    for (std::int64_t k = -8; k <= 8; ++k)
      if (!close(a.mean({k}), whole.mean({k}), 64 * kU * (1 + whole.mean({k})))) return false;
    return a.realizations() == 12;
  });
  run.holds("the last realizations of the 64-bit range", [&] {
    return expected_power(regular4, 4, g, kU64Max - 1, 1).realizations() == 1;
  });
  run.report();
}

TEST_CASE("battery analysis: ExpectedPower save and load", "[battery][analysis][files]") {
  battery::Run run("analysis/expected power files");
  const std::string ok = "freqmc-expected-power 2 0\n3 0.5 0.125 0 0.0078125\n";

  run.refuses("load: no such file", [&] { ExpectedPower<1>::load("/nonexistent/shard.txt"); }, {"cannot open", "/nonexistent"});
  run.refuses("save: no such directory", [&] { ExpectedPower<1>(FrequencyGrid<1>(1)).save("/nonexistent/dir/shard.txt"); },
              {"cannot open"});
  run.refuses("load: empty", [&] { load2(""); }, {"no header"});
  run.refuses("load: another tag", [&] { load2("freqmc-power 2 0\n1 0 0 0 0\n"); }, {"header"});
  run.refuses("load: another dimension", [&] { load2("freqmc-expected-power 3 0\n1 0 0 0 0\n"); }, {"Dim = 3"});
  run.refuses("load: dimension -2", [&] { load2("freqmc-expected-power -2 0\n1 0 0 0 0\n"); }, {"Dim", "-2"});
  run.refuses("load: K negative", [&] { load2("freqmc-expected-power 2 -1\n1 0 0 0 0\n"); }, {"K", "-1"});
  run.refuses("load: K = 2^60", [&] { load2("freqmc-expected-power 2 1152921504606846976\n"); }, {"K", "2^48"});
  run.refuses("load: K = 1.5", [&] { load2("freqmc-expected-power 2 1.5\n"); }, {"K", "1.5"});
  run.refuses("load: a header with a fourth field", [&] { load2("freqmc-expected-power 2 0 7\n1 0 0 0 0\n"); }, {"header"});
  run.refuses("load: 60 bytes claiming 25 million rows (1 GB): refused before allocating", [&] {
    load2("freqmc-expected-power 2 2500\n1 0 0 0 0\n1 0 0 0 0\n1 0 0 0 0\n");
  }, {"claims K = 2500", "25010001 rows"});
  run.refuses("load: a pipe claiming 25 million rows: truncated, nothing allocated ahead", [&] {
    OneWay buffer("freqmc-expected-power 2 2500\n1 0 0 0 0\n1 0 0 0 0\n");
    std::istream in(&buffer);
    ExpectedPower<2>::load(in, "pipe");
  }, {"truncated", "row 2"});
  run.refuses("load: 3 rows claimed, 2 short ones given: the size check", [&] {
    load1("freqmc-expected-power 1 1\n1 0 0 0 0\n1 0 0 0 0\n");
  }, {"claims K = 1", "3 rows", "20 bytes"});
  run.refuses("load: a missing row", [&] { load1("freqmc-expected-power 1 1\n1 0 0 0 0        \n1 0 0 0 0        \n"); },
              {"truncated", "row 2", "(1)"});
  run.refuses("load: a negative count", [&] { load1(shard1("-5 0 0 0 0")); }, {"n = \"-5\"", "count"});
  run.refuses("load: a count 16.75", [&] { load1(shard1("16.75 0 0 0 0")); }, {"16.75"});
  run.refuses("load: a count +3", [&] { load1(shard1("+3 0 0 0 0")); }, {"+3"});
  run.refuses("load: a count 0x10", [&] { load1(shard1("0x10 0 0 0 0")); }, {"0x10"});
  run.refuses("load: a count past 2^64", [&] { load1(shard1("18446744073709551616 0 0 0 0")); }, {"18446744073709551616"});
  run.refuses("load: a NaN mean", [&] { load1(shard1("2 nan 0 0 0")); }, {"mean", "nan"});
  run.refuses("load: an infinite M2", [&] { load1(shard1("2 0 inf 0 0")); }, {"M2", "inf"});
  run.refuses("load: a mean of 1e999", [&] { load1(shard1("2 1e999 0 0 0")); }, {"mean", "1e999"});
  run.refuses("load: a negative M2", [&] { load1(shard1("2 0 -1 0 1")); }, {"M2", "-1"});
  run.refuses("load: a negative M4", [&] { load1(shard1("2 0 1 0 -1")); }, {"M4", "-1"});
  run.refuses("load: n = 0 with a mean", [&] { load1(shard1("0 0.5 0 0 0")); }, {"n = 0"});
  run.refuses("load: n = 1 with a spread", [&] { load1(shard1("1 0.5 0.25 0 0")); }, {"n = 1"});
  run.refuses("load: counts that differ between rows", [&] {
    load1("freqmc-expected-power 1 1\n4 0 0 0 0\n4 0 0 0 0\n3 0 0 0 0\n");
  }, {"row 2", "n = 3", "n = 4"});
  run.refuses("load: four fields", [&] { load1(shard1("2 0 0 0.5")); }, {"4 fields"});
  run.refuses("load: six fields", [&] { load1(shard1("2 0 0 0 0 0")); }, {"6 fields"});
  run.refuses("load: a word for a number", [&] { load1(shard1("2 0 zero 0 0")); }, {"M2", "zero"});
  run.refuses("load: a number with a suffix", [&] { load1(shard1("2 0 0 0 1.5x")); }, {"M4", "1.5x"});
  run.refuses("load: a decimal comma", [&] { load1(shard1("2 0,5 0 0 0")); }, {"mean", "0,5"});
  run.refuses("load: content after the last row", [&] { load1(shard1("1 0 0 0 0") + "garbage\n"); }, {"after the last row"});
  run.refuses("load: a row beyond the grid", [&] { load1(shard1("1 0 0 0 0") + "1 0 0 0 0\n"); }, {"after the last row"});
  run.refuses("load: a line of 10000 characters", [&] { load1(shard1("1 0 0 0 0" + std::string(10000, ' '))); },
              {"longer than"});
  run.refuses("load: a NUL byte in a row", [&] { load1(shard1(std::string("1 0 0 0 0\0 7", 12))); }, {"row 0", "NUL"});

  run.holds("save and load: the same bits at every frequency", [&] {
    const ExpectedPower<2> e = expected_power(patterns::Jittered<2>{5}, 16, FrequencyGrid<2>(3), 0, 10);
    std::stringstream file;
    e.save(file);
    const ExpectedPower<2> back = ExpectedPower<2>::load(file, "memory");
    for (std::size_t f = 0; f < e.grid().size(); ++f)
      if (!same_state(back.moments(f), e.moments(f))) return false;
    return back.realizations() == 10 && back.grid() == e.grid();
  });
  run.holds("save and load of subnormal and huge moments: the same bits", [&] {
    const FrequencyGrid<1> g(1);
    ExpectedPower<1> e(g);
    PowerSpectrum<1> a(g), b(g);
    a[0] = 4.9406564584124654e-324, a[1] = 1e-310, a[2] = 1e60;
    b[0] = 0.0, b[1] = 2.5e-308, b[2] = 3e59;
    e.add(a);
    e.add(b);
    e.add(a);
    std::stringstream file;
    e.save(file);
    const ExpectedPower<1> back = ExpectedPower<1>::load(file);
    for (std::size_t f = 0; f < g.size(); ++f)
      if (!same_state(back.moments(f), e.moments(f))) return false;
    return true;
  });
  run.holds("save and load through a file", [&] {
    const ExpectedPower<1> e = expected_power(patterns::Poisson<1>{2}, 5, FrequencyGrid<1>(4), 0, 6);
    const std::string path = "battery_analysis_shard.txt";
    e.save(path);
    const ExpectedPower<1> back = ExpectedPower<1>::load(path);
    std::remove(path.c_str());
    for (std::size_t f = 0; f < e.grid().size(); ++f)
      if (!same_state(back.moments(f), e.moments(f))) return false;
    return true;
  });
  run.holds("load: CRLF, tabs and extra spaces; values 0.25 and 0.75 (mean 0.5, variance 0.125)", [&] {
    const ExpectedPower<1> e = load1("freqmc-expected-power  1\t0\r\n  2 \t 0.5  0.125 0 0.0078125\r\n\r\n\n");
    return e.realizations() == 2 && e.mean({0}) == 0.5 && e.moments(0).variance() == 0.125;
  });
  run.holds("load: the last line without a newline", [&] {
    return load2("freqmc-expected-power 2 0\n3 0.5 0.125 0 0.0078125").realizations() == 3;
  });
  run.holds("load: a last row of 9 bytes without a newline (the size check allows it)", [&] {
    const ExpectedPower<1> e = load1("freqmc-expected-power 1 0\n1 5 0 0 0");
    return e.realizations() == 1 && e.mean({0}) == 5.0;
  });
  run.holds("a loaded shard merges with another", [&] {
    ExpectedPower<2> a = load2(ok);
    a.merge(load2(ok));
    return a.realizations() == 6 && a.mean({0, 0}) == 0.5;
  });
  run.holds("save gives the stream its format back", [&] {
    std::ostringstream out;
    out << std::scientific << std::setprecision(3);
    load2(ok).save(out);
    return out.str() == ok && out.precision() == 3 && (out.flags() & std::ios_base::floatfield) == std::ios_base::scientific;
  });
  run.report();
}

TEST_CASE("battery analysis: second-moment models and predicted_variance", "[battery][analysis]") {
  battery::Run run("analysis/variance");
  const FrequencyGrid<1> g4(4);

  run.refuses("JitteredMoments<2>{0}", [&] { JitteredMoments<2>{0}; }, {"strata", "= 0"});
  run.refuses("JitteredMoments<1>{-3}", [&] { JitteredMoments<1>{-3}; }, {"strata", "-3"});
  run.refuses("JitteredMoments<1>{INT64_MAX}", [&] { JitteredMoments<1>{std::numeric_limits<std::int64_t>::max()}; },
              {"2^62"});
  run.refuses("LatinHypercubeMoments<2>{0}", [&] { LatinHypercubeMoments<2>{0}; }, {"points N", "= 0"});
  run.refuses("LatinHypercubeMoments<1>{-1}", [&] { LatinHypercubeMoments<1>{-1}; }, {"-1"});
  run.refuses("PoissonMoments<2>{0}", [&] { PoissonMoments<2>{0}; }, {"N = 0"});
  run.refuses("ShiftedMoments over zero strata", [&] { (void)ShiftedMoments<JitteredMoments<1>>{{0}}; }, {"strata"});
  run.refuses("FixedPatternMoments: mean outside its grid", [&] {
    FixedPatternMoments<1>(patterns::regular_grid<1>(4), g4).mean({5});
  }, {"K = 4", "(5)"});
  run.refuses("FixedPatternMoments used with a larger grid", [&] {
    predicted_variance(FixedPatternMoments<1>(patterns::regular_grid<1>(4), g4), trig(1), FrequencyGrid<1>(6));
  }, {"K = 4", "outside"});
  run.refuses("predicted_variance: squared_norm() NaN", [&] {
    NormedProbe f;
    f.norm2 = kNaN;
    predicted_variance(PoissonMoments<1>{4}, f, g4);
  }, {"squared_norm()", "nan"});
  run.refuses("predicted_variance: squared_norm() negative", [&] {
    NormedProbe f;
    f.norm2 = -1;
    predicted_variance(PoissonMoments<1>{4}, f, g4);
  }, {"squared_norm()", "-1"});
  run.refuses("predicted_variance: squared_norm() inf", [&] {
    NormedProbe f;
    f.norm2 = kInf;
    predicted_variance(JitteredMoments<1>{4}, f, g4);
  }, {"squared_norm()", "inf"});
  run.refuses("predicted_variance: tail_bound(K) NaN", [&] {
    Probe f;
    f.tail = kNaN;
    predicted_variance(PoissonMoments<1>{4}, f, g4);
  }, {"tail_bound(K)", "nan"});
  run.refuses("predicted_variance: a NaN coefficient", [&] {
    Probe f;
    f.bad_k = 4;
    f.bad_value = kNaN;
    predicted_variance(JitteredMoments<1>{2}, f, g4);
  }, {"coefficient", "(4)"});

  const double c2 = kC2;
  run.holds("one stratum is one uniform point: Var = 2|c|²", [&] {
    const VariancePrediction v = predicted_variance(JitteredMoments<1>{1}, trig(1), g4);
    return close(v.variance, 2 * c2, 1e-15) && close(v.bias, 0.0, 1e-16);
  });
  run.holds("a Latin hypercube of one point: Var = 2|c|², a finite bound", [&] {
    const VariancePrediction v = predicted_variance(LatinHypercubeMoments<1>{1}, trig(1), g4);
    return close(v.variance, 2 * c2, 1e-15) && v.std_truncation_bound && std::isfinite(*v.std_truncation_bound);
  });
  run.holds("a Latin hypercube of one point in 2-D: C(k, k) = 1", [&] {
    const LatinHypercubeMoments<2> m{1};
    return m.covariance({1, 2}, {1, 2}).real() == 1.0 && m.covariance({0, 0}, {0, 0}).real() == 0.0 &&
           m.remainder_factor() == 1.0;
  });
  run.holds("Poisson of 5 points: Var = 2|c|²/5", [&] {
    return close(predicted_variance(PoissonMoments<1>{5}, trig(2), g4).variance, 2 * c2 / 5, 1e-15);
  });
  run.holds("1-D jitter of 8 strata at k = 1: Var = 2|c|²(1 − sinc²(π/8))/8", [&] {
    const double x = kPi / 8, sinc = std::sin(x) / x;
    const double expected = 2 * c2 * (1 - sinc * sinc) / 8;
    return close(predicted_variance(JitteredMoments<1>{8}, trig(1), g4).variance, expected, 1e-14 * expected);
  });
  run.holds("jitter of 2^62 strata: C(1, 1) = (π/n)²/3/n to 1e-14", [&] {
    const double n = 0x1.0p62, x = kPi / n, expected = x * x / 3 / n;
    return close(JitteredMoments<1>{std::int64_t{1} << 62}.covariance({1}, {1}).real(), expected, 1e-14 * expected);
  });
  run.holds("a regular grid of 8, band 3: variance 0, bias 0", [&] {
    const VariancePrediction v = predicted_variance(FixedPatternMoments<1>(patterns::regular_grid<1>(8), g4), trig(3), g4);
    return v.variance == 0.0 && close(v.bias, 0.0, 1e-15);
  });
  run.holds("a shifted regular grid of 8 at frequency 8: Var = 2|c|², bias 0", [&] {
    const FrequencyGrid<1> g8(8);
    const VariancePrediction v =
        predicted_variance(ShiftedMoments<FixedPatternMoments<1>>{{patterns::regular_grid<1>(8), g8}}, trig(8), g8);
    return close(v.variance, 2 * c2, 1e-14) && close(v.bias, 0.0, 1e-15);
  });
  run.holds("K = 0: variance 0 and bias 0 for jitter", [&] {
    const VariancePrediction v = predicted_variance(JitteredMoments<1>{4}, trig(1), FrequencyGrid<1>(0));
    return v.variance == 0.0 && v.bias == 0.0;
  });
  run.holds("an infinite tail bound: no truncation bound", [&] {
    Probe f;
    f.tail = kInf;
    return !predicted_variance(PoissonMoments<1>{4}, f, g4).std_truncation_bound.has_value();
  });
  run.report();
}

TEST_CASE("battery analysis: measured_error", "[battery][analysis]") {
  battery::Run run("analysis/measured error");
  const auto shifted8 = [](std::size_t, std::uint64_t r) { return patterns::regular_grid<1>(8, static_cast<double>(r % 8) / 8.0); };

  run.refuses("count = 0", [&] { measured_error(shifted8, 8, trig(1), 0, 0); }, {"measured_error", "count = 0"});
  run.refuses("a wrapping range", [&] { measured_error(shifted8, 8, trig(1), kU64Max, 2); }, {"wrap"});
  run.refuses("the integrand is NaN at a point of realization 3", [&] {
    Probe f;
    f.nan_at = 0.375;  // a node of regular(8) for offset 0 (realizations 0 and 8)
    measured_error(shifted8, 8, f, 3, 7);
  }, {"realization 8", "nan", "point 3"});
  run.refuses("integral() NaN, with the realization", [&] {
    Probe f;
    f.integral_value = kNaN;
    measured_error(shifted8, 8, f, 2, 1);
  }, {"realization 2", "integral()"});
  run.refuses("N = 0, refused by the generator, with the realization", [&] {
    measured_error(patterns::Poisson<1>{1}, 0, trig(1), 0, 2);
  }, {"realization 0"});
  run.refuses("errors whose moments overflow", [&] {
    const auto alternating = [](std::size_t, std::uint64_t r) { return points1({0.5}, {r % 2 ? 1e300 : -1e300}); };
    measured_error(alternating, 1, Probe{}, 0, 2);
  }, {"realization 1", "overflows"});

  run.holds("shifted regular grids, band 3: every error 0", [&] {
    const RunningMoments m = measured_error(shifted8, 8, trig(3), 0, 5);
    return m.count() == 5 && close(m.mean(), 0.0, 1e-15) && m.variance() <= 1e-30;
  });
  run.holds("the last realization of the 64-bit range", [&] {
    return measured_error(shifted8, 8, trig(3), kU64Max - 1, 1).count() == 1;
  });
  run.holds("one realization: standard error +inf, not 0", [&] {
    return measured_error(shifted8, 8, trig(3), 0, 1).standard_error() == kInf;
  });
  run.holds("frequency 8 on unshifted grids: every error is 2 Re c", [&] {
    const auto fixed = [](std::size_t, std::uint64_t) { return patterns::regular_grid<1>(8); };
    const RunningMoments m = measured_error(fixed, 8, trig(8), 0, 4);
    return close(m.mean(), 0.5, 1e-15) && m.variance() <= 1e-30;
  });
  run.report();
}

TEST_CASE("battery analysis: run_sweep", "[battery][analysis][sweeps]") {
  battery::Run run("analysis/run_sweep");
  const auto regular = [](std::size_t N, std::uint64_t r) { return patterns::regular_grid<1>(N, static_cast<double>(r % 4) / 4.0); };
  const std::vector<SweepSampler<1>> samplers = {SweepSampler<1>{"regular", regular}};
  const std::vector<SweepIntegrand<1>> integrands = {sweep_integrand("trig3", trig(3))};
  const std::vector<std::uint64_t> Ns = {8, 16};
  auto named = [&](const std::string& name) { return std::vector<SweepSampler<1>>{SweepSampler<1>{name, regular}}; };

  run.refuses("no samplers", [&] { run_sweep<1>({}, integrands, Ns, 0, 2); }, {"no samplers"});
  run.refuses("no integrands", [&] { run_sweep<1>(samplers, {}, Ns, 0, 2); }, {"no integrands"});
  run.refuses("no N", [&] { run_sweep<1>(samplers, integrands, {}, 0, 2); }, {"no N"});
  run.refuses("count = 0", [&] { run_sweep<1>(samplers, integrands, Ns, 0, 0); }, {"count = 0"});
  run.refuses("a wrapping range", [&] { run_sweep<1>(samplers, integrands, Ns, kU64Max - 3, 10); }, {"wrap"});
  run.refuses("N = 0", [&] { run_sweep<1>(samplers, integrands, {8, 0}, 0, 2); }, {"N[1] = 0"});
  run.refuses("N twice", [&] { run_sweep<1>(samplers, integrands, {8, 16, 8}, 0, 2); }, {"N = 8", "twice"});
  run.refuses("a sampler without a generator", [&] {
    run_sweep<1>({SweepSampler<1>{"empty", {}}}, integrands, Ns, 0, 2);
  }, {"\"empty\"", "no generator"});
  run.refuses("an integrand without an error function", [&] {
    run_sweep<1>(samplers, {SweepIntegrand<1>{"empty", {}}}, Ns, 0, 2);
  }, {"\"empty\"", "no error function"});
  run.refuses("two samplers of one name", [&] {
    run_sweep<1>({SweepSampler<1>{"a", regular}, SweepSampler<1>{"a", regular}}, integrands, Ns, 0, 2);
  }, {"two samplers", "\"a\""});
  run.refuses("two integrands of one name", [&] {
    run_sweep<1>(samplers, {sweep_integrand("f", trig(1)), sweep_integrand("f", trig(2))}, Ns, 0, 2);
  }, {"two integrands", "\"f\""});
  run.refuses("an empty name", [&] { run_sweep<1>(named(""), integrands, Ns, 0, 2); }, {"empty"});
  run.refuses("a name with a quote", [&] { run_sweep<1>(named("a\"b"), integrands, Ns, 0, 2); }, {"quote"});
  run.refuses("a name with a backslash", [&] { run_sweep<1>(named("a\\b"), integrands, Ns, 0, 2); }, {"backslash"});
  run.refuses("a name with a newline", [&] { run_sweep<1>(named("a\nb"), integrands, Ns, 0, 2); }, {"control"});
  run.refuses("a name with byte 0xff", [&] { run_sweep<1>(named("a\xff"), integrands, Ns, 0, 2); }, {"UTF-8", "byte 1"});
  run.refuses("a name with an overlong '/'", [&] { run_sweep<1>(named("\xc0\xaf"), integrands, Ns, 0, 2); }, {"UTF-8"});
  run.refuses("a name with a surrogate", [&] { run_sweep<1>(named("x\xed\xa0\x80"), integrands, Ns, 0, 2); }, {"UTF-8"});
  run.refuses("a name cut inside a character", [&] { run_sweep<1>(named("\xe6\x97"), integrands, Ns, 0, 2); }, {"UTF-8"});
  run.refuses("an error that is NaN, with the cell and realization", [&] {
    const SweepIntegrand<1> nan{"nan", [](const SamplingPattern<1>&, std::uint64_t r) { return r == 3 ? kNaN : 0.0; }};
    run_sweep<1>(samplers, {nan}, Ns, 0, 5);
  }, {"regular", "nan", "N = 8", "realization 3"});
  run.refuses("an error that is inf", [&] {
    const SweepIntegrand<1> inf{"inf", [](const SamplingPattern<1>&, std::uint64_t) { return kInf; }};
    run_sweep<1>(samplers, {inf}, Ns, 0, 5);
  }, {"inf", "realization 0"});
  run.refuses("the integrand refuses a point: the cell and realization in front", [&] {
    Probe f;
    f.nan_at = 0.25;  // node 2 of regular(8) at offset 0 (realization 0)
    run_sweep<1>(samplers, {sweep_integrand("probe", f)}, Ns, 0, 3);
  }, {"probe", "N = 8", "realization 0", "point 2"});
  run.refuses("the sampler refuses: its name and realization in front", [&] {
    const SweepSampler<1> bad{"bad", [](std::size_t N, std::uint64_t r) {
      return r == 1 ? points1({1.5}, {1.0}) : patterns::regular_grid<1>(N);  // a coordinate outside [0, 1)
    }};
    run_sweep<1>({bad}, integrands, Ns, 0, 3);
  }, {"\"bad\"", "N = 8", "realization 1", "1.5"});
  run.refuses("realizations past memory", [&] { run_sweep<1>(samplers, integrands, Ns, 0, std::uint64_t{1} << 62); },
              {"run_sweep"});

  run.holds("valid UTF-8 names", [&] {
    const SweepResult r = run_sweep<1>({SweepSampler<1>{"σ-jitter 日本", regular}}, integrands, {8}, 0, 1);
    return r.cells.size() == 1 && r.cells[0].sampler == "σ-jitter 日本";
  });
  run.holds("band 3 on regular grids: every error 0, realizations in order", [&] {
    const SweepResult r = run_sweep<1>(samplers, integrands, Ns, 0, 6);
    if (r.cells.size() != 2) return false;
    for (const SweepCell& c : r.cells) {
      if (c.realizations != std::vector<std::uint64_t>{0, 1, 2, 3, 4, 5} || c.errors.size() != 6) return false;
      for (double e : c.errors)
        if (!close(e, 0.0, 1e-15)) return false;
    }
    return r.cells[0].N == 8 && r.cells[1].N == 16;
  });
  run.holds("the last realizations of the 64-bit range", [&] {
    const SweepResult r = run_sweep<1>(samplers, integrands, {8}, kU64Max - 2, 2);
    return r.cells[0].realizations == std::vector<std::uint64_t>{kU64Max - 2, kU64Max - 1};
  });
  run.holds("cells sorted by (sampler, integrand, N)", [&] {
    const SweepResult r = run_sweep<1>({SweepSampler<1>{"b", regular}, SweepSampler<1>{"a", regular}},
                                       {sweep_integrand("z", trig(1)), sweep_integrand("y", trig(2))}, {16, 8}, 0, 1);
    return r.cells.size() == 8 && r.cells[0].sampler == "a" && r.cells[0].integrand == "y" && r.cells[0].N == 8 &&
           r.cells[7].sampler == "b" && r.cells[7].integrand == "z" && r.cells[7].N == 16;
  });
  run.report();
}

namespace {

/// A cell with errors ±a alternating over M realizations from `first`.
SweepCell alternating(const std::string& s, std::uint64_t N, double a, std::uint64_t first = 0, std::size_t M = 8) {
  SweepCell c;
  c.sampler = s;
  c.integrand = "f";
  c.N = N;
  for (std::size_t i = 0; i < M; ++i) c.realizations.push_back(first + i), c.errors.push_back(i % 2 ? -a : a);
  return c;
}

}  // namespace

TEST_CASE("battery analysis: SweepResult merge and rate, fit_rate", "[battery][analysis][sweeps]") {
  battery::Run run("analysis/sweep results and rates");
  SweepResult base;
  base.cells = {alternating("s", 16, 0.5)};

  run.refuses("merge: a shard that shares a realization", [&] {
    SweepResult r = base;
    SweepResult other;
    other.cells = {alternating("s", 16, 0.5, 7, 2)};
    r.merge(other);
  }, {"share realization 7"});
  run.refuses("merge: with itself", [&] {
    SweepResult r = base;
    r.merge(r);
  }, {"share realization 0"});
  run.refuses("merge: a cell with more errors than realizations", [&] {
    SweepResult r = base, other;
    other.cells = {alternating("t", 16, 0.5)};
    other.cells[0].errors.push_back(1.0);
    r.merge(other);
  }, {"8 realizations but 9 errors"});
  run.refuses("merge: realizations out of order", [&] {
    SweepResult r = base, other;
    other.cells = {alternating("t", 16, 0.5)};
    std::swap(other.cells[0].realizations[2], other.cells[0].realizations[3]);
    r.merge(other);
  }, {"increase"});
  run.refuses("merge: a NaN error", [&] {
    SweepResult r = base, other;
    other.cells = {alternating("t", 16, 0.5)};
    other.cells[0].errors[4] = kNaN;
    r.merge(other);
  }, {"errors[4]", "nan"});
  run.refuses("merge: a negative time", [&] {
    SweepResult r = base, other;
    other.cells = {alternating("t", 16, 0.5)};
    other.cells[0].seconds = -1;
    r.merge(other);
  }, {"seconds"});
  run.refuses("merge: a result that holds one key twice", [&] {
    SweepResult r;
    r.cells = {alternating("s", 16, 0.5, 0, 2), alternating("s", 16, 0.5, 2, 2)};
    r.merge(SweepResult{});
  }, {"twice"});
  run.refuses("rate: no such cells", [&] { base.rate("nobody", "f"); }, {"no cell", "\"nobody\""});
  run.refuses("rate: fewer than 3 points", [&] { base.rate("s", "f"); }, {"3 points"});
  run.refuses("mse_standard_error of errors whose squares overflow", [&] {
    SweepCell c = alternating("s", 16, 1e200);
    c.errors[1] = 1.0;
    c.mse_standard_error();
  }, {"squared errors", "s × f"});
  const std::vector<double> N = {16, 64, 256, 1024}, v = {1e-2, 1e-3, 1e-4, 1e-5}, se = {1e-3, 1e-4, 1e-5, 1e-6};
  run.refuses("fit_rate: lengths differ", [&] { fit_rate(N, {1, 2}, se); }, {"differ in length"});
  run.refuses("fit_rate: confidence 0", [&] { fit_rate(N, v, se, 0.0); }, {"confidence"});
  run.refuses("fit_rate: confidence 1", [&] { fit_rate(N, v, se, 1.0); }, {"confidence"});
  run.refuses("fit_rate: confidence NaN", [&] { fit_rate(N, v, se, kNaN); }, {"confidence"});
  run.refuses("fit_rate: confidence 1 − 1e-17 (1 − confidence rounds to 0)", [&] { fit_rate(N, v, se, 1.0 - 1e-17); },
              {"confidence"});
  run.refuses("fit_rate: N NaN", [&] { fit_rate({16, kNaN, 256, 1024}, v, se); }, {"N[1]", "nan"});
  run.refuses("fit_rate: N negative", [&] { fit_rate({16, 64, -256, 1024}, v, se); }, {"N[2]", "-256"});
  run.refuses("fit_rate: N inf", [&] { fit_rate({16, 64, 256, kInf}, v, se); }, {"N[3]", "inf"});
  run.refuses("fit_rate: a NaN value", [&] { fit_rate(N, {1e-2, kNaN, 1e-4, 1e-5}, se); }, {"values[1]", "nan"});
  run.refuses("fit_rate: a negative value", [&] { fit_rate(N, {1e-2, 1e-3, -1e-4, 1e-5}, se); }, {"values[2]"});
  run.refuses("fit_rate: an infinite value", [&] { fit_rate(N, {kInf, 1e-3, 1e-4, 1e-5}, se); }, {"values[0]", "inf"});
  run.refuses("fit_rate: a NaN error", [&] { fit_rate(N, v, {1e-3, 1e-4, kNaN, 1e-6}); }, {"errors[2]", "nan"});
  run.refuses("fit_rate: a negative error", [&] { fit_rate(N, v, {1e-3, -1e-4, 1e-5, 1e-6}); }, {"errors[1]"});
  run.refuses("fit_rate: one N only", [&] { fit_rate({64, 64, 64}, {1e-3, 1e-3, 1e-3}, {1e-4, 1e-4, 1e-4}); }, {"distinct"});
  run.refuses("fit_rate: too few weighted points", [&] { fit_rate(N, {1e-2, 0, 0, 1e-5}, se); }, {"3 points", "has 2"});

  run.holds("a refused merge leaves the result as it was", [&] {
    SweepResult r = base, other;
    other.cells = {alternating("a", 8, 0.5), alternating("s", 16, 0.5, 3, 1)};
    try {
      r.merge(other);
    } catch (const invalid_argument&) {
    }
    return r.cells.size() == 1 && r.cells[0].realizations == base.cells[0].realizations;
  });
  run.holds("disjoint shards merge to the whole", [&] {
    SweepResult a, b;
    a.cells = {alternating("s", 16, 0.5, 0, 4)};
    b.cells = {alternating("s", 16, 0.5, 4, 4), alternating("t", 8, 0.25)};
    a.merge(b);
    return a.cells.size() == 2 && a.cells[0].sampler == "s" && a.cells[0].errors == base.cells[0].errors &&
           a.cells[0].realizations == base.cells[0].realizations && a.cells[1].sampler == "t";
  });
  run.holds("an exact power law: α = 2, χ² = 0, the interval from the stated errors", [&] {
    std::vector<double> n, w, s;
    for (int m = 4; m <= 10; ++m) {
      n.push_back(std::ldexp(1.0, m));
      w.push_back(3 * std::pow(n.back(), -2.0));
      s.push_back(0.1 * w.back());
    }
    const RateFit fit = fit_rate(n, w, s);
    double mean = 0, sxx = 0;
    for (double x : n) mean += std::log(x) / 7;
    for (double x : n) sxx += (std::log(x) - mean) * (std::log(x) - mean) / (0.1 * 0.1);
    const double expected = 1.959963984540054 / std::sqrt(sxx);
    return close(fit.alpha, 2.0, 1e-12) && fit.chi2_per_dof < 1e-20 && close(fit.alpha_error, expected, 1e-9 * expected) &&
           close(fit.log_c, std::log(3.0), 1e-11);
  });
  run.holds("relative errors of 1e-200: the weights do not overflow", [&] {
    std::vector<double> n, w, s;
    for (int m = 4; m <= 8; ++m) {
      n.push_back(std::ldexp(1.0, m));
      w.push_back(std::pow(n.back(), -1.5));
      s.push_back(1e-200 * w.back() * (1 + 0.1 * m));
    }
    const RateFit fit = fit_rate(n, w, s);
    return close(fit.alpha, 1.5, 1e-12) && std::isfinite(fit.alpha_error) && fit.alpha_error >= 0;
  });
  run.holds("points of value 0 or infinite error carry no weight", [&] {
    const RateFit fit = fit_rate({4, 16, 64, 256, 1024, 4096}, {1.0 / 16, 0, 1.0 / 4096, 1.0 / 65536, 1.0 / 1048576, 1e-3},
                                 {1e-3, 1e-3, 1e-5, 1e-6, 1e-8, kInf});
    return fit.points == 4 && close(fit.alpha, 2.0, 1e-12);
  });
  run.holds("rate of cells whose variance is exactly M a²/(M − 1), a = 1/N: α = 2", [&] {
    SweepResult r;
    for (std::uint64_t n : {16, 64, 256, 1024}) r.cells.push_back(alternating("s", n, 1.0 / static_cast<double>(n)));
    const RateFit fit = r.rate("s", "f");
    return fit.points == 4 && close(fit.alpha, 2.0, 1e-12);
  });
  run.report();
}

#ifdef FREQMC_HAVE_JSON
namespace {

SweepResult read_text(const std::string& text) {
  std::istringstream in(text);
  return read_sweep_json(in);
}
/// One cell with its fields given as JSON text.
std::string one_cell(const std::string& N = "4", const std::string& realizations = "[0, 1]",
                     const std::string& errors = "[0.5, -0.25]", const std::string& seconds = "0.5") {
  return "{\"cells\": [{\"sampler\": \"s\", \"integrand\": \"f\", \"N\": " + N + ", \"seconds\": " + seconds +
         ", \"realizations\": " + realizations + ", \"errors\": " + errors + "}]}";
}
std::string written(const SweepResult& r) {
  std::ostringstream out;
  write_sweep_json(out, r);
  return out.str();
}

}  // namespace

TEST_CASE("battery analysis: sweep JSON", "[battery][analysis][files]") {
  battery::Run run("analysis/sweep JSON");

  run.refuses("a negative N", [&] { read_text(one_cell("-5")); }, {"cells[0].N", "-5", "negative"});
  run.refuses("N = 16.75", [&] { read_text(one_cell("16.75")); }, {"cells[0].N", "16.75", "not an integer"});
  run.refuses("N = 1e3", [&] { read_text(one_cell("1e3")); }, {"cells[0].N", "not an integer"});
  run.refuses("N = 0", [&] { read_text(one_cell("0")); }, {"cells[0].N = 0"});
  run.refuses("N past 2^64", [&] { read_text(one_cell("18446744073709551616")); }, {"cells[0].N", "not an integer"});
  run.refuses("N as a string", [&] { read_text(one_cell("\"4\"")); }, {"cells[0].N", "string"});
  run.refuses("NaN (not JSON)", [&] { read_text(one_cell("4", "[0, 1]", "[NaN, 1]")); }, {"line 1", "column"});
  run.refuses("an error of 1e400", [&] { read_text(one_cell("4", "[0, 1]", "[0.5, 1e400]")); },
              {"cells[0].errors[1]", "overflow"});
  run.refuses("seconds of -1e400", [&] { read_text(one_cell("4", "[0, 1]", "[0.5, 1]", "-1e400")); },
              {"cells[0].seconds", "overflow"});
  run.refuses("a negative realization", [&] { read_text(one_cell("4", "[0, -1]")); }, {"cells[0].realizations[1]", "negative"});
  run.refuses("a realization 1.5", [&] { read_text(one_cell("4", "[0, 1.5]")); }, {"cells[0].realizations[1]", "1.5"});
  run.refuses("a realization as null", [&] { read_text(one_cell("4", "[null, 1]")); }, {"cells[0].realizations[0]", "null"});
  run.refuses("an error as a string", [&] { read_text(one_cell("4", "[0, 1]", "[\"0.5\", 1]")); },
              {"cells[0].errors[0]", "string"});
  run.refuses("errors as an object", [&] { read_text(one_cell("4", "[0, 1]", "{\"a\": 1}")); }, {"cells[0].errors", "object"});
  run.refuses("realizations as a number", [&] { read_text(one_cell("4", "7")); }, {"cells[0].realizations", "number"});
  run.refuses("negative seconds", [&] { read_text(one_cell("4", "[0, 1]", "[0.5, 1]", "-2")); }, {"seconds"});
  run.refuses("more errors than realizations", [&] { read_text(one_cell("4", "[0, 1]", "[0.5, 1, 2]")); },
              {"2 realizations but 3 errors"});
  run.refuses("realizations out of order", [&] { read_text(one_cell("4", "[1, 0]")); }, {"realizations[1]", "increase"});
  run.refuses("a realization twice", [&] { read_text(one_cell("4", "[3, 3]")); }, {"increase"});
  run.refuses("a missing key: errors of the next cell are not pulled in", [&] {
    read_text("{\"cells\": [{\"sampler\": \"s\", \"integrand\": \"f\", \"N\": 4, \"seconds\": 0, \"realizations\": [0]},"
              " {\"sampler\": \"t\", \"integrand\": \"f\", \"N\": 4, \"seconds\": 0, \"realizations\": [0], \"errors\": [1]}]}");
  }, {"cells[0]", "no key \"errors\""});
  run.refuses("a missing sampler", [&] {
    read_text("{\"cells\": [{\"integrand\": \"f\", \"N\": 4, \"seconds\": 0, \"realizations\": [], \"errors\": []}]}");
  }, {"cells[0]", "\"sampler\""});
  run.refuses("a key twice", [&] {
    read_text("{\"cells\": [{\"sampler\": \"s\", \"N\": 5, \"integrand\": \"f\", \"N\": 4, \"seconds\": 0, "
              "\"realizations\": [], \"errors\": []}]}");
  }, {"cells[0]", "\"N\" twice"});
  run.refuses("\"cells\" twice", [&] { read_text("{\"cells\": [], \"cells\": []}"); }, {"top level", "twice"});
  run.refuses("an unknown key in a cell", [&] {
    read_text("{\"cells\": [{\"sampler\": \"s\", \"integrand\": \"f\", \"N\": 4, \"seconds\": 0, \"realizations\": [], "
              "\"errors\": [], \"error\": []}]}");
  }, {"cells[0]", "unknown key \"error\""});
  run.refuses("an unknown key at the top", [&] { read_text("{\"cells\": [], \"version\": 2}"); }, {"unknown key \"version\""});
  run.refuses("no cells key", [&] { read_text("{}"); }, {"no key \"cells\""});
  run.refuses("cells as an object", [&] { read_text("{\"cells\": {}}"); }, {"\"cells\"", "object"});
  run.refuses("a cell as a number", [&] { read_text("{\"cells\": [3]}"); }, {"cells[0]", "number"});
  run.refuses("the top level a list", [&] { read_text("[]"); }, {"top level", "array"});
  run.refuses("empty input", [&] { read_text(""); }, {"sweep JSON"});
  run.refuses("trailing garbage", [&] { read_text(one_cell() + " x"); }, {"end of input"});
  run.refuses("truncated", [&] { const std::string t = one_cell(); read_text(t.substr(0, t.size() - 5)); }, {"sweep JSON"});
  run.refuses("lists nested past the schema", [&] { read_text(one_cell("4", "[0, 1]", "[[[[[[[[1]]]]]]]]")); },
              {"cells[0].errors", "nested deeper"});
  run.refuses("two cells of one key", [&] {
    read_text("{\"cells\": [{\"sampler\": \"s\", \"integrand\": \"f\", \"N\": 4, \"seconds\": 0, \"realizations\": [0], "
              "\"errors\": [1]}, {\"sampler\": \"s\", \"integrand\": \"f\", \"N\": 4, \"seconds\": 0, "
              "\"realizations\": [1], \"errors\": [1]}]}");
  }, {"cells[1]", "cells[0]"});
  run.refuses("a name with an escaped quote", [&] {
    read_text("{\"cells\": [{\"sampler\": \"a\\\"b\", \"integrand\": \"f\", \"N\": 4, \"seconds\": 0, "
              "\"realizations\": [], \"errors\": []}]}");
  }, {"cells[0].sampler", "quote"});
  run.refuses("an empty name", [&] {
    read_text("{\"cells\": [{\"sampler\": \"\", \"integrand\": \"f\", \"N\": 4, \"seconds\": 0, "
              "\"realizations\": [], \"errors\": []}]}");
  }, {"cells[0].sampler", "empty"});
  run.refuses("ill-formed UTF-8 in a name", [&] {
    read_text("{\"cells\": [{\"sampler\": \"\xff\", \"integrand\": \"f\", \"N\": 4, \"seconds\": 0, "
              "\"realizations\": [], \"errors\": []}]}");
  }, {"UTF-8"});
  run.refuses("write: a NaN error", [&] {
    SweepResult r;
    r.cells = {alternating("s", 4, 0.5)};
    r.cells[0].errors[3] = kNaN;
    written(r);
  }, {"cells[0]", "errors[3]", "nan"});
  run.refuses("write: errors and realizations of different lengths", [&] {
    SweepResult r;
    r.cells = {alternating("s", 4, 0.5)};
    r.cells[0].realizations.pop_back();
    written(r);
  }, {"7 realizations but 8 errors"});
  run.refuses("write: a name with a backslash", [&] {
    SweepResult r;
    r.cells = {alternating("x\\y", 4, 0.5)};
    written(r);
  }, {"cells[0]", "backslash"});
  run.refuses("write: two cells of one key", [&] {
    SweepResult r;
    r.cells = {alternating("s", 4, 0.5, 0, 2), alternating("s", 4, 0.5, 2, 2)};
    written(r);
  }, {"cells[1]", "repeats"});
  run.refuses("write: N = 0", [&] {
    SweepResult r;
    r.cells = {alternating("s", 0, 0.5)};
    written(r);
  }, {"N = 0"});

  run.holds("round trip: any finite double, bit for bit", [&] {
    SweepResult r;
    SweepCell c = alternating("bits", 4, 0.0, 0, 0);
    std::uint64_t state = 0x9E3779B97F4A7C15u;
    for (std::uint64_t i = 0; c.errors.size() < 3000; ++i) {
      state += 0x9E3779B97F4A7C15u;  // splitmix64
      std::uint64_t z = state;
      z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9u;
      z = (z ^ (z >> 27)) * 0x94D049BB133111EBu;
      z ^= z >> 31;
      double x;
      std::memcpy(&x, &z, sizeof x);
      if (!std::isfinite(x)) continue;
      c.realizations.push_back(i * 3);
      c.errors.push_back(x);
    }
    for (const double x : {0.0, -0.0, 4.9406564584124654e-324, -2.2250738585072009e-308, 1.7976931348623157e308, 0.1,
                           1.0 / 3.0})
      c.realizations.push_back(c.realizations.back() + 1), c.errors.push_back(x);
    c.realizations.back() = kU64Max;
    c.seconds = 1.0 / 7.0;
    r.cells = {c};
    const SweepResult back = read_text(written(r));
    if (back.cells.size() != 1 || back.cells[0].realizations != c.realizations) return false;
    for (std::size_t i = 0; i < c.errors.size(); ++i)
      if (!same_bits(back.cells[0].errors[i], c.errors[i])) return false;
    return same_bits(back.cells[0].seconds, c.seconds);
  });
  run.holds("keys in any order, spaces before colons, newlines: accepted", [&] {
    const SweepResult r = read_text(
        "\n{ \"cells\" :\n [ { \"errors\" : [ 0.5 , -0.25 ] ,\t\"N\" : 4 , \"realizations\" : [ 2 , 9 ] ,"
        " \"integrand\" : \"f\" , \"seconds\" : 0 , \"sampler\" : \"s\" } ]\n}\n");
    return r.cells.size() == 1 && r.cells[0].N == 4 && r.cells[0].errors == std::vector<double>{0.5, -0.25} &&
           r.cells[0].realizations == std::vector<std::uint64_t>{2, 9} && r.cells[0].seconds == 0.0;
  });
  run.holds("no cells: an empty result", [&] { return read_text("{\"cells\": []}").cells.empty(); });
  run.holds("integer errors and seconds read as doubles", [&] {
    const SweepResult r = read_text(one_cell("4", "[0, 1]", "[3, -2]", "1"));
    return r.cells[0].errors == std::vector<double>{3.0, -2.0} && r.cells[0].seconds == 1.0;
  });
  run.holds("an escaped non-ASCII name (\\u00e9)", [&] {
    const SweepResult r = read_text("{\"cells\": [{\"sampler\": \"caf\\u00e9\", \"integrand\": \"f\", \"N\": 4, "
                                    "\"seconds\": 0, \"realizations\": [], \"errors\": []}]}");
    return r.cells[0].sampler == "caf\xc3\xa9";
  });
  run.holds("UTF-8 names round-trip", [&] {
    SweepResult r;
    r.cells = {alternating("σ 日本", 4, 0.5)};
    const SweepResult back = read_text(written(r));
    return back.cells[0].sampler == "σ 日本" && back.cells[0].errors == r.cells[0].errors;
  });
  run.holds("cells read back sorted by key, whatever their order in the file", [&] {
    SweepResult r;
    r.cells = {alternating("b", 4, 0.5), alternating("a", 8, 0.5), alternating("a", 4, 0.5)};
    const SweepResult back = read_text(written(r));
    return back.cells.size() == 3 && back.cells[0].sampler == "a" && back.cells[0].N == 4 && back.cells[1].N == 8 &&
           back.cells[2].sampler == "b";
  });
  run.holds("a real sweep round-trips and merges like the original", [&] {
    const auto regular = [](std::size_t N, std::uint64_t r) { return patterns::regular_grid<1>(N, static_cast<double>(r % 5) / 5.0); };
    const SweepResult a = run_sweep<1>({SweepSampler<1>{"regular", regular}}, {sweep_integrand("t", trig(9))}, {4, 8}, 0, 3);
    SweepResult back = read_text(written(a));
    const SweepResult b = run_sweep<1>({SweepSampler<1>{"regular", regular}}, {sweep_integrand("t", trig(9))}, {4, 8}, 3, 2);
    back.merge(b);
    const SweepResult whole = run_sweep<1>({SweepSampler<1>{"regular", regular}}, {sweep_integrand("t", trig(9))}, {4, 8}, 0, 5);
    for (std::size_t i = 0; i < whole.cells.size(); ++i)
      if (back.cells[i].errors != whole.cells[i].errors) return false;
    return back.cells.size() == whole.cells.size();
  });
  run.report();
}
#endif

TEST_CASE("battery analysis: statistics helpers", "[battery][analysis][statistics]") {
  battery::Run run("analysis/statistics");

  run.refuses("RunningMoments::add(NaN)", [&] { RunningMoments().add(kNaN); }, {"nan"});
  run.refuses("RunningMoments::add(inf)", [&] { RunningMoments().add(kInf); }, {"inf"});
  run.refuses("RunningMoments::add: the moments overflow", [&] {
    RunningMoments m;
    m.add(1e200);
    m.add(-1e200);
  }, {"overflows"});
  run.refuses("RunningMoments::merge: the moments overflow", [&] {
    RunningMoments a, b;
    a.add(1e200);
    b.add(-1e200);
    a.merge(b);
  }, {"overflows"});
  run.refuses("from_state: NaN mean", [&] { RunningMoments::from_state({2, kNaN, 0, 0, 0}); }, {"mean", "nan"});
  run.refuses("from_state: negative M2", [&] { RunningMoments::from_state({2, 0, -1, 0, 1}); }, {"M2", "-1"});
  run.refuses("from_state: negative M4", [&] { RunningMoments::from_state({2, 0, 1, 0, -0.5}); }, {"M4", "-0.5"});
  run.refuses("from_state: inf M3", [&] { RunningMoments::from_state({2, 0, 1, kInf, 1}); }, {"M3", "inf"});
  run.refuses("from_state: n = 0 with moments", [&] { RunningMoments::from_state({0, 0, 1, 0, 1}); }, {"n = 0"});
  run.refuses("from_state: n = 1 with moments", [&] { RunningMoments::from_state({1, 3, 0, 0, 2}); }, {"n = 1"});
  run.refuses("normal_quantile(0)", [&] { normal_quantile(0.0); }, {"alpha", "0"});
  run.refuses("normal_quantile(1)", [&] { normal_quantile(1.0); }, {"alpha", "1"});
  run.refuses("normal_quantile(NaN)", [&] { normal_quantile(kNaN); }, {"alpha", "nan"});
  run.refuses("normal_quantile(1e-301)", [&] { normal_quantile(1e-301); }, {"alpha"});
  run.refuses("normal_quantile(-0.1)", [&] { normal_quantile(-0.1); }, {"alpha", "-0.1"});

  run.holds("a refused add leaves the accumulator as it was", [&] {
    RunningMoments m;
    m.add(1.0);
    m.add(3.0);
    const RunningMoments before = m;
    try {
      m.add(kNaN);
    } catch (const invalid_argument&) {
    }
    try {
      m.add(1e300);
    } catch (const invalid_argument&) {
    }
    return same_state(m, before);
  });
  run.holds("one value of 1e200: mean 1e200, variance 0, standard error +inf", [&] {
    RunningMoments m;
    m.add(1e200);
    return m.mean() == 1e200 && m.variance() == 0.0 && m.standard_error() == kInf && m.count() == 1;
  });
  run.holds("values 1e300 ± 0: mean exact, variance 0", [&] {
    RunningMoments m;
    for (int i = 0; i < 5; ++i) m.add(1e300);
    return m.mean() == 1e300 && m.variance() == 0.0;
  });
  run.holds("1, 2, 3, 4: mean 2.5, variance 5/3, M3 = 0, μ4 = 41/16", [&] {
    RunningMoments m;
    for (double x : {1.0, 2.0, 3.0, 4.0}) m.add(x);
    return m.mean() == 2.5 && close(m.variance(), 5.0 / 3.0, 4 * kU) && close(m.third_moment(), 0.0, 4 * kU) &&
           close(m.fourth_moment(), 41.0 / 16.0, 8 * kU);
  });
  run.holds("merge: an empty side changes nothing, self-merge doubles the count", [&] {
    RunningMoments m, e;
    for (double x : {1.0, 2.0, 4.0}) m.add(x);
    RunningMoments a = m;
    a.merge(e);
    RunningMoments b = e;
    b.merge(m);
    RunningMoments c = m;
    c.merge(c);
    return same_state(a, m) && same_state(b, m) && c.count() == 6 && c.mean() == m.mean();
  });
  run.holds("from_state(state()) restores the same bits", [&] {
    RunningMoments m;
    for (double x : {0.1, -7.25, 3e-310, 12.5}) m.add(x);
    return same_state(RunningMoments::from_state(m.state()), m);
  });
  run.holds("normal_quantile(0.05) = 1.959963984540054", [&] { return close(normal_quantile(0.05), 1.959963984540054, 1e-14); });
  run.holds("normal_quantile(1e-300): erfc(z/√2) = 1e-300 to 1e-12", [&] {
    const double z = normal_quantile(1e-300);
    return close(std::erfc(z / std::sqrt(2.0)) / 1e-300, 1.0, 1e-12);
  });
  run.holds("normal_quantile(1 − 2^-53): a tiny z > 0 with erfc(z/√2) = alpha to an ulp", [&] {
    // erfc near 1 is resolved only to 2^-53, so z (≈ √(π/2)·2^-53) is fixed only that far.
    const double alpha = 1.0 - 0x1.0p-53, z = normal_quantile(alpha);
    return z > 0 && z < 1e-15 && std::abs(std::erfc(z / std::sqrt(2.0)) - alpha) <= 2 * kU;
  });
  run.report();
}

TEST_CASE("battery analysis: sweep predictions", "[battery][analysis][sweeps]") {
  battery::Run run("analysis/sweep prediction");
  const FrequencyGrid<1> g(8);
  const auto regular4 = [](std::size_t, std::uint64_t) { return patterns::regular_grid<1>(4); };
  const ExpectedPower<1> power = expected_power(regular4, 4, g, 0, 3);

  run.refuses("spectral_mse: grids differ", [&] { spectral_mse(power, 4, PowerSpectrum<1>(FrequencyGrid<1>(3))); },
              {"K = 8", "K = 3"});
  run.refuses("spectral_mse: N = 0", [&] { spectral_mse(power, 0, PowerSpectrum<1>(g)); }, {"N = 0"});
  run.refuses("spectral_mse: no realizations", [&] { spectral_mse(ExpectedPower<1>(g), 4, PowerSpectrum<1>(g)); },
              {"no realizations"});
  run.refuses("spectral_mse: squared_norm NaN", [&] { spectral_mse(power, 4, PowerSpectrum<1>(g), kNaN); }, {"squared_norm"});
  run.refuses("spectral_mse: squared_norm inf", [&] { spectral_mse(power, 4, PowerSpectrum<1>(g), kInf); }, {"squared_norm"});
  run.refuses("spectral_mse: a negative integrand power", [&] {
    PowerSpectrum<1> f(g);
    f[3] = -1;
    spectral_mse(power, 4, f);
  }, {"(-5)", "-1"});
  run.refuses("spectral_mse: a NaN integrand power", [&] {
    PowerSpectrum<1> f(g);
    f[1] = kNaN;
    spectral_mse(power, 4, f);
  }, {"(-7)", "nan"});
  run.refuses("family_power: count 0", [&] { family_power([](std::uint64_t) { return trig(1); }, g, 0, 0); }, {"count = 0"});
  run.refuses("family_power: a wrapping range", [&] { family_power([](std::uint64_t) { return trig(1); }, g, kU64Max, 2); },
              {"wrap"});
  run.refuses("family_power: a member's NaN squared norm, with the member", [&] {
    family_power([](std::uint64_t r) { NormedProbe f; f.norm2 = r == 2 ? kNaN : 1.0; return f; }, g, 0, 4);
  }, {"member 2", "squared_norm()"});
  run.refuses("family_power: a member's NaN coefficient, with the member", [&] {
    family_power([](std::uint64_t r) { Probe f; f.bad_k = 1; f.bad_value = r == 1 ? kNaN : 0.0; return f; }, g, 0, 3);
  }, {"member 1", "coefficient"});
  run.refuses("integrand_power: |f̂|² overflows", [&] {
    Probe f;
    f.bad_k = 2;
    f.bad_value = 1e200;
    integrand_power(f, g);
  }, {"overflows", "(2)"});

  run.holds("the regular grid of 4 at frequency 4: MSE = 2|c|²·P(4)/N = 2|c|²", [&] {
    const SpectralPrediction p = spectral_mse(power, 4, integrand_power(trig(4), g));
    return close(p.band, 2 * kC2, 1e-14) && p.band_error == 0.0 && p.tail == 0.0;
  });
  run.holds("one realization: band error +inf, not 0", [&] {
    const SpectralPrediction p = spectral_mse(expected_power(regular4, 4, g, 0, 1), 4, integrand_power(trig(4), g));
    return close(p.band, 2 * kC2, 1e-14) && p.band_error == kInf;
  });
  run.holds("a family of one member is that member's power", [&] {
    const FamilyPower<1> f = family_power([](std::uint64_t) { return trig(3); }, g, 7, 1);
    return close(f.power.at({3}), kC2, 1e-17) && close(f.power.at({-3}), kC2, 1e-17) && f.power.at({1}) == 0.0 &&
           close(f.squared_norm, 0.25 + 2 * kC2, 1e-16);
  });
  run.holds("the white tail: (‖f‖² − Σ_K |f̂|²)/N", [&] {
    const SpectralPrediction p = spectral_mse(power, 4, integrand_power(trig(3), g), 0.25 + 2 * kC2 + 0.4);
    return close(p.tail, 0.1, 1e-15);
  });
  run.report();
}
