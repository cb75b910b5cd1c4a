// SPDX-License-Identifier: MIT
// Battery: the spectrum evaluators (direct, fast, spectrum()) and the FFTW layer with bad
// and extreme inputs. Legal extremes are checked against tests/oracle.hpp (exact phases,
// long double, error ≈ 2^-64 relative per term) within the evaluator's stated accuracy:
// kDirectAccuracy = 1e-13·Σ|w| for the exact evaluator, tol·Σ|w| for the fast one.
#include <freqmc/fft.hpp>
#include <freqmc/freqmc.hpp>
#include <freqmc/spectrum/spectrum.hpp>

#include <cfloat>
#include <climits>
#include <cmath>
#include <complex>
#include <cstdio>
#include <fstream>
#include <limits>
#include <string>
#include <vector>

#include "battery/battery.hpp"
#include "oracle.hpp"

using namespace freqmc;

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

template <int Dim>
SamplingPattern<Dim> make_pattern(const std::vector<std::array<double, Dim>>& x, const std::vector<double>& w) {
  PointMatrix<Dim> m(Dim, static_cast<Eigen::Index>(x.size()));
  Eigen::VectorXd weights(static_cast<Eigen::Index>(w.size()));
  for (std::size_t i = 0; i < x.size(); ++i)
    for (int j = 0; j < Dim; ++j) m(j, static_cast<Eigen::Index>(i)) = x[i][static_cast<std::size_t>(j)];
  for (std::size_t i = 0; i < w.size(); ++i) weights[static_cast<Eigen::Index>(i)] = w[i];
  return SamplingPattern<Dim>(std::move(m), std::move(weights));
}

/// A random pattern with weights of both signs whose Σ|w_i| is about `mass`, a few of
/// them 2^-60 times smaller than the rest (they must not be lost to the big ones' scale).
template <int Dim>
SamplingPattern<Dim> scaled_pattern(std::size_t n, double mass, std::uint64_t seed) {
  PointMatrix<Dim> m(Dim, static_cast<Eigen::Index>(n));
  std::vector<long double> u(n);
  long double total = 0.0L;
  const RandomStream s(seed, 0, 0);
  for (std::size_t i = 0; i < n; ++i) {
    for (int j = 0; j < Dim; ++j) m(j, static_cast<Eigen::Index>(i)) = s.uniform(i * Dim + static_cast<std::size_t>(j));
    u[i] = (s.uniform(n * Dim + i) - 0.4L) * (i % 7 == 0 ? 0x1.0p-60L : 1.0L);
    total += std::abs(u[i]);
  }
  Eigen::VectorXd w(static_cast<Eigen::Index>(n));
  for (std::size_t i = 0; i < n; ++i) w[static_cast<Eigen::Index>(i)] = static_cast<double>(u[i] / total * mass);
  return SamplingPattern<Dim>(std::move(m), std::move(w));
}

/// max_k |S(k) − oracle(k)| / Σ|w| over the grid (oracle in long double: no overflow,
/// no underflow for any double weights), less the rounding of a result in the subnormal
/// range: half an ulp (2^-1075) per component, at most 2^-1074 in modulus — what no
/// evaluator returning doubles can avoid when Σ|w| itself is near 2^-1022.
template <int Dim, class P>
double error_against_oracle(const Spectrum<Dim>& S, const P& p) {
  long double mass = 0.0L;
  for (std::size_t i = 0; i < p.size(); ++i) mass += std::abs(static_cast<long double>(p.weight(i)));
  long double worst = 0.0L;
  for (std::size_t f = 0; f < S.size(); ++f) {
    const auto k = S.grid().frequency(f);
    oracle::LongSum re, im;
    for (std::size_t i = 0; i < p.size(); ++i) {
      long double t = 0.0L;
      for (int j = 0; j < Dim; ++j) t += oracle::turns(k[static_cast<std::size_t>(j)], p.coordinate(j, i));
      t -= std::floor(t);
      re.add(static_cast<long double>(p.weight(i)) * std::cos(2.0L * oracle::kPi * t));
      im.add(-static_cast<long double>(p.weight(i)) * std::sin(2.0L * oracle::kPi * t));
    }
    if (!std::isfinite(S[f].real()) || !std::isfinite(S[f].imag())) return kInf;
    const long double dr = static_cast<long double>(S[f].real()) - re.value();
    const long double di = static_cast<long double>(S[f].imag()) - im.value();
    worst = std::max(worst, std::sqrt(dr * dr + di * di));
  }
  return static_cast<double>(std::max(0.0L, worst - static_cast<long double>(DBL_TRUE_MIN)) / mass);
}

}  // namespace

TEST_CASE("battery: spectrum tolerances, grids and plan options", "[battery][spectrum]") {
  battery::Run run("spectrum tolerances and plans");
  const auto p1 = patterns::Poisson<1>{1}(100, 0);
  const auto p2 = patterns::Poisson<2>{1}(100, 0);
  const FrequencyGrid<2> g2(8);
  for (double tol : {kNaN, -1e-6, -kInf, -0x1.0p-1074})
    run.refuses("spectrum(tol = " + std::to_string(tol) + ")", [&] { spectrum(p2, g2, tol); }, {"tolerance"});
  for (double tol : {kNaN, 0.0, 1e-15, 0.5, kInf, -1e-6, 0x1.0p-1074, 1e-2 * (1 + 1e-15)})
    run.refuses("FastSpectrum(tol = " + std::to_string(tol) + ")", [&] { FastSpectrum<2>(g2, tol); }, {"tolerance"});
  for (double tol : {kNaN, 0.0, 1e-15, 0.5})
    run.refuses("fast_spectrum(tol = " + std::to_string(tol) + ")", [&] { fast_spectrum(p2, g2, tol); }, {"tolerance"});
  for (double sigma : {1.75, kNaN, -2.0, kInf, 1.0, 4.0}) {
    FastSpectrum<2>::Options o;
    o.upsampling = sigma;
    run.refuses("FastSpectrum(upsampling = " + std::to_string(sigma) + ")", [&] { FastSpectrum<2>(g2, 1e-6, 0, o); },
                {"upsampling"});
  }
  {
    FastSpectrum<2>::Options o;
    o.rigor = static_cast<fftw::Rigor>(9);
    run.refuses("FastSpectrum(rigor = 9)", [&] { FastSpectrum<2>(g2, 1e-6, 0, o); }, {"rigor", "9"});
  }
  {
    FastSpectrum<2>::Options o;
    o.upsampling = 1.25;  // σ = 1.25 reaches 1.3e-11 at best in 2-D
    run.refuses("FastSpectrum(σ = 1.25, tol = 1e-12)", [&] { FastSpectrum<2>(g2, 1e-12, 0, o); }, {"tolerance", "direct_spectrum"});
  }
  run.refuses("FastSpectrum 1-D beyond FFTW's int", [&] { FastSpectrum<1>(FrequencyGrid<1>(1500000000), 1e-6, 100); },
              {"direct_spectrum"});
  run.refuses("FastSpectrum 3-D beyond memory", [&] { FastSpectrum<3>(FrequencyGrid<3>(100000), 1e-6, 100); }, {"memory"});
  run.refuses("FastSpectrum 2-D beyond memory", [&] { FastSpectrum<2>(FrequencyGrid<2>(1 << 20), 1e-6, 100); }, {"memory"});
  run.refuses("direct_spectrum 3-D grid beyond memory", [&] { direct_spectrum(patterns::Poisson<3>{1}(10, 0), FrequencyGrid<3>(2000)); },
              {"memory"});
  run.refuses("direct_spectrum 1-D grid beyond memory", [&] { direct_spectrum(p1, FrequencyGrid<1>(std::int64_t{1} << 40)); },
              {"memory"});
  run.refuses("spectrum 2-D grid beyond memory, tolerance 1e-6", [&] { spectrum(p2, FrequencyGrid<2>(std::int64_t{1} << 24), 1e-6); },
              {"memory"});

  // Legal extremes: K = 0 is Ŝ(0) = Σ w_i; tolerances at the ends of the fast range; a
  // huge tolerance is at least as good as 1e-2; −0 is 0 (exact).
  auto dc_is_the_weight_sum = [&](const Spectrum<2>& S, double tol) {
    long double sum = 0.0L;
    for (std::size_t i = 0; i < p2.size(); ++i) sum += p2.weight(i);
    return S.size() == 1 && std::abs(S[0] - std::complex<double>(static_cast<double>(sum), 0.0)) <= tol * oracle::mass(p2);
  };
  run.holds("direct K = 0", [&] { return dc_is_the_weight_sum(direct_spectrum(p2, FrequencyGrid<2>(0)), detail::kDirectAccuracy); });
  run.holds("fast K = 0, tol 1e-10", [&] { return dc_is_the_weight_sum(FastSpectrum<2>(FrequencyGrid<2>(0), 1e-10)(p2), 1e-10); });
  run.holds("spectrum K = 0, tol 1e-3", [&] { return dc_is_the_weight_sum(spectrum(p2, FrequencyGrid<2>(0), 1e-3), 1e-3); });
  for (double tol : {1e-2, 1e-14, 1e-13, 3e-3})
    run.holds("FastSpectrum 1-D tol " + std::to_string(tol) + " where reachable", [&] {
      try {
        const FastSpectrum<1> plan(FrequencyGrid<1>(50), tol, p1.size());
        return plan.error_bound() <= tol && error_against_oracle(plan(p1), p1) <= tol;
      } catch (const freqmc::invalid_argument& e) {
        return tol < 1e-13 && std::string(e.what()).find("direct_spectrum") != std::string::npos;
      }
    });
  for (double tol : {kInf, 1e300, 1.0, -0.0, 0.0})
    run.holds("spectrum(tol = " + std::to_string(tol) + ")", [&] {
      return error_against_oracle(spectrum(p2, g2, tol), p2) <= std::min(1e-2, std::max(tol, detail::kDirectAccuracy));
    });
  run.report();
}

TEST_CASE("battery: spectra of extreme points and weights", "[battery][spectrum]") {
  battery::Run run("spectrum points and weights");
  // One point on the seams and at the extremes of [0, 1): Ŝ(k) = w e^{−2πi k·x}.
  for (double x : {0.0, detail::kBelowOne, 0x1.0p-1074, DBL_MIN, 0.5, 1.0 / 3.0}) {
    const auto p = make_pattern<1>({{x}}, {0.75});
    run.holds("direct, one point at x = " + std::to_string(x), [&] {
      return error_against_oracle(direct_spectrum(p, FrequencyGrid<1>(300)), p) <= detail::kDirectAccuracy;
    });
    run.holds("fast 1e-12, one point at x = " + std::to_string(x), [&] {
      return error_against_oracle(FastSpectrum<1>(FrequencyGrid<1>(300), 1e-12)(p), p) <= 1e-12;
    });
    const auto p3 = make_pattern<3>({{x, detail::kBelowOne - x * 0.5, x}}, {-2.5});
    run.holds("fast 3-D 1e-9, one point at x = " + std::to_string(x), [&] {
      return error_against_oracle(FastSpectrum<3>(FrequencyGrid<3>(5), 1e-9)(p3), p3) <= 1e-9;
    });
  }
  // Weights of any finite magnitude: Σ|w_i| from DBL_MAX/2 down to subnormal. The
  // evaluators must neither overflow in their sums nor lose digits to gradual underflow.
  for (double total : {0.5 * DBL_MAX, 1e300, 1e-300, 1e-306, 0x1.0p-1060, 1.0}) {
    const auto p1 = scaled_pattern<1>(200, total, 3);
    const auto p2 = scaled_pattern<2>(200, total, 4);
    const auto p3 = scaled_pattern<3>(200, total, 5);
    const std::string s = " with Σ|w| = 2^" + std::to_string(std::log2(total)).substr(0, 6);
    run.holds("direct 1-D" + s, [&] { return error_against_oracle(direct_spectrum(p1, FrequencyGrid<1>(64)), p1) <= detail::kDirectAccuracy; });
    run.holds("direct 2-D" + s, [&] { return error_against_oracle(direct_spectrum(p2, FrequencyGrid<2>(6)), p2) <= detail::kDirectAccuracy; });
    run.holds("direct 3-D" + s, [&] { return error_against_oracle(direct_spectrum(p3, FrequencyGrid<3>(3)), p3) <= detail::kDirectAccuracy; });
    run.holds("fast 1-D 1e-12" + s, [&] { return error_against_oracle(FastSpectrum<1>(FrequencyGrid<1>(64), 1e-12)(p1), p1) <= 1e-12; });
    run.holds("fast 2-D 1e-10" + s, [&] { return error_against_oracle(FastSpectrum<2>(FrequencyGrid<2>(6), 1e-10)(p2), p2) <= 1e-10; });
    run.holds("fast 3-D 1e-8" + s, [&] { return error_against_oracle(FastSpectrum<3>(FrequencyGrid<3>(3), 1e-8)(p3), p3) <= 1e-8; });
    run.holds("real frequencies" + s, [&] {
      const Eigen::VectorXcd v = direct_spectrum(p2, FrequencyList<2>(std::vector<Frequency<2>>{{3, -2}, {0, 0}, {-6, 6}}));
      Spectrum<2> S(FrequencyGrid<2>(6));
      const Spectrum<2> exact = direct_spectrum(p2, FrequencyGrid<2>(6));
      // Each value within kDirectAccuracy·Σ|w| of the grid evaluator's (itself checked above).
      const double mass = oracle::mass(p2);
      return std::abs(v[0] - exact({3, -2})) <= 2 * detail::kDirectAccuracy * mass &&
             std::abs(v[1] - exact({0, 0})) <= 2 * detail::kDirectAccuracy * mass &&
             std::abs(v[2] - exact({-6, 6})) <= 2 * detail::kDirectAccuracy * mass;
    });
  }
  // Σ|w_i| overflows a double: Ŝ(0) and the error bound tol·Σ|w| are not representable
  // (refused when the pattern is made, before any evaluator sees it).
  {
    auto p = [] { return make_pattern<1>({{0.1}, {0.2}, {0.3}}, {DBL_MAX, -DBL_MAX, DBL_MAX}); };
    run.refuses("direct, Σ|w| overflows", [&] { direct_spectrum(p(), FrequencyGrid<1>(4)); }, {"Σ|w_i|"});
    run.refuses("fast, Σ|w| overflows", [&] { FastSpectrum<1>(FrequencyGrid<1>(4), 1e-6)(p()); }, {"Σ|w_i|"});
    const double xy[4] = {0.1, 0.2, 0.3, 0.4}, w[2] = {DBL_MAX, DBL_MAX};
    run.refuses("spectrum of a view, Σ|w| overflows",
                [&] { spectrum(SamplingPatternView<2>(xy, 2, PointLayout::by_point, w), FrequencyGrid<2>(4), 1e-6); },
                {"Σ|w_i|"});
  }
  // All weights zero: a legal pattern whose spectrum is 0.
  {
    const auto p = make_pattern<2>({{0.1, 0.2}, {0.7, 0.9}}, {0.0, -0.0});
    run.holds("direct, zero weights", [&] {
      const auto S = direct_spectrum(p, FrequencyGrid<2>(3));
      for (std::size_t f = 0; f < S.size(); ++f)
        if (S[f] != std::complex<double>(0.0, 0.0)) return false;
      return true;
    });
    run.holds("fast, zero weights", [&] {
      const auto S = FastSpectrum<2>(FrequencyGrid<2>(3), 1e-6)(p);
      for (std::size_t f = 0; f < S.size(); ++f)
        if (S[f] != std::complex<double>(0.0, 0.0)) return false;
      return true;
    });
  }
  // Large |k|: the exact evaluator keeps its digits at K = 2^20 (1-D) and at real
  // frequencies near the 2^48 limit.
  {
    const auto p = scaled_pattern<1>(64, 1.0, 9);  // Σ|w| = 1
    run.holds("direct 1-D, K = 2^20 (checked at 65 frequencies)", [&] {
      const Spectrum<1> S = direct_spectrum(p, FrequencyGrid<1>(std::int64_t{1} << 20));
      const double mass = oracle::mass(p);
      for (std::int64_t k = -(std::int64_t{1} << 20); k <= (std::int64_t{1} << 20); k += std::int64_t{1} << 15)
        if (std::abs(S({k}) - oracle::spectrum<1>(p, Frequency<1>{k})) > detail::kDirectAccuracy * mass) return false;
      return true;
    });
    run.holds("real frequency 2^48 − 1", [&] {
      const double big = 0x1.0p48 - 1.0;
      Eigen::Matrix<double, 1, Eigen::Dynamic> om(1, 2);
      om << big, -big;
      const Eigen::VectorXcd v = direct_spectrum(p, FrequencyList<1>(om));
      const double omega[1] = {big};
      return std::abs(v[0] - oracle::spectrum_at<1>(p, omega)) <= detail::kDirectAccuracy * oracle::mass(p) &&
             v[1] == std::conj(v[0]);
    });
  }
  run.report();
}

TEST_CASE("battery: the FFTW layer", "[battery][fftw]") {
  battery::Run run("fftw");
  using fftw::Kind;
  for (const std::vector<int>& dims : std::vector<std::vector<int>>{{}, {0}, {-4}, {8, 0}, {INT_MIN}, {4, -1, 4}})
    run.refuses("Plan with dims of size " + std::to_string(dims.size()), [&] { fftw::Plan(Kind::real_to_complex, dims); },
                {"FFT"});
  run.refuses("Plan whose size overflows", [&] { fftw::Plan(Kind::complex_forward, {1 << 30, 1 << 30, 1 << 30}); }, {"FFT"});
  run.refuses("Plan larger than memory", [&] { fftw::Plan(Kind::real_to_complex, {1 << 20, 1 << 20}); }, {"memory"});
  for (int threads : {0, -1, INT_MIN})
    run.refuses("Plan with " + std::to_string(threads) + " threads", [&] { fftw::Plan(Kind::real_to_complex, {16}, fftw::Rigor::estimate, threads); },
                {"thread"});
  run.refuses("Plan with rigor 7", [&] { fftw::Plan(Kind::real_to_complex, {16}, static_cast<fftw::Rigor>(7)); }, {"rigor", "7"});
  run.refuses("Plan of kind 9", [&] { fftw::Plan(static_cast<Kind>(9), {16}); }, {"kind", "9"});
  run.refuses("wisdom_only without wisdom", [&] { fftw::Plan(Kind::real_to_complex, {4099}, fftw::Rigor::wisdom_only); },
              {"wisdom"});
  {
    const auto plan = fftw::plan(Kind::real_to_complex, {16});
    fftw::AlignedArray<double> in(16);
    fftw::AlignedArray<std::complex<double>> out(9);
    run.refuses("execute r2c with a null input", [&] { plan->execute(static_cast<double*>(nullptr), out.data()); }, {"null"});
    run.refuses("execute r2c with a null output", [&] { plan->execute(in.data(), static_cast<std::complex<double>*>(nullptr)); },
                {"null"});
    run.refuses("execute r2c misaligned", [&] { plan->execute(in.data() + 1, out.data()); }, {"aligned"});
    run.refuses("execute r2c plan as c2r", [&] { plan->execute(out.data(), in.data()); }, {"kind"});
    run.refuses("execute r2c plan as c2c", [&] { plan->execute(out.data(), out.data()); }, {"complex-to-complex"});
    const auto c2c = fftw::plan(Kind::complex_forward, {8});
    run.refuses("execute c2c in place on an out-of-place plan", [&] { c2c->execute(out.data(), out.data()); }, {"one array"});
  }
  for (const std::vector<int>& dims : std::vector<std::vector<int>>{{16}, {4, 4, 4, 4}, {0, 8}, {8, -8}, {8, 8, 0}})
    run.refuses("BatchedRealTransform rank " + std::to_string(dims.size()), [&] { fftw::BatchedRealTransform b(dims); },
                {"FFT"});
  run.refuses("BatchedRealTransform whose strides overflow FFTW's int", [&] { fftw::BatchedRealTransform b({2, 65536, 65536}); },
              {"FFT"});
  run.refuses("BatchedRealTransform with rigor 5", [&] { fftw::BatchedRealTransform b({8, 8}, static_cast<fftw::Rigor>(5)); },
              {"rigor", "5"});
  {
    const fftw::BatchedRealTransform b({8, 8});
    fftw::AlignedArray<double> in(64);
    fftw::AlignedArray<std::complex<double>> out(40);
    run.refuses("batched execute null", [&] { b.execute(nullptr, out.data()); }, {"non-null"});
    run.refuses("batched execute misaligned", [&] { b.execute(in.data() + 1, out.data()); }, {"aligned"});
    run.refuses("batched execute on one array", [&] { b.execute(reinterpret_cast<double*>(out.data()), out.data()); }, {"distinct"});
  }
  run.refuses("AlignedArray whose bytes overflow", [&] { fftw::AlignedArray<std::complex<double>> a(SIZE_MAX / 8); }, {"overflows"});
  run.refuses("AlignedArray beyond memory", [&] { fftw::AlignedArray<double> a(std::size_t{1} << 50); }, {"memory"});
  run.refuses("import_wisdom from a missing file", [] { fftw::import_wisdom("/nonexistent/freqmc.wisdom"); }, {"/nonexistent/freqmc.wisdom"});
  run.refuses("import_wisdom from a directory", [] { fftw::import_wisdom("/tmp"); }, {"/tmp"});
  run.refuses("import_wisdom from an empty path", [] { fftw::import_wisdom(""); }, {"wisdom"});
  {
    const std::string garbage = "freqmc_battery_garbage.wisdom";
    std::ofstream(garbage) << "(fftw-3.3.10 fftw_wisdom #x12345678 #x0 #x0\n  (not wisdom at all";
    run.refuses("import_wisdom from garbage", [&] { fftw::import_wisdom(garbage); }, {garbage.c_str()});
    std::remove(garbage.c_str());
  }
  run.refuses("export_wisdom to an unwritable path", [] { fftw::export_wisdom("/nonexistent/dir/w"); }, {"/nonexistent/dir/w"});
  run.refuses("set_planner_lock with lock only", [] { fftw::set_planner_lock({[](void*) {}, nullptr, nullptr}); }, {"lock"});
  run.refuses("set_planner_lock with unlock only", [] { fftw::set_planner_lock({nullptr, [](void*) {}, nullptr}); }, {"lock"});

  // Legal extremes: a transform of size 1, a prime size, a round trip of wisdom.
  run.holds("r2c of size 1 is the identity", [] {
    const auto plan = fftw::plan(Kind::real_to_complex, {1});
    fftw::AlignedArray<double> in(1);
    fftw::AlignedArray<std::complex<double>> out(1);
    in[0] = -3.25;
    plan->execute(in.data(), out.data());
    return out[0] == std::complex<double>(-3.25, 0.0);
  });
  run.holds("c2c of prime size 4099: a unit impulse at 1 is e^{−2πi k/4099}", [] {
    const int n = 4099;
    const auto plan = fftw::plan(Kind::complex_forward, {n});
    fftw::AlignedArray<std::complex<double>> in(n), out(n);
    for (int i = 0; i < n; ++i) in[static_cast<std::size_t>(i)] = i == 1 ? 1.0 : 0.0;
    plan->execute(in.data(), out.data());
    // FFTW's error on a unit impulse: a few ulps times log2(n) (Frigo–Johnson 2005).
    for (int k = 0; k < n; k += 97) {
      const long double t = 2.0L * oracle::kPi * k / n;
      if (std::abs(out[static_cast<std::size_t>(k)] - std::complex<double>(std::cos(t), -std::sin(t))) > 64 * DBL_EPSILON * 12)
        return false;
    }
    return true;
  });
  run.holds("wisdom written is read back", [] {
    const std::string path = "freqmc_battery_roundtrip.wisdom";
    fftw::export_wisdom(path);
    fftw::import_wisdom(path);
    return std::remove(path.c_str()) == 0;
  });
  run.report();
}
