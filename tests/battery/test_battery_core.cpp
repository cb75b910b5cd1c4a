// SPDX-License-Identifier: MIT
// The bad-input battery of core/: frequency norms, grids, lists and spectra over the
// whole int64 range (INT64_MIN has no signed magnitude), patterns and views (sizes,
// layouts, null and non-finite buffers, weights whose Σ|w| overflows), random streams
// and sequences at their index and realization limits, compensated sums at the edges
// of the double range, and phases k·x and sin/cos of 2πt at their largest legal
// arguments. A legal extreme is checked against a closed form, an exact reference
// (oracle.hpp: phases from integer mantissas, long double) or an invariant.
#include <freqmc/freqmc.hpp>

#include "battery/battery.hpp"
#include "battery/extremes.hpp"
#include "oracle.hpp"

#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <vector>

using namespace freqmc;
using namespace battery;

namespace {

/// |a − b| modulo 1 (phases are equal modulo whole turns).
double turn_distance(long double a, long double b) {
  long double d = a - b;
  d -= std::round(d);
  return static_cast<double>(std::abs(d));
}

/// sin and cos of 2πt against long double, t reduced exactly first (t − round(t) is
/// exact for any double t).
bool sincos_close(double t, double tolerance) {
  double s = 0, c = 0;
  detail::sincos_turn(t, s, c);
  const long double r = static_cast<long double>(t) - std::round(static_cast<long double>(t));
  const long double a = 2.0L * oracle::kPi * r;
  return std::abs(s - std::sin(a)) <= tolerance && std::abs(c - std::cos(a)) <= tolerance;
}

PointMatrix<2> three_points() {
  PointMatrix<2> p(2, 3);
  p << 0.1, 0.2, 0.3, 0.4, 0.5, 0.6;
  return p;
}

Eigen::VectorXd weights(std::initializer_list<double> w) {
  Eigen::VectorXd v(static_cast<Eigen::Index>(w.size()));
  Eigen::Index i = 0;
  for (double x : w) v[i++] = x;
  return v;
}

}  // namespace

TEST_CASE("core battery: frequency norms, grids, lists and spectra", "[battery][core]") {
  battery::Run run("core/frequency");
  using M1 = FrequencyList<1>::Matrix;

  // Grids: K outside [0, 2^48], sizes past size_t or memory.
  run.refuses("grid K = -1", [] { (void)FrequencyGrid<1>(-1); }, {"K = -1"});
  run.refuses("grid K = INT64_MIN", [] { (void)FrequencyGrid<1>(kMin); }, {"K = -9223372036854775808"});
  run.refuses("grid K = 2^48 + 1", [] { (void)FrequencyGrid<1>(k48 + 1); }, {"K = 281474976710657"});
  run.refuses("grid K = INT64_MAX", [] { (void)FrequencyGrid<2>(kMax); }, {"K = 9223372036854775807"});
  run.refuses("4-D grid K = 2^20 overflows size_t", [] { (void)FrequencyGrid<4>(std::int64_t{1} << 20); }, {"overflows", "K = 1048576"});
  run.refuses("3-D grid K = 2^48 overflows size_t", [] { (void)FrequencyGrid<3>(k48); }, {"overflows"});
  run.refuses("spectrum past memory", [] { Spectrum<2> s(FrequencyGrid<2>(std::int64_t{1} << 23)); }, {"spectrum", "memory"});

  // Checked access: k outside, INT64_MIN whose magnitude 2^63 is printed exactly.
  Spectrum<1> s1(FrequencyGrid<1>(3));
  Spectrum<2> s2(FrequencyGrid<2>(2));
  run.refuses("spectrum at k = 4 outside K = 3", [&] { (void)s1.at({4}); }, {"‖k‖∞ = 4", "K = 3"});
  run.refuses("spectrum at k = INT64_MIN", [&] { (void)s1.at({kMin}); }, {"(-9223372036854775808)", "‖k‖∞ = 9223372036854775808"});
  run.refuses("spectrum at k = INT64_MAX", [&] { (void)s1.at({kMax}); }, {"9223372036854775807"});
  run.refuses("2-D spectrum at (0, INT64_MIN)", [&] { (void)s2.at({0, kMin}); }, {"(0, -9223372036854775808)"});
  run.refuses("2-D spectrum at (-3, 0)", [&] { (void)s2.at({-3, 0}); }, {"(-3, 0)", "K = 2"});
  run.refuses("spectrum at_index(size)", [&] { (void)s1.at_index(7); }, {"flat index 7", "7 values"});
  run.refuses("spectrum at_index(SIZE_MAX)", [&] { (void)s2.at_index(kSizeMax); }, {"18446744073709551615"});
  run.refuses("grid checked_index(INT64_MIN, 0)", [] { (void)FrequencyGrid<2>(5).checked_index({kMin, 0}); },
              {"-9223372036854775808", "K = 5"});
  run.refuses("non-const spectrum at(k) outside", [&] { s2.at({2, 3}) = 1.0; }, {"(2, 3)"});

  // Lists: empty, non-finite, components at or past 2^48 (integers printed as given).
  run.refuses("frequency list of 0 columns", [] { (void)FrequencyList<1>(M1(1, 0)); }, {"M = 0"});
  run.refuses("frequency list from an empty vector", [] { (void)FrequencyList<2>(std::vector<Frequency<2>>{}); }, {"M = 0"});
  run.refuses("frequency list with NaN", [] { (void)FrequencyList<1>(M1::Constant(1, 2, kNaN)); }, {"frequency 0, component 0", "nan"});
  run.refuses("frequency list with -inf", [] {
    M1 m = M1::Zero(1, 3);
    m(0, 2) = -kInf;
    (void)FrequencyList<1>{m};
  }, {"frequency 2", "-inf"});
  run.refuses("frequency list with 2^48 (double)", [] { (void)FrequencyList<1>(M1::Constant(1, 1, 0x1.0p48)); }, {"281474976710656"});
  run.refuses("frequency list with INT64_MIN", [] { (void)FrequencyList<2>(std::vector<Frequency<2>>{{1, 2}, {0, kMin}}); },
              {"frequency 1, component 1", "-9223372036854775808"});
  run.refuses("frequency list with 2^48 (integer)", [] { (void)FrequencyList<1>(std::vector<Frequency<1>>{{k48}}); }, {"281474976710656"});
  run.refuses("frequency list with INT64_MAX", [] { (void)FrequencyList<1>(std::vector<Frequency<1>>{{kMax}}); }, {"9223372036854775807"});

  // Legal extremes, against closed forms.
  run.holds("max_norm(INT64_MIN) saturates at INT64_MAX", [] { return max_norm<1>({kMin}) == kMax; });
  run.holds("max_magnitude(INT64_MIN) = 2^63 exactly", [] { return detail::max_magnitude<2>({3, kMin}) == (std::uint64_t{1} << 63); });
  run.holds("max_norm(INT64_MAX, -5) = INT64_MAX", [] { return max_norm<2>({kMax, -5}) == kMax; });
  run.holds("max_norm(-3, 2, -7) = 7", [] { return max_norm<3>({-3, 2, -7}) == 7; });
  run.holds("max_norm(INT64_MIN + 1) = INT64_MAX", [] { return max_norm<1>({kMin + 1}) == kMax; });
  run.holds("grid 2^48 contains ±2^48, not INT64_MIN or 2^48 + 1", [] {
    const FrequencyGrid<1> g(k48);
    return g.contains({k48}) && g.contains({-k48}) && !g.contains({kMin}) && !g.contains({k48 + 1}) && !g.contains({kMax});
  });
  run.holds("2-D grid membership at its corners", [] {
    const FrequencyGrid<2> g(5);
    return g.contains({5, -5}) && g.contains({-5, 5}) && !g.contains({6, 0}) && !g.contains({0, -6}) &&
           !g.contains({kMin, 0});
  });
  run.holds("grid 2^48: side 2^49 + 1, index(-2^48) = 0, index(2^48) = 2^49", [] {
    const FrequencyGrid<1> g(k48);
    return g.side() == (std::size_t{1} << 49) + 1 && g.index({-k48}) == 0 && g.index({k48}) == (std::size_t{1} << 49) &&
           g.frequency(std::size_t{1} << 49) == Frequency<1>{k48};
  });
  run.holds("3-D grid corners: flat index (k_j + K) in base 2K + 1", [] {
    const FrequencyGrid<3> g(1000);
    const std::size_t n = 2001;
    return g.index({-1000, -1000, -1000}) == 0 && g.index({1000, 1000, 1000}) == n * n * n - 1 &&
           g.index({1000, -1000, -1000}) == n - 1 && g.index({-1000, -1000, 1000}) == (n - 1) * n * n &&
           g.frequency(n * n * n - 1) == Frequency<3>{1000, 1000, 1000} && g.checked_index({0, 0, 0}) == (n * n * n) / 2;
  });
  run.holds("grid K = 0: one frequency", [] {
    const FrequencyGrid<2> g(0);
    return g.size() == 1 && g.index({0, 0}) == 0 && g.contains({0, 0}) && !g.contains({1, 0});
  });
  run.holds("spectrum at(k) and at_index agree with operator()", [] {
    Spectrum<2> s(FrequencyGrid<2>(2));
    s({2, -2}) = {3.0, -1.0};
    return s.at({2, -2}) == std::complex<double>(3.0, -1.0) && s.at_index(s.grid().index({2, -2})) == s({2, -2}) &&
           s.at_index(0) == 0.0;
  });
  run.holds("frequency list accepts ±(2^48 − 1) exactly", [] {
    const FrequencyList<2> l(std::vector<Frequency<2>>{{k48 - 1, -(k48 - 1)}});
    return l.size() == 1 && l.component(0, 0) == 0x1.0p48 - 1 && l.component(1, 0) == -(0x1.0p48 - 1);
  });
  run.holds("frequency list accepts 2^48 − 1/16 (real)", [] {
    const FrequencyList<1> l(M1::Constant(1, 1, 0x1.0p48 - 0.0625));
    return l.component(0, 0) == 0x1.0p48 - 0.0625;
  });
  run.report();
}

TEST_CASE("core battery: patterns and views", "[battery][core]") {
  battery::Run run("core/pattern");
  const PointMatrix<2> p = three_points();
  auto with = [&](Eigen::Index j, Eigen::Index i, double v) {
    PointMatrix<2> q = p;
    q(j, i) = v;
    return q;
  };

  // Owning patterns.
  run.refuses("pattern of 0 points", [] { (void)SamplingPattern<2>(PointMatrix<2>(2, 0)); }, {"N = 0"});
  run.refuses("weighted pattern of 0 points", [] { (void)SamplingPattern<1>(PointMatrix<1>(1, 0), Eigen::VectorXd(0)); }, {"N = 0"});
  run.refuses("3 points, 2 weights", [&] { (void)SamplingPattern<2>(p, Eigen::VectorXd::Ones(2)); }, {"3 points but 2 weights"});
  run.refuses("3 points, 4 weights", [&] { (void)SamplingPattern<2>(p, Eigen::VectorXd::Ones(4)); }, {"3 points but 4 weights"});
  run.refuses("coordinate NaN", [&] { (void)SamplingPattern<2>(with(1, 2, kNaN)); }, {"point 2, coordinate 1", "nan"});
  run.refuses("coordinate 1", [&] { (void)SamplingPattern<2>(with(0, 1, 1.0)); }, {"point 1, coordinate 0 is 1"});
  run.refuses("coordinate -denorm_min", [&] { (void)SamplingPattern<2>(with(0, 0, -kDenormMin)); }, {"point 0", "[0, 1)"});
  run.refuses("coordinate +inf", [&] { (void)SamplingPattern<2>(with(1, 0, kInf)); }, {"point 0, coordinate 1", "inf"});
  run.refuses("coordinate 1e300", [&] { (void)SamplingPattern<2>(with(1, 1, 1e300)); }, {"point 1, coordinate 1"});
  run.refuses("weight NaN", [&] { (void)SamplingPattern<2>(p, weights({1, kNaN, 1})); }, {"weight 1", "nan"});
  run.refuses("weight -inf", [&] { (void)SamplingPattern<2>(p, weights({-kInf, 1, 1})); }, {"weight 0", "-inf"});
  run.refuses("weights 1e308 × 3: Σ|w| overflows", [&] { (void)SamplingPattern<2>(p, weights({1e308, 1e308, 1e308})); },
              {"Σ|w_i|", "weight 1"});
  run.refuses("weights DBL_MAX, -DBL_MAX: Σ|w| overflows", [&] { (void)SamplingPattern<2>(p, weights({kMaxDouble, -kMaxDouble, 0})); },
              {"Σ|w_i|", "weight 1"});
  run.refuses("pattern at(3) of 3", [&] { (void)SamplingPattern<2>(p).at(3); }, {"point index 3", "N = 3"});
  run.refuses("pattern at(SIZE_MAX)", [&] { (void)SamplingPattern<2>(p).at(kSizeMax); }, {"18446744073709551615"});

  // Views over a caller's buffers: checked before anything is read.
  const std::vector<double> by_point = {0.1, 0.2, 0.3, 0.4, 0.5, 0.6};
  const std::vector<double> by_axis = {0.1, 0.3, 0.5, 0.2, 0.4, 0.6};
  run.refuses("view of a null buffer", [] { (void)SamplingPatternView<2>(nullptr, 3, PointLayout::by_point); }, {"null"});
  run.refuses("view of 0 points", [&] { (void)SamplingPatternView<2>(by_point.data(), 0, PointLayout::by_point); }, {"N = 0"});
  run.refuses("view of SIZE_MAX points", [&] { (void)SamplingPatternView<2>(by_point.data(), kSizeMax, PointLayout::by_axis); },
              {"N = 18446744073709551615"});
  run.refuses("view of 2^62 2-D points", [&] { (void)SamplingPatternView<2>(by_point.data(), std::size_t{1} << 62, PointLayout::by_point); },
              {"N = 4611686018427387904", "dimension 2"});
  run.refuses("view of 2^60 1-D points", [&] { (void)SamplingPatternView<1>(by_point.data(), std::size_t{1} << 60, PointLayout::by_axis); },
              {"N = 1152921504606846976"});
  run.refuses("view with layout 7", [&] { (void)SamplingPatternView<2>(by_point.data(), 3, static_cast<PointLayout>(7)); }, {"layout 7"});
  run.refuses("by_point view with 1.5", [&] {
    std::vector<double> b = by_point;
    b[3] = 1.5;
    (void)SamplingPatternView<2>(b.data(), 3, PointLayout::by_point);
  }, {"point 1, coordinate 1 is 1.5"});
  run.refuses("by_axis view with NaN", [&] {
    std::vector<double> b = by_axis;
    b[4] = kNaN;
    (void)SamplingPatternView<2>(b.data(), 3, PointLayout::by_axis);
  }, {"point 1, coordinate 1", "nan"});
  run.refuses("view weight NaN", [&] {
    const std::vector<double> w = {0.5, 0.25, kNaN};
    (void)SamplingPatternView<2>(by_point.data(), 3, PointLayout::by_point, w.data());
  }, {"weight 2"});
  run.refuses("view weights with Σ|w| overflowing", [&] {
    const std::vector<double> w = {kMaxDouble, 0.0, kMaxDouble};
    (void)SamplingPatternView<2>(by_point.data(), 3, PointLayout::by_point, w.data());
  }, {"Σ|w_i|", "weight 2"});
  run.refuses("view at(3) of 3", [&] { (void)SamplingPatternView<2>(by_axis.data(), 3, PointLayout::by_axis).at(3); },
              {"point index 3", "N = 3"});

  // Legal extremes.
  run.holds("by_point 3-D view reads buffer[3i + j]", [] {
    const std::vector<double> b = {0.0, 0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9, 0.95, kBelowOne};
    const SamplingPatternView<3> v(b.data(), 4, PointLayout::by_point);
    for (std::size_t i = 0; i < 4; ++i)
      for (int j = 0; j < 3; ++j)
        if (v.coordinate(j, i) != b[3 * i + static_cast<std::size_t>(j)]) return false;
    return v.size() == 4 && v.at(3)[2] == kBelowOne;
  });
  run.holds("by_axis 3-D view reads buffer[j·N + i]", [] {
    const std::vector<double> b = {0.0, 0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9, 0.95, kBelowOne};
    const SamplingPatternView<3> v(b.data(), 4, PointLayout::by_axis);
    for (std::size_t i = 0; i < 4; ++i)
      for (int j = 0; j < 3; ++j)
        if (v.coordinate(j, i) != b[static_cast<std::size_t>(j) * 4 + i]) return false;
    return true;
  });
  run.holds("null weights mean uniform 1/N", [&] {
    const SamplingPatternView<2> v(by_point.data(), 3, PointLayout::by_point, nullptr);
    return v.uniform_weights() && v.weight_data() == nullptr && v.weight(2) == 1.0 / 3.0;
  });
  run.holds("a 1-point view of the last double below 1", [] {
    const double b[2] = {kBelowOne, 0.0};
    const SamplingPatternView<2> v(b, 1, PointLayout::by_point);
    return v.size() == 1 && v.weight(0) == 1.0 && v.coordinate(0, 0) == kBelowOne;
  });
  run.holds("weights summing to 0.95·DBL_MAX are accepted", [&] {
    const SamplingPattern<2> q(p, weights({0.5 * kMaxDouble, -0.45 * kMaxDouble, 0.0}));
    return q.weight(0) == 0.5 * kMaxDouble && !q.uniform_weights();
  });
  run.holds("subnormal and -0.0 coordinates are on the torus", [&] {
    const SamplingPattern<2> q(with(0, 0, kDenormMin));
    const SamplingPattern<2> r(with(1, 2, -0.0));
    return q.coordinate(0, 0) == kDenormMin && r.coordinate(1, 2) == 0.0;
  });
  run.holds("pattern at(i) is column i; view() of a uniform pattern has no weight array", [&] {
    const SamplingPattern<2> q(p);
    return q.at(2) == Point<2>(0.3, 0.6) && q.view().weight_data() == nullptr && q.view().weight(0) == 1.0 / 3.0;
  });
  run.report();
}

TEST_CASE("core battery: random streams and sequences at their limits", "[battery][core]") {
  battery::Run run("core/random");
  constexpr std::uint64_t last_index = RandomStream::max_index, last_realization = RandomStream::max_realization;

  run.refuses("realization 2^48", [] { (void)RandomStream(1, last_realization + 1); }, {"realization 281474976710656"});
  run.refuses("realization UINT64_MAX", [] { (void)RandomStream(1, kU64Max, 3, StreamDomain::shift); }, {"18446744073709551615"});
  run.refuses("sequence starting at 2^40", [] { (void)RandomSequence(RandomStream(1, 0), last_index + 1); },
              {"1099511627776", "2^40 − 1"});
  run.refuses("sequence starting at UINT64_MAX", [] { (void)RandomSequence(RandomStream(1, 0), kU64Max); }, {"18446744073709551615"});
  run.refuses("below(0)", [] {
    RandomSequence q(RandomStream(1, 0));
    (void)q.below(0);
  }, {"n = 0"});
  run.refuses("reading past the last value", [] {
    RandomSequence q(RandomStream(9, 5, 2), last_index);
    (void)q.bits();
    (void)q.uniform();
  }, {"past", "seed 9", "realization 5", "dimension 2"});
  run.refuses("below() past the last value", [] {
    RandomSequence q(RandomStream(1, 0), last_index);
    (void)q.below(3);
    (void)q.below(3);
  }, {"past"});
  run.refuses("checked_bits(2^40)", [] { (void)RandomStream(1, 0).checked_bits(last_index + 1); }, {"1099511627776"});
  run.refuses("checked_bits(UINT64_MAX)", [] { (void)RandomStream(1, 0).checked_bits(kU64Max); }, {"18446744073709551615"});

  run.holds("the last value of the last stream is a pure function of its names", [] {
    const RandomStream a(kU64Max, last_realization, 0xFFFFFFFFu, StreamDomain::integrand);
    const RandomStream b(kU64Max, last_realization, 0xFFFFFFFFu, StreamDomain::integrand);
    const RandomStream c(kU64Max, last_realization - 1, 0xFFFFFFFFu, StreamDomain::integrand);
    return a.bits(last_index) == b.bits(last_index) && a.bits(last_index) != a.bits(last_index - 1) &&
           a.bits(last_index) != c.bits(last_index) && a.bits(last_index) != a.bits(0);
  });
  run.holds("checked_bits(max_index) = bits(max_index)", [] {
    const RandomStream s(3, 4);
    return s.checked_bits(last_index) == s.bits(last_index);
  });
  run.holds("a sequence from max_index reads that value, then stands at 2^40", [] {
    const RandomStream s(3, 4, 1);
    RandomSequence q(s, last_index);
    return q.bits() == s.bits(last_index) && q.position() == last_index + 1;
  });
  run.holds("below(1) = 0, one value each", [] {
    RandomSequence q(RandomStream(2, 0));
    for (int i = 0; i < 5; ++i)
      if (q.below(1) != 0) return false;
    return q.position() == 5;
  });
  run.holds("below(2^k) is the top k bits (2^64 mod 2^k = 0: no rejection)", [] {
    const RandomStream s(77, 1);
    RandomSequence q(s);
    return q.below(std::uint64_t{1} << 63) == s.bits(0) >> 1 && q.below(256) == s.bits(1) >> 56 &&
           q.below(2) == s.bits(2) >> 63;
  });
  run.holds("below(UINT64_MAX) < UINT64_MAX", [] {
    RandomSequence q(RandomStream(5, 6));
    for (int i = 0; i < 100; ++i)
      if (q.below(kU64Max) >= kU64Max) return false;
    return true;
  });
  run.holds("uniform(i) is the top 53 bits of bits(i) times 2^-53", [] {
    const RandomStream s(kU64Max, 0);
    for (std::uint64_t i : {std::uint64_t{0}, std::uint64_t{1}, last_index})
      if (s.uniform(i) != static_cast<double>(s.bits(i) >> 11) * 0x1.0p-53 || !(s.uniform(i) < 1.0)) return false;
    return true;
  });
  run.report();
}

TEST_CASE("core battery: compensated sums at the edges of the double range", "[battery][core]") {
  battery::Run run("core/summation");
  run.holds("DBL_MAX + DBL_MAX = +inf (not NaN)", [] {
    CompensatedSum s;
    s.add(kMaxDouble);
    s.add(kMaxDouble);
    return s.value() == kInf;
  });
  run.holds("1 + inf = inf", [] {
    CompensatedSum s(1.0);
    s.add(kInf);
    return s.value() == kInf;
  });
  run.holds("-inf + 1 = -inf", [] {
    CompensatedSum s;
    s.add(-kInf);
    s.add(1.0);
    return s.value() == -kInf;
  });
  run.holds("inf + -inf = NaN", [] {
    CompensatedSum s;
    s += kInf;
    s += -kInf;
    return std::isnan(s.value());
  });
  run.holds("NaN propagates", [] {
    CompensatedSum s(2.0);
    s.add(kNaN);
    s.add(1.0);
    return std::isnan(s.value());
  });
  run.holds("DBL_MAX − DBL_MAX + 1 = 1 exactly", [] {
    CompensatedSum s;
    s.add(kMaxDouble);
    s.add(-kMaxDouble);
    s.add(1.0);
    return s.value() == 1.0;
  });
  run.holds("merging an overflowed shard gives inf", [] {
    CompensatedSum a, b;
    a.add(1.0);
    b.add(kMaxDouble);
    b.add(kMaxDouble);
    a.merge(b);
    return a.value() == kInf;
  });
  run.holds("1 + 1e100 + 1 − 1e100 = 2 exactly", [] {
    const double x[4] = {1.0, 1e100, 1.0, -1e100};
    return compensated_sum(x, 4) == 2.0;
  });
  run.holds("four subnormals sum exactly", [] {
    CompensatedSum s;
    for (int i = 0; i < 4; ++i) s.add(kDenormMin);
    return s.value() == 4 * kDenormMin;
  });
  run.holds("complex sum: an infinite real part leaves the imaginary part exact", [] {
    CompensatedComplexSum s;
    s.add({kInf, 1.0});
    s.add({1.0, 1e-30});
    s.add({0.0, -1.0});
    return s.value().real() == kInf && s.value().imag() == 1e-30;
  });
  run.holds("rounded_up stays above its bound, also for subnormals and 0", [] {
    return detail::rounded_up(0.0, 3) > 0.0 && detail::rounded_up(1.0, 10) > 1.0 &&
           detail::rounded_up(1e-310, 1) > 1e-310 && detail::rounded_up(kMaxDouble, 1) >= kMaxDouble;
  });
  run.report();
}

TEST_CASE("core battery: phases and turns at their largest legal arguments", "[battery][core]") {
  battery::Run run("core/phase");
  // A phase rounds once (≤ 2^-53 absolutely, core/phase.hpp) and the oracle is exact to
  // 2^-64: 2^-53 + 2^-62 covers both.
  const double phase_tolerance = kU + 0x1.0p-62;
  run.holds("phase(±2^48, largest x below 1)", [&] {
    return turn_distance(detail::phase(0x1.0p48, kBelowOne), oracle::turns(0x1.0p48, kBelowOne)) <= phase_tolerance &&
           turn_distance(detail::phase(-0x1.0p48, kBelowOne), oracle::turns(-0x1.0p48, kBelowOne)) <= phase_tolerance;
  });
  run.holds("phase(k, x) for 2000 k in ±[2^47, 2^48]", [&] {
    const RandomStream s(31, 0);
    for (std::uint64_t i = 0; i < 2000; ++i) {
      const double x = s.uniform(2 * i);
      const auto k = static_cast<double>((std::int64_t{1} << 47) + static_cast<std::int64_t>(s.bits(2 * i + 1) >> 17));
      const double kk = i % 2 == 0 ? k : -k;
      if (turn_distance(detail::phase(kk, x), oracle::turns(kk, x)) > phase_tolerance) return false;
    }
    return true;
  });
  run.holds("phase(2^48, denorm_min) is 0 within 2^-1000", [] { return std::abs(detail::phase(0x1.0p48, kDenormMin)) < 0x1.0p-1000; });
  run.holds("phase(0, x) = 0 and phase(k, 0) = 0", [] {
    return detail::phase(0.0, 0.7) == 0.0 && detail::phase(0x1.0p48, 0.0) == 0.0;
  });
  run.holds("3-D phase with |k_j| = 2^48 and x_j near 1", [] {
    const double k[3] = {0x1.0p48, -0x1.0p48, 0x1.0p48 - 1}, x[3] = {kBelowOne, 0.999999999, 1.0 / 3.0};
    long double exact = 0;
    for (int j = 0; j < 3; ++j) exact += oracle::turns(k[j], x[j]);
    // Three roundings, magnitude up to 0.52·3: 3·2^-53 plus the oracle's.
    return turn_distance(detail::phase<3>(k, x), exact) <= 3 * kU + 0x1.0p-60;
  });
  run.holds("sin/cos(2π(2^48 − 1/16)) = (−sin π/8, cos π/8)", [] { return sincos_close(0x1.0p48 - 0.0625, 1.5 * kU); });
  run.holds("sin/cos(2π(−2^48 + 3/16))", [] { return sincos_close(-0x1.0p48 + 0.1875, 1.5 * kU); });
  run.holds("sin/cos(2π(2^47 + 1/2)) = (0, −1) exactly", [] {
    double s = 1, c = 1;
    detail::sincos_turn(0x1.0p47 + 0.5, s, c);
    return s == 0.0 && c == -1.0;
  });
  run.holds("sin/cos(2π·(−1/4)) = (−1, 0) exactly", [] {
    double s = 0, c = 1;
    detail::sincos_turn(-0.25, s, c);
    return s == -1.0 && c == 0.0;
  });
  run.holds("sin/cos(2π·3/4) = (−1, 0) exactly", [] {
    double s = 0, c = 1;
    detail::sincos_turn(0.75, s, c);
    return s == -1.0 && c == 0.0;
  });
  run.holds("sin/cos(−0) = (±0, 1)", [] {
    double s = 1, c = 0;
    detail::sincos_turn(-0.0, s, c);
    return s == 0.0 && c == 1.0;
  });
  run.holds("sin(2π·1e-300) = 2π·1e-300 within 1 ulp; cos = 1", [] {
    double s = 0, c = 0;
    detail::sincos_turn(1e-300, s, c);
    const long double exact = 2.0L * oracle::kPi * 1e-300L;
    return std::abs(s - exact) <= 2.3e-16L * exact && c == 1.0;
  });
  run.holds("sin(2π·denorm_min) is subnormal and within 2^-1074·2 of 2πt", [] {
    double s = 0, c = 0;
    detail::sincos_turn(kDenormMin, s, c);
    return std::abs(s - 2 * M_PI * kDenormMin) <= 2 * kDenormMin && c == 1.0;
  });
  run.holds("sin/cos(2π/8) within 1.5 ulp of √2/2", [] { return sincos_close(0.125, 1.5 * kU); });
  run.holds("sin/cos(NaN) are NaN", [] {
    double s = 0, c = 0;
    detail::sincos_turn(kNaN, s, c);
    return std::isnan(s) && std::isnan(c);
  });
  run.holds("nearest_integer rounds ties to even and is exact below 2^51", [] {
    return detail::nearest_integer(2.5) == 2.0 && detail::nearest_integer(-2.5) == -2.0 &&
           detail::nearest_integer(3.5) == 4.0 && detail::nearest_integer(0x1.0p51 - 1) == 0x1.0p51 - 1 &&
           detail::nearest_integer(-(0x1.0p51 - 0.5)) == -0x1.0p51;
  });
  run.holds("e^{−2πik·x} at k = (2^48, −2^48) against the exact phase", [] {
    const Frequency<2> k{k48, -k48};
    const Point<2> x(kBelowOne, 0.3);
    const std::complex<double> got = detail::fourier_phasor<2>(k, x);
    const long double t = oracle::turns(0x1.0p48, kBelowOne) + oracle::turns(-0x1.0p48, 0.3);
    // Two phase roundings (2^-52 turns, 2π·2^-52 radians) plus sin/cos (1.5 ulp).
    const double tolerance = 2 * M_PI * 2 * kU + 2 * kU;
    return std::abs(got.real() - std::cos(2 * oracle::kPi * t)) <= tolerance &&
           std::abs(got.imag() + std::sin(2 * oracle::kPi * t)) <= tolerance;
  });
  run.report();
}
